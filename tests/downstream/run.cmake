# Installs the tltl build into a scratch prefix, then configures, builds and runs the
# downstream project in tests/downstream against it.
#   cmake -DBUILD_DIR=<tltl build> -DSCRATCH=<dir> -DCXX=<compiler> -P run.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${SCRATCH}")
set(prefix "${SCRATCH}/prefix")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
# What README.md promises the install puts there.
foreach(installed bin/tltlc share/tltl/plot_train.gp)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "the install did not put ${installed} under ${prefix}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S "${CMAKE_CURRENT_LIST_DIR}" -B "${SCRATCH}/build"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${SCRATCH}/build")
run("${SCRATCH}/build/downstream")
