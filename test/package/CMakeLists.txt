# Installs this build into a scratch prefix, then configures, builds and runs a small consumer
# project that finds it with find_package(pcl_isomatch) — the way users consume the package — and
# runs an installed tool, when the tools are built.
set(PACKAGE_TEST_ROOT ${CMAKE_CURRENT_BINARY_DIR}/package_test)
add_test(NAME package.find_package_from_install_tree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_TREE=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DINSTALLED_TOOLS=${PCL_ISOMATCH_BUILD_APPS}
    -DMESH=${PROJECT_SOURCE_DIR}/fuzz/corpus/mesh_ply/tetrahedron_binary.ply
    -DSCRATCH=${PACKAGE_TEST_ROOT}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
