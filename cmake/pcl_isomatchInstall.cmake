# Installs the libraries, headers, apps and a relocatable find_package(pcl_isomatch) config, in
# which the retrieval library is the optional component "retrieval" (pcl_isomatch::retrieval).
include(CMakePackageConfigHelpers)

set(PCL_ISOMATCH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_isomatch)

install(TARGETS pcl_isomatch pcl_isomatch_retrieval_library EXPORT pcl_isomatchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/pcl_isomatch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT pcl_isomatchTargets
  NAMESPACE pcl_isomatch::
  DESTINATION ${PCL_ISOMATCH_CMAKE_DIR})

# A static library carries its private dependencies into the consumer's link.
if(BUILD_SHARED_LIBS)
  set(PCL_ISOMATCH_CONSUMER_PCL_COMPONENTS ${PCL_ISOMATCH_PCL_PUBLIC_COMPONENTS})
else()
  set(PCL_ISOMATCH_CONSUMER_PCL_COMPONENTS ${PCL_ISOMATCH_PCL_COMPONENTS})
endif()
string(REPLACE ";" " " PCL_ISOMATCH_CONSUMER_PCL_COMPONENTS "${PCL_ISOMATCH_CONSUMER_PCL_COMPONENTS}")
configure_package_config_file(cmake/pcl_isomatchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_isomatchConfig.cmake
  INSTALL_DESTINATION ${PCL_ISOMATCH_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pcl_isomatchConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_isomatchConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_isomatchConfigVersion.cmake
  DESTINATION ${PCL_ISOMATCH_CMAKE_DIR})

# The build tree is a package too, so a consumer can point pcl_isomatch_DIR at it.
export(EXPORT pcl_isomatchTargets NAMESPACE pcl_isomatch::
  FILE ${CMAKE_CURRENT_BINARY_DIR}/pcl_isomatchTargets.cmake)
