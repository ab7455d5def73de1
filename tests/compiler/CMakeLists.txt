# Compiler tests: unit tests, diagnostics goldens (tests/diagnostics) and end-to-end tests of
# the command line (tests/cli). tltl_golden_test is defined in tests/CMakeLists.txt.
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
