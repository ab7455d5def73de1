# File handling of `tltlc emit` and `check`: one case per run, in a scratch directory.
#
#   cmake -DTLTLC=<tltlc> -DSPEC=<a .tltl> -DSCRATCH=<dir> -DCASE=<name> -P output_file_cases.cmake
#
# same_as_input: `-o` naming the spec (directly, as ./spec, a symlink, a hard link) is refused
#   and the spec is kept. cut_short: under `ulimit -f 4` the emit fails, the old header is
#   kept and no temporary file is left. directory: a directory as the spec or the output is
#   "is a directory". pipe_output: `-o /dev/stdout` into a pipe writes the header and does not
#   hang (the output is never read). unchanged: an up-to-date header keeps its time stamp; a
#   header written through a symbolic link keeps the link.
cmake_minimum_required(VERSION 3.25)

file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
file(COPY_FILE "${SPEC}" "${SCRATCH}/s.tltl")
file(READ "${SCRATCH}/s.tltl" spec_text)

# expect(<message> <condition...>): fails the case with <message> unless the condition holds.
function(expect message)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "${CASE}: ${message}")
  endif()
endfunction()

# Runs tltlc ARGN in SCRATCH; sets rc, out and err in the caller.
function(run)
  execute_process(COMMAND "${TLTLC}" ${ARGN} WORKING_DIRECTORY "${SCRATCH}" TIMEOUT 60
                  RESULT_VARIABLE r OUTPUT_VARIABLE o ERROR_VARIABLE e)
  set(rc "${r}" PARENT_SCOPE)
  set(out "${o}" PARENT_SCOPE)
  set(err "${e}" PARENT_SCOPE)
endfunction()

if(CASE STREQUAL "same_as_input")
  file(CREATE_LINK s.tltl "${SCRATCH}/sym.hpp" SYMBOLIC)
  file(CREATE_LINK "${SCRATCH}/s.tltl" "${SCRATCH}/hard.hpp")
  foreach(output s.tltl ./s.tltl "${SCRATCH}/s.tltl" sym.hpp hard.hpp)
    run(emit s.tltl -o ${output})
    expect("-o ${output}: expected exit status 2, got ${rc}" rc EQUAL 2)
    expect("-o ${output}: message: ${err}" err MATCHES "the output is the spec itself")
    file(READ "${SCRATCH}/s.tltl" now)
    expect("-o ${output} replaced the spec" now STREQUAL spec_text)
  endforeach()
elseif(CASE STREQUAL "cut_short")
  file(WRITE "${SCRATCH}/out.hpp" "old header\n")
  execute_process(COMMAND sh -c "ulimit -f 4 && exec \"$0\" emit s.tltl -o out.hpp" "${TLTLC}"
                  WORKING_DIRECTORY "${SCRATCH}" TIMEOUT 60 RESULT_VARIABLE rc
                  ERROR_VARIABLE err)
  expect("a header beyond the file size limit was reported written" NOT rc EQUAL 0)
  expect("message: ${err}" err MATCHES "out.hpp: error: cannot write the header")
  file(READ "${SCRATCH}/out.hpp" now)
  expect("the old header was lost: it now has ${now}" now STREQUAL "old header\n")
  file(GLOB left "${SCRATCH}/.*tmp*")
  expect("temporary files left behind: ${left}" NOT left)
elseif(CASE STREQUAL "directory")
  file(MAKE_DIRECTORY "${SCRATCH}/dir")
  foreach(args "check;dir" "emit;dir;-o;x.hpp" "emit;s.tltl;-o;dir" "eval;s.tltl;dir")
    run(${args})
    expect("${args}: expected exit status 1, got ${rc}" rc EQUAL 1)
    expect("${args}: message: ${err}" err MATCHES "dir: error: (cannot write the header: )?is a directory\n")
  endforeach()
  expect("emit dir wrote a header" NOT EXISTS "${SCRATCH}/x.hpp")
elseif(CASE STREQUAL "pipe_output")
  run(emit s.tltl)
  set(expected "${out}")
  run(emit s.tltl -o /dev/stdout)
  expect("-o /dev/stdout: exit status ${rc}: ${err}" rc EQUAL 0)
  expect("-o /dev/stdout wrote something else than the header" out STREQUAL expected)
elseif(CASE STREQUAL "unchanged")
  run(emit s.tltl -o out.hpp)
  expect("first emit failed: ${err}" rc EQUAL 0)
  execute_process(COMMAND touch -d "2000-01-01 00:00:00" out.hpp WORKING_DIRECTORY "${SCRATCH}")
  run(emit s.tltl -o out.hpp)
  file(TIMESTAMP "${SCRATCH}/out.hpp" after "%Y" UTC)
  expect("an unchanged header was rewritten" after STREQUAL "2000")
  file(WRITE "${SCRATCH}/real.hpp" "old\n")
  file(CREATE_LINK real.hpp "${SCRATCH}/link.hpp" SYMBOLIC)
  run(emit s.tltl -o link.hpp)
  expect("the symbolic link was replaced by a file" IS_SYMLINK "${SCRATCH}/link.hpp")
  file(READ "${SCRATCH}/real.hpp" now)
  file(READ "${SCRATCH}/out.hpp" header)
  expect("the file behind the link was not written" now STREQUAL header)
else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
