# Unit tests of the tltlc front end (GoogleTest): lexer, parser, sema, normalization, interval
# arithmetic, the reference interpreter (against an independent brute-force oracle), the
# trajectory CSV and .npy readers, `tltlc plot`'s regions and script, the generated header's
# per-step cost line and its layout, names and escaping, the loops of wide vector sums, and the
# time loops of past-time formulas, the square roots after the sweep and the top layer after the
# loop.
add_executable(tltl_frontend_tests
  argument_sweep_test.cc
  cost_line_test.cc
  header_layout_test.cc
  helpers_test.cc
  infinity_check_test.cc
  interpreter_cost_test.cc
  interpreter_test.cc
  interval_test.cc
  lexer_test.cc
  normalize_test.cc
  npy_reader_test.cc
  parser_test.cc
  plot_test.cc
  sema_test.cc
  test_util.h
  time_loops_test.cc
  top_layer_test.cc
  trajectory_csv_test.cc
  value_coverage_test.cc
  vector_loops_test.cc
)
target_link_libraries(tltl_frontend_tests PRIVATE tltl_compiler GTest::gtest_main tltl_warnings)
target_compile_definitions(tltl_frontend_tests PRIVATE TLTL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(tltl_frontend_tests PRIVATE ${PROJECT_SOURCE_DIR}/compiler)
gtest_discover_tests(tltl_frontend_tests DISCOVERY_TIMEOUT 60)
