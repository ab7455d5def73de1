# Runs the libFuzzer front-end target for a bounded number of runs (the ctest
# fuzz_frontend_libfuzzer): copies the seed corpus (without the reproducers) to a fresh work
# dir in the build tree, so the source tree is never written, and fails when libFuzzer finds
# a crash, a leak or a hang.
#   cmake -DFUZZER=... -DCORPUS=... -DWORK_DIR=... -DDICT=... -DRUNS=... -P run_libfuzzer.cmake
foreach(var FUZZER CORPUS WORK_DIR DICT RUNS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_libfuzzer.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus ${WORK_DIR}/artifacts)
file(GLOB seeds LIST_DIRECTORIES false ${CORPUS}/*)
# The reproducers (crash-*, hang-*) are fuzz_replay's job; as seeds they are slow by design
# and their mutants would use up the run.
list(FILTER seeds EXCLUDE REGEX "/(crash|hang)-[^/]*$")
file(COPY ${seeds} DESTINATION ${WORK_DIR}/corpus)

execute_process(
  COMMAND ${FUZZER} -runs=${RUNS} -max_len=2048 -seed=1 -timeout=5 -rss_limit_mb=2048
          -dict=${DICT} -print_final_stats=1 -artifact_prefix=${WORK_DIR}/artifacts/
          ${WORK_DIR}/corpus
  WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  file(GLOB artifacts ${WORK_DIR}/artifacts/*)
  message(FATAL_ERROR "libFuzzer failed (${result}); reproducers: ${artifacts}")
endif()
