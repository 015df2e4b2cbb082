cmake_minimum_required(VERSION 3.16)
# C is enabled because Debian 12's VTK targets, pulled in by PCLConfig, probe MPI::MPI_C.
project(pcl_isomatch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Built as a subdirectory of another project, only the library and its tools are built by default.
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(PCL_ISOMATCH_IS_TOP_LEVEL ON)
else()
  set(PCL_ISOMATCH_IS_TOP_LEVEL OFF)
endif()
option(BUILD_SHARED_LIBS "Build pcl_isomatch as a shared library, as PCL itself is" ON)
option(PCL_ISOMATCH_BUILD_APPS "Build the pcl_isomatch_* command-line tools" ON)
option(PCL_ISOMATCH_BUILD_TESTS "Build the GoogleTest suite" ${PCL_ISOMATCH_IS_TOP_LEVEL})
option(PCL_ISOMATCH_BUILD_BENCHMARKS "Build the Google Benchmark binary pcl_isomatch_bench" ${PCL_ISOMATCH_IS_TOP_LEVEL})

# Warnings on for this project's own targets (not for a project that adds it as a subdirectory).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
endif()

include(GNUInstallDirs)
include(cmake/pcl_isomatchDependencies.cmake)
include(cmake/pcl_isomatchSanitizers.cmake)
include(cmake/pcl_isomatchLayering.cmake)

add_library(pcl_isomatch
  src/assignment_kernels.cpp
  src/atomic_file.cpp
  src/batched_shortest_paths.cpp
  src/chi_square_distance.cpp
  src/chi_square_kernels.cpp
  src/cloud_smoothing.cpp
  src/depth_scan_simulation.cpp
  src/esig_estimation.cpp
  src/file_extension.cpp
  src/gdm_histogram_signature.cpp
  src/gdm_histograms.cpp
  src/geodesic_fps.cpp
  src/geodesic_graph.cpp
  src/histogram_correspondence_estimation.cpp
  src/huge_pages.cpp
  src/io_support.cpp
  src/laplace_beltrami_operator.cpp
  src/laplace_beltrami_spectrum.cpp
  src/laplacian_eigenpairs.cpp
  src/linear_assignment.cpp
  src/mesh_io.cpp
  src/mesh_laplacian.cpp
  src/pcd_reading.cpp
  src/point_cloud_laplacian.cpp
  src/point_fields.cpp
  src/poisson_disk_thinning.cpp
  src/shortest_path_search.cpp
  src/signature_matching.cpp
  src/signature_matrix.cpp
  src/signature_parameters.cpp
  src/signature_pipeline.cpp
  src/signature_source.cpp
  src/spectral_descriptors.cpp
  src/spectral_matching.cpp
  src/spectral_point_signature_estimation.cpp
  src/spectral_signature.cpp
  src/surface_area.cpp
  src/surface_loading.cpp
  src/surfel_sampling.cpp
  src/sweep_kernels.cpp
  src/text_values.cpp
  src/unbalanced_assignment.cpp
  src/uniform_grid.cpp
  src/value_range.cpp)
add_library(pcl_isomatch::pcl_isomatch ALIAS pcl_isomatch)
# Before 1.0 every minor version may change the ABI.
set_target_properties(pcl_isomatch PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(pcl_isomatch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pcl_isomatch PUBLIC cxx_std_17)
pcl_isomatch_link_dependencies(pcl_isomatch)
# Spectra (header only) is used by src/ alone, so the installed package does not need it.
find_package(spectra 1.0 REQUIRED CONFIG)
target_link_libraries(pcl_isomatch PRIVATE $<BUILD_INTERFACE:Spectra::Spectra>)

# The retrieval experiments over collections: descriptor caches, dissimilarity matrices, retrieval
# measures and reports, the synthetic collection, and the peer methods (baselines/) of Table 1. An
# optional component of the package; the method itself, pcl_isomatch, does not depend on it.
# The app pcl_isomatch_retrieval has the library's name: the library's target is
# pcl_isomatch_retrieval_library, its file libpcl_isomatch_retrieval, its imported name
# pcl_isomatch::retrieval.
add_library(pcl_isomatch_retrieval_library
  src/retrieval/collection.cpp
  src/retrieval/collection_description.cpp
  src/retrieval/descriptor_cache.cpp
  src/retrieval/dissimilarity_matrix.cpp
  src/retrieval/retrieval.cpp
  src/retrieval/retrieval_method_support.cpp
  src/retrieval/retrieval_methods.cpp
  src/retrieval/retrieval_report.cpp
  src/retrieval/shape_descriptor.cpp
  src/retrieval/spectral_retrieval_methods.cpp
  src/retrieval/synthetic_meshing.cpp
  src/retrieval/synthetic_shapes.cpp
  src/retrieval/baselines/depth_image_descriptor.cpp
  src/retrieval/baselines/global_histograms.cpp
  src/retrieval/baselines/gromov_hausdorff.cpp)
add_library(pcl_isomatch::retrieval ALIAS pcl_isomatch_retrieval_library)
set_target_properties(pcl_isomatch_retrieval_library PROPERTIES
  OUTPUT_NAME pcl_isomatch_retrieval
  EXPORT_NAME retrieval
  # Installed, it finds pcl_isomatch beside it: a consumer's own RUNPATH does not serve the
  # libraries its libraries need.
  INSTALL_RPATH "$ORIGIN"
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(pcl_isomatch_retrieval_library PUBLIC pcl_isomatch PRIVATE pcl_io)
pcl_isomatch_check_layering()

if(PCL_ISOMATCH_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(PCL_ISOMATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
  add_subdirectory(test/package)
  if(PCL_ISOMATCH_BUILD_APPS)
    add_subdirectory(test/apps)
  endif()
endif()
# Fuzz targets over the readers and the pipeline (libFuzzer, clang only) and, with the tests,
# the replay of their corpus and regression inputs by any compiler.
option(PCL_ISOMATCH_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(PCL_ISOMATCH_BUILD_FUZZERS OR PCL_ISOMATCH_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

if(PCL_ISOMATCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/pcl_isomatchInstall.cmake)
