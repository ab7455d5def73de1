# Runs an example program with --trajectories DIR, then `tltlc eval` on every episode CSV it
# wrote, and checks that the interpreter's robustness equals the one the program reported in
# DIR/robustness.csv (the generated kernel's) to a relative 1e-12 (APPROX_EQUAL).
#   cmake "-DCOMMAND=prog;arg;..." -DTLTLC=<tltlc> -DAPPROX_EQUAL=<approx_equal>
#         -DSPEC=<spec.tltl> -DFORMULA=<name> -DWORKDIR=<dir> -DEPISODES=<k> -P eval_episodes.cmake
cmake_minimum_required(VERSION 3.25)
# -DDIR_FLAG=none passes the directory as a plain argument instead of --trajectories DIR.
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
set(dir_args --trajectories episodes)
if(DIR_FLAG STREQUAL "none")
  set(dir_args episodes)
endif()
execute_process(COMMAND ${COMMAND} ${dir_args} WORKING_DIRECTORY "${WORKDIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "program failed (${rc}): ${COMMAND}\n${out}\n${err}")
endif()
file(STRINGS "${WORKDIR}/episodes/robustness.csv" rows)
list(POP_FRONT rows header)
if(NOT header STREQUAL "episode,robustness")
  message(FATAL_ERROR "robustness.csv header: '${header}'")
endif()
list(LENGTH rows count)
if(NOT count EQUAL EPISODES)
  message(FATAL_ERROR "expected ${EPISODES} episodes in robustness.csv, got ${count}")
endif()
foreach(row IN LISTS rows)
  string(REPLACE "," ";" cells "${row}")
  list(GET cells 0 episode)
  list(GET cells 1 expected)
  execute_process(COMMAND "${TLTLC}" eval "${SPEC}" "episodes/episode_${episode}.csv"
                          --formula ${FORMULA}
                  WORKING_DIRECTORY "${WORKDIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE value
                  ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tltlc eval failed on episode ${episode} (${rc}):\n${err}")
  endif()
  execute_process(COMMAND "${APPROX_EQUAL}" "${value}" "${expected}" RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "episode ${episode}: tltlc eval gives ${value}, the program ${expected}\n${err}")
  endif()
  message(STATUS "episode ${episode}: ${FORMULA} = ${value} (program and tltlc eval agree)")
endforeach()
