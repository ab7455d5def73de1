# Runs one command and compares its stdout and stderr byte for byte with golden files.
#
#   cmake -DCOMMAND="tltlc;check;spec.tltl" -DWORKDIR=<dir> -DEXPECT_RC=<n|nonzero|auto>
#         -DSTDOUT_FILE=<golden or empty> -DSTDERR_FILE=<golden or empty>
#         -DACTUAL_DIR=<dir> [-DSTDIN_FILE=<file>] -P run_golden.cmake
#
# A golden file that does not exist means "expect no output"; IGNORE skips the stream. With the environment variable
# TLTL_BLESS=1 the goldens are rewritten instead of compared (never in CI).
cmake_minimum_required(VERSION 3.25)

# -DSTDIN_FILE=<file> feeds that file to the command's standard input.
set(input_args)
if(STDIN_FILE)
  set(input_args INPUT_FILE "${STDIN_FILE}")
endif()
execute_process(COMMAND ${COMMAND}
                WORKING_DIRECTORY "${WORKDIR}"
                ${input_args}
                OUTPUT_VARIABLE actual_stdout
                ERROR_VARIABLE actual_stderr
                RESULT_VARIABLE rc)

# "auto": a golden stderr that holds an error means exit status 1, otherwise 0.
if(EXPECT_RC STREQUAL "auto")
  set(EXPECT_RC 0)
  if(EXISTS "${STDERR_FILE}" AND NOT "$ENV{TLTL_BLESS}" STREQUAL "1")
    file(READ "${STDERR_FILE}" golden_stderr)
    if(golden_stderr MATCHES ": error: ")
      set(EXPECT_RC 1)
    endif()
  elseif("$ENV{TLTL_BLESS}" STREQUAL "1" AND actual_stderr MATCHES ": error: ")
    set(EXPECT_RC 1)
  endif()
endif()

set(failed FALSE)
if(EXPECT_RC STREQUAL "nonzero")
  if(rc EQUAL 0)
    message(SEND_ERROR "expected a non-zero exit status, got 0")
    set(failed TRUE)
  endif()
elseif(NOT rc STREQUAL EXPECT_RC)
  message(SEND_ERROR "expected exit status ${EXPECT_RC}, got ${rc}")
  set(failed TRUE)
endif()

function(compare stream actual golden)
  if(golden STREQUAL "IGNORE")
    return()
  endif()
  if(golden STREQUAL "")
    if(NOT actual STREQUAL "")
      message(SEND_ERROR "expected no ${stream}, got:\n${actual}")
      set(failed TRUE PARENT_SCOPE)
    endif()
    return()
  endif()
  if("$ENV{TLTL_BLESS}" STREQUAL "1")
    if(actual STREQUAL "" AND NOT EXISTS "${golden}")
      return()
    endif()
    file(WRITE "${golden}" "${actual}")
    message(STATUS "blessed ${golden}")
    return()
  endif()
  set(expected "")
  if(EXISTS "${golden}")
    file(READ "${golden}" expected)
  endif()
  if(NOT actual STREQUAL expected)
    get_filename_component(name "${golden}" NAME)
    file(MAKE_DIRECTORY "${ACTUAL_DIR}")
    file(WRITE "${ACTUAL_DIR}/${name}" "${actual}")
    execute_process(COMMAND diff -u "${golden}" "${ACTUAL_DIR}/${name}"
                    OUTPUT_VARIABLE diff_output)
    message(SEND_ERROR "${stream} differs from ${golden}:\n${diff_output}")
    set(failed TRUE PARENT_SCOPE)
  endif()
endfunction()

compare(stdout "${actual_stdout}" "${STDOUT_FILE}")
compare(stderr "${actual_stderr}" "${STDERR_FILE}")
if(failed)
  message(FATAL_ERROR "golden test failed (to accept the new output: TLTL_BLESS=1 ctest ...)")
endif()
