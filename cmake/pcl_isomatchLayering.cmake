# The targets are layered: pcl_isomatch (the method) < pcl_isomatch_retrieval (experiments over
# collections) < the tools. Every header lives under include/, so the compiler alone would let the
# method include a retrieval header; this check stops the configure when a file of the method does.
function(pcl_isomatch_check_layering)
  file(GLOB method_files
    ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
    ${PROJECT_SOURCE_DIR}/include/pcl_isomatch/*.h ${PROJECT_SOURCE_DIR}/include/pcl_isomatch/impl/*.hpp)
  foreach(file ${method_files})
    file(STRINGS ${file} upward REGEX "^#include [<\"]pcl_isomatch/retrieval/")
    if(upward)
      file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${file})
      message(FATAL_ERROR "${name} belongs to pcl_isomatch but includes a pcl_isomatch_retrieval header "
                          "(${upward}); move the code that needs it to src/retrieval/")
    endif()
  endforeach()
endfunction()
