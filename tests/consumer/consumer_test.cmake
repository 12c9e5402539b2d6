# The consumer test: installs the build tree into a fresh prefix, configures and builds
# tests/consumer/ against that prefix alone, and flies MISSION with it.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DCONSUMER_DIR=... -DMISSION=... [-DCOMPILER=...
#         -DCXX_FLAGS=... -DLINKER_FLAGS=...] -P consumer_test.cmake
# The compiler and flags are the build's, so that a sanitised build links its consumer.
cmake_minimum_required(VERSION 3.25)
foreach(var BUILD_DIR WORK_DIR CONSUMER_DIR MISSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok\n${out}")
endfunction()

step("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/lib/cmake/simspace/simspaceConfig.cmake"
   AND NOT EXISTS "${prefix}/lib64/cmake/simspace/simspaceConfig.cmake"
   AND NOT EXISTS "${prefix}/lib/x86_64-linux-gnu/cmake/simspace/simspaceConfig.cmake")
  message(FATAL_ERROR "the install wrote no simspaceConfig.cmake under ${prefix}")
endif()
# Only the fresh prefix: the build tree must not be found through the package registry.
step("configure" ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build" -G Ninja
     -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
     -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "-DCMAKE_CXX_COMPILER=${COMPILER}"
     "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
step("build" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
step("flight" "${WORK_DIR}/build/fly_mission" "${MISSION}")
