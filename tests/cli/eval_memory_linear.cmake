# The interpreter's memory grows with what it evaluates: 3000 formulas `F (s > i)` on 255
# steps (the dense memo allocated 3.4 GB for them) evaluate under a 1 GB address-space limit.
#
#   cmake -DTLTLC=<tltlc> -DSCRATCH=<dir> -P eval_memory_linear.cmake
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
set(spec "state s\n")
foreach(i RANGE 1 3000)
  string(APPEND spec "formula f${i} = F (s > ${i})\n")
endforeach()
file(WRITE "${SCRATCH}/many.tltl" "${spec}")
set(csv "")
foreach(i RANGE 1 255)
  string(APPEND csv "${i}\n")
endforeach()
file(WRITE "${SCRATCH}/steps.csv" "${csv}")
execute_process(COMMAND sh -c "ulimit -v 1000000 && exec \"$0\" eval many.tltl steps.csv"
                        "${TLTLC}"
                WORKING_DIRECTORY "${SCRATCH}" TIMEOUT 120 RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "eval under a 1 GB limit failed (exit status ${rc}): ${err}")
endif()
string(REGEX MATCHALL "\n" lines "${out}")
list(LENGTH lines count)
if(NOT count EQUAL 3000 OR NOT out MATCHES "^f1 254\n" OR NOT out MATCHES "\nf3000 -2745\n$")
  message(FATAL_ERROR "unexpected values (${count} lines): ${out}")
endif()
