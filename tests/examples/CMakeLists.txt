# Tests of the paper's examples.
add_executable(tltl_examples_tests arm2d_test.cc)
target_link_libraries(tltl_examples_tests PRIVATE tltl_arm2d tltl_arm2d_specs GTest::gtest_main)
gtest_discover_tests(tltl_examples_tests DISCOVERY_TIMEOUT 60)
