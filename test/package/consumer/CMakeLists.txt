cmake_minimum_required(VERSION 3.16)
project(pcl_isomatch_consumer LANGUAGES CXX)
# The method alone, as most users take it.
find_package(pcl_isomatch 0.1 REQUIRED)
add_executable(pcl_isomatch_consumer main.cpp)
target_link_libraries(pcl_isomatch_consumer PRIVATE pcl_isomatch::pcl_isomatch)
# The optional component for experiments over collections.
find_package(pcl_isomatch 0.1 REQUIRED COMPONENTS retrieval)
add_executable(pcl_isomatch_retrieval_consumer retrieval_main.cpp)
target_link_libraries(pcl_isomatch_retrieval_consumer PRIVATE pcl_isomatch::retrieval)
