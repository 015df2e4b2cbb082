# Script run by CTest: install → run an installed tool → configure consumer → build → run. Any
# failing step fails the test.
file(REMOVE_RECURSE ${SCRATCH})
set(PREFIX ${SCRATCH}/prefix)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  set(LAST_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${BUILD_TREE} --prefix ${PREFIX})
# With no environment at all (no LD_LIBRARY_PATH), an installed tool finds the installed library
# by its RPATH.
if(INSTALLED_TOOLS)
  run_step("run installed tool in a clean environment" env -i ${PREFIX}/bin/pcl_isomatch_sample
    ${MESH} ${SCRATCH}/sampled.pcd -samples 200)
  if(NOT EXISTS ${SCRATCH}/sampled.pcd)
    message(FATAL_ERROR "the installed pcl_isomatch_sample wrote no cloud")
  endif()
  # A tool of the retrieval component finds that library too.
  run_step("run installed retrieval tool in a clean environment" env -i ${PREFIX}/bin/pcl_isomatch_depth_images
    ${MESH} ${SCRATCH}/depth)
  if(NOT EXISTS ${SCRATCH}/depth_nx.png)
    message(FATAL_ERROR "the installed pcl_isomatch_depth_images wrote no images")
  endif()
endif()
run_step("configure consumer" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${SCRATCH}/consumer-build
  -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${PREFIX})
run_step("build consumer" ${CMAKE_COMMAND} --build ${SCRATCH}/consumer-build)
run_step("run consumer" ${SCRATCH}/consumer-build/pcl_isomatch_consumer)
if(NOT LAST_OUTPUT MATCHES "dissimilarity: 0")
  message(FATAL_ERROR "consumer printed an unexpected result:\n${LAST_OUTPUT}")
endif()
message(STATUS "${LAST_OUTPUT}")
run_step("run retrieval consumer" ${SCRATCH}/consumer-build/pcl_isomatch_retrieval_consumer)
message(STATUS "${LAST_OUTPUT}")
