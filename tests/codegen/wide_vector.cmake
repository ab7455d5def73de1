# Wide vectors (issue 17: 13): `state x[65536]` with norm(x) gave a 33 MB header that g++ -O2
# did not compile in 5 minutes. Its sums are loops now: the header stays small, compiles with
# strict warnings at -O2 in seconds, and every kernel kind agrees with the interpreter
# (wide_vector_driver.cc), as for dist and dot with a constant vector of 16384 components.
#
#   cmake -DTLTLC=<tltlc> -DCXX=<c++> -DSOURCE_DIR=<repo> -DSCRATCH=<dir> -P wide_vector.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
file(WRITE "${SCRATCH}/wide_a.tltl" "spec wide_a\nstate x[65536]\nformula n = G (norm(x) < 150)\n")
string(REPEAT "0.25, -0.5, 0.75, " 5461 values)  # 16383 components, then one more
file(WRITE "${SCRATCH}/wide_b.tltl"
     "spec wide_b\nstate v[16384], w\nconst c = [${values}1]\n"
     "formula d = F (dist(v, c) > 1)\n"
     "formula t = G (dot(v, c) > -50) && F[0, 2] (norm(v - w) < 200)\n")
foreach(spec wide_a wide_b)
  execute_process(COMMAND "${TLTLC}" emit ${spec}.tltl -o ${spec}.hpp
                  WORKING_DIRECTORY "${SCRATCH}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tltlc emit ${spec}.tltl failed: ${err}")
  endif()
  file(SIZE "${SCRATCH}/${spec}.hpp" size)
  message(STATUS "${spec}.hpp: ${size} bytes")
  if(size GREATER 1000000)  # wide_b holds two tables of 16384 constants
    message(FATAL_ERROR "${spec}.hpp is ${size} bytes (the sums should be loops)")
  endif()
endforeach()
execute_process(COMMAND "${CXX}" -std=c++17 -Wall -Wextra -Wshadow -Werror -pedantic -O2
                        -I${SCRATCH} -o ${SCRATCH}/driver
                        ${SOURCE_DIR}/tests/codegen/wide_vector_driver.cc
                TIMEOUT 240 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the driver does not compile (${rc}): ${err}")
endif()
execute_process(COMMAND ${SCRATCH}/driver write ${SCRATCH} RESULT_VARIABLE rc)
foreach(spec a b)
  execute_process(COMMAND "${TLTLC}" eval wide_${spec}.tltl traj_${spec}.csv
                  WORKING_DIRECTORY "${SCRATCH}" RESULT_VARIABLE rc
                  OUTPUT_FILE "${SCRATCH}/eval_${spec}.txt" ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tltlc eval wide_${spec}.tltl failed: ${err}")
  endif()
endforeach()
execute_process(COMMAND ${SCRATCH}/driver check ${SCRATCH} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the kernels disagree with the interpreter")
endif()
