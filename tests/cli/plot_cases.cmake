# `tltlc plot` end to end, one case per run in a scratch directory (issue 15).
#
#   cmake -DTLTLC=<tltlc> -DSOURCE_DIR=<repo> -DSCRATCH=<dir> -DCASE=<name> -P plot_cases.cmake
#
# png / svg: the arm's task specs drawn with examples/arm2d/task1_sample.csv into a PNG (its
# magic bytes) or an SVG (an <svg> element), no temporary file left behind, and `--script`
# written beside it naming the picture. regions_only: no trajectory, a PNG. no_gnuplot: with PATH an empty directory, the error
# names gnuplot, the status is 1 and no picture is written. gnuplot_fails: a `gnuplot` on PATH
# that fails: the error names its exit status and an old picture is kept.
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
set(spec "${SOURCE_DIR}/examples/arm2d/task1.tltl")
set(traj "${SOURCE_DIR}/examples/arm2d/task1_sample.csv")

function(expect message)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "${CASE}: ${message}")
  endif()
endfunction()

# Runs `tltlc plot spec traj --x ee[0] --y ee[1] ARGN` in SCRATCH with PATH set to `path`.
function(run path)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "PATH=${path}"
                          "${TLTLC}" plot "${spec}" "${traj}" --x ee[0] --y ee[1] ${ARGN}
                  WORKING_DIRECTORY "${SCRATCH}" TIMEOUT 120
                  RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(rc "${r}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

function(expect_no_temporaries)
  file(GLOB left "${SCRATCH}/.*tmp*")
  list(LENGTH left count)
  expect("temporary files left: ${left}" count EQUAL 0)
endfunction()

if(CASE STREQUAL "png")
  foreach(task task1 task2)
    set(spec "${SOURCE_DIR}/examples/arm2d/${task}.tltl")
    run("$ENV{PATH}" -o ${task}.png --script ${task}.gp)
    expect("${task}: exit status ${rc}: ${err}" rc EQUAL 0)
    file(SIZE "${SCRATCH}/${task}.png" size)
    expect("${task}.png is too small (${size} bytes)" size GREATER 1000)
    file(READ "${SCRATCH}/${task}.png" magic LIMIT 8 HEX)
    expect("${task}.png is not a PNG (${magic})" magic STREQUAL "89504e470d0a1a0a")
    file(READ "${SCRATCH}/${task}.gp" script)
    expect("the script does not name the picture" script MATCHES "set output '${task}.png'")
  endforeach()
  expect_no_temporaries()
elseif(CASE STREQUAL "svg")
  run("$ENV{PATH}" -o task1.svg)
  expect("exit status ${rc}: ${err}" rc EQUAL 0)
  file(READ "${SCRATCH}/task1.svg" svg)
  expect("task1.svg has no <svg> element" svg MATCHES "<svg")
  expect("task1.svg has no circle of the goal" svg MATCHES "circle|path")
  expect_no_temporaries()
elseif(CASE STREQUAL "regions_only")
  execute_process(COMMAND "${TLTLC}" plot "${SOURCE_DIR}/examples/arm2d/task2.tltl" --x ee[0]
                          --y ee[1] -o task2.png
                  WORKING_DIRECTORY "${SCRATCH}" TIMEOUT 120 RESULT_VARIABLE rc ERROR_VARIABLE err)
  expect("exit status ${rc}: ${err}" rc EQUAL 0)
  file(READ "${SCRATCH}/task2.png" magic LIMIT 8 HEX)
  expect("task2.png is not a PNG (${magic})" magic STREQUAL "89504e470d0a1a0a")
elseif(CASE STREQUAL "no_gnuplot")
  file(MAKE_DIRECTORY "${SCRATCH}/empty")
  run("${SCRATCH}/empty" -o task1.png)
  expect("exit status ${rc}, expected 1" rc EQUAL 1)
  expect("the error does not name gnuplot: ${err}"
         err MATCHES "^tltlc: error: gnuplot not found on PATH")
  expect("a picture was written" NOT EXISTS "${SCRATCH}/task1.png")
  # The script alone needs no gnuplot.
  run("${SCRATCH}/empty" --script task1.gp)
  expect("--script without gnuplot: exit status ${rc}: ${err}" rc EQUAL 0)
  expect("no script written" EXISTS "${SCRATCH}/task1.gp")
elseif(CASE STREQUAL "gnuplot_fails")
  file(MAKE_DIRECTORY "${SCRATCH}/bin")
  file(WRITE "${SCRATCH}/bin/gnuplot" "#!/bin/sh\necho 'broken gnuplot' >&2\nexit 3\n")
  file(CHMOD "${SCRATCH}/bin/gnuplot" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  file(WRITE "${SCRATCH}/task1.png" "old picture")
  run("${SCRATCH}/bin" -o task1.png)
  expect("exit status ${rc}, expected 1" rc EQUAL 1)
  expect("the error does not give the exit status: ${err}" err MATCHES "failed with exit status 3")
  file(READ "${SCRATCH}/task1.png" kept)
  expect("the old picture was not kept" kept STREQUAL "old picture")
  expect_no_temporaries()
else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
