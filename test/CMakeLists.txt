# One GoogleTest executable per test_<stage>.cpp, each registered with CTest. The folders mirror
# the targets: test/ the library, test/retrieval/ pcl_isomatch_retrieval, test/tools/ the tools'
# shared command-line code.
find_package(GTest REQUIRED)
# Boost.Graph's Dijkstra is the shortest-path tests' oracle (boost_dijkstra_oracle.h).
find_package(Boost REQUIRED)
include(GoogleTest)

# The tests of FOLDER, each linked with LIBRARY, the target they test.
function(pcl_isomatch_add_tests folder library)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  if(NOT lemon_FOUND)
    list(REMOVE_ITEM test_sources ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_linear_assignment_lemon.cpp)
  endif()
  foreach(test_source ${test_sources})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(${test_name} ${test_source})
    target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${test_name} PRIVATE ${library} pcl_io Boost::headers GTest::gtest_main)
    gtest_discover_tests(${test_name} DISCOVERY_MODE PRE_TEST
      PROPERTIES ENVIRONMENT "PCL_ISOMATCH_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}")
  endforeach()
endfunction()

find_package(lemon QUIET)
pcl_isomatch_add_tests(. pcl_isomatch)
pcl_isomatch_add_tests(retrieval pcl_isomatch::retrieval)
# The tools' shared command-line code is built with the tools.
if(PCL_ISOMATCH_BUILD_APPS)
  pcl_isomatch_add_tests(tools pcl_isomatch_tools)
endif()

# test_linear_assignment_lemon checks the solver against LEMON's min-cost flow, a test-only
# oracle for matrices too large for brute force. Without LEMON it is not built, and CTest reports
# it skipped rather than passing by not running.
if(lemon_FOUND)
  target_include_directories(test_linear_assignment_lemon SYSTEM PRIVATE ${LEMON_INCLUDE_DIRS})
  target_link_libraries(test_linear_assignment_lemon PRIVATE ${LEMON_LIBRARIES})
  # GCC sees an uninitialised copy inside LEMON's SmartDigraph when inlining it: not our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(test_linear_assignment_lemon PRIVATE -Wno-maybe-uninitialized)
  endif()
else()
  message(WARNING "LEMON not found (Debian: liblemon-dev): the assignment solver's network simplex "
                  "oracle tests are skipped")
  add_test(NAME LinearAssignment.NetworkSimplexOracleNeedsLEMON
    COMMAND ${CMAKE_COMMAND} -E echo "skipped: install liblemon-dev to check the solver against LEMON")
  set_tests_properties(LinearAssignment.NetworkSimplexOracleNeedsLEMON PROPERTIES DISABLED TRUE)
endif()

# The sources follow .clang-format. Its layout is that of clang-format 14 (Debian 12's); another
# version may lay out a few lines differently, so without clang-format-14 the check is skipped.
find_program(PCL_ISOMATCH_CLANG_FORMAT clang-format-14)
file(GLOB_RECURSE PCL_ISOMATCH_FORMATTED_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/include/*.h ${PROJECT_SOURCE_DIR}/include/*.hpp
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/*.h
  ${PROJECT_SOURCE_DIR}/apps/*.cpp ${PROJECT_SOURCE_DIR}/apps/*.h
  ${PROJECT_SOURCE_DIR}/test/*.cpp ${PROJECT_SOURCE_DIR}/test/*.h
  ${PROJECT_SOURCE_DIR}/bench/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.h
  ${PROJECT_SOURCE_DIR}/fuzz/*.cpp ${PROJECT_SOURCE_DIR}/fuzz/*.h)
if(PCL_ISOMATCH_CLANG_FORMAT)
  add_test(NAME format.SourcesFollowClangFormat
    COMMAND ${PCL_ISOMATCH_CLANG_FORMAT} --dry-run -Werror ${PCL_ISOMATCH_FORMATTED_SOURCES})
else()
  add_test(NAME format.SourcesFollowClangFormatNeedsClangFormat14
    COMMAND ${CMAKE_COMMAND} -E echo "skipped: install clang-format-14 to check the layout")
  set_tests_properties(format.SourcesFollowClangFormatNeedsClangFormat14 PROPERTIES DISABLED TRUE)
endif()
