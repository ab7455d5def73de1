# Compiler tests: unit tests, diagnostics goldens (tests/diagnostics) and end-to-end tests of
# the command line (tests/cli). Goldens are re-blessed with
#   TLTL_BLESS=1 ctest --preset default -L golden
# and the result reviewed with `git diff` before committing.
set(TLTL_GOLDEN_RUNNER ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
set(TLTL_TESTS_DIR ${PROJECT_SOURCE_DIR}/tests)

# tltl_golden_test(NAME RC <n|nonzero> [STDOUT <file>] [STDERR <file>] ARGS <args...>)
# Runs `tltlc ARGS` from the source root (so paths in messages are relative).
function(tltl_golden_test name)
  cmake_parse_arguments(G "" "RC;STDOUT;STDERR" "ARGS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND}
                   "-DCOMMAND=$<TARGET_FILE:tltlc>;${G_ARGS}"
                   -DWORKDIR=${PROJECT_SOURCE_DIR}
                   -DEXPECT_RC=${G_RC}
                   -DSTDOUT_FILE=${G_STDOUT}
                   -DSTDERR_FILE=${G_STDERR}
                   -DACTUAL_DIR=${CMAKE_CURRENT_BINARY_DIR}/actual
                   -P ${TLTL_GOLDEN_RUNNER})
  set_tests_properties(${name} PROPERTIES LABELS golden)
endfunction()

# Diagnostics goldens: tests/diagnostics/NAME.tltl with the exact stderr in NAME.stderr.
# A golden that holds an error means exit status 1; one with only warnings, 0.
file(GLOB diagnostics_specs CONFIGURE_DEPENDS ${TLTL_TESTS_DIR}/diagnostics/*.tltl)
foreach(spec ${diagnostics_specs})
  get_filename_component(stem ${spec} NAME_WE)
  set(golden ${TLTL_TESTS_DIR}/diagnostics/${stem}.stderr)
  tltl_golden_test(diagnostics.${stem} RC auto STDOUT IGNORE STDERR ${golden}
                   ARGS check tests/diagnostics/${stem}.tltl)
endforeach()

include(${TLTL_TESTS_DIR}/cli/cli_tests.cmake)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/CMakeLists.txt)
  add_subdirectory(unit)
endif()
