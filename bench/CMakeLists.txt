# pcl_isomatch_bench: Google Benchmark cases of issue 3 (bench/run_benchmarks.sh runs them).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev, or bench/install_bench_dependencies.sh): "
                 "pcl_isomatch_bench is not built")
  return()
endif()

add_executable(pcl_isomatch_bench
  pcl_isomatch_bench.cpp
  bench_options.cpp
  benchmark_inputs.cpp
  cost_dump.cpp
  cost_matrix_benchmarks.cpp
  laplacian_dump.cpp
  match_benchmarks.cpp
  process_memory.cpp
  quantile_benchmarks.cpp
  retrieval_benchmark.cpp
  shortest_path_benchmarks.cpp
  signature_benchmarks.cpp
  spectral_benchmarks.cpp)
find_package(Boost REQUIRED)
target_link_libraries(pcl_isomatch_bench PRIVATE pcl_isomatch::retrieval pcl_io Boost::headers benchmark::benchmark)
# BM_BoostDijkstra times the tests' own Boost oracle (test/boost_dijkstra_oracle.h) as the peer.
target_include_directories(pcl_isomatch_bench PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_compile_definitions(pcl_isomatch_bench PRIVATE
  PCL_ISOMATCH_BENCH_DEFAULT_CACHE="${CMAKE_CURRENT_BINARY_DIR}/signature_cache"
  PCL_ISOMATCH_BENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  PCL_ISOMATCH_BENCH_BUILD_TYPE="$<CONFIG>")

# The spectral signature's parameter study (bench/spectral_study.sh runs it).
add_executable(pcl_isomatch_spectral_study spectral_parameter_study.cpp)
target_link_libraries(pcl_isomatch_spectral_study PRIVATE pcl_isomatch::retrieval pcl_io)
