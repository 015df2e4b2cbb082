# The command-line code the tools share (strict option parsing, the signature options' table,
# -h text and log lines): a private static library, not installed.
add_library(pcl_isomatch_tools STATIC
  common/command_line.cpp
  common/mesh_tool_steps.cpp
  common/signature_option_parsing.cpp)
target_include_directories(pcl_isomatch_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(pcl_isomatch_tools PUBLIC pcl_isomatch)

# One executable per apps/pcl_isomatch_<verb>.cpp, each thin over the library; those that work on
# collections also over pcl_isomatch_retrieval.
set(PCL_ISOMATCH_COLLECTION_APPS pcl_isomatch_demo pcl_isomatch_depth_images pcl_isomatch_retrieval
  pcl_isomatch_synthetic)
file(GLOB PCL_ISOMATCH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pcl_isomatch_*.cpp)
foreach(app_source ${PCL_ISOMATCH_APP_SOURCES})
  get_filename_component(app_name ${app_source} NAME_WE)
  add_executable(${app_name} ${app_source})
  target_link_libraries(${app_name} PRIVATE pcl_isomatch_tools pcl_io)
  if(app_name IN_LIST PCL_ISOMATCH_COLLECTION_APPS)
    target_link_libraries(${app_name} PRIVATE pcl_isomatch::retrieval)
  endif()
  # Installed, a tool finds the library beside it in the prefix, wherever the prefix is moved.
  set_target_properties(${app_name} PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  install(TARGETS ${app_name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endforeach()
