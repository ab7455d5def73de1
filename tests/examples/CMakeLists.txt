# Tests of the paper's examples.
add_executable(tltl_examples_tests arm2d_test.cc)
target_link_libraries(tltl_examples_tests PRIVATE tltl_arm2d tltl_arm2d_specs GTest::gtest_main)
gtest_discover_tests(tltl_examples_tests DISCOVERY_TIMEOUT 60)

# The compiled arm specs against the reference interpreter on recorded rollouts.
add_executable(tltl_arm2d_interpreter_tests arm2d_interpreter_test.cc)
target_link_libraries(tltl_arm2d_interpreter_tests PRIVATE tltl_arm2d tltl_arm2d_specs
                                                           tltl_compiler GTest::gtest_main)
target_compile_definitions(tltl_arm2d_interpreter_tests PRIVATE
                           TLTL_ARM2D_DIR="${PROJECT_SOURCE_DIR}/examples/arm2d")
gtest_discover_tests(tltl_arm2d_interpreter_tests DISCOVERY_TIMEOUT 60)

# The comparison rewards of the 2-D arm study on constructed trajectories.
add_executable(tltl_rewards_tests rewards_test.cc)
target_link_libraries(tltl_rewards_tests PRIVATE tltl_arm2d_rewards tltl_arm2d_specs tltl_warnings
                                                 GTest::gtest_main)
gtest_discover_tests(tltl_rewards_tests DISCOVERY_TIMEOUT 60)
# The reward-comparison study in --quick mode: outputs written, TLTL learning improves.
add_test(NAME arm2d_study_quick
         COMMAND tltl_arm2d_study --quick --out ${CMAKE_CURRENT_BINARY_DIR}/study_quick)
set_tests_properties(arm2d_study_quick PROPERTIES TIMEOUT 120 LABELS example)

# The gradient learner of the 2-D arm: BPTT against finite differences, Adam, short runs.
add_executable(tltl_gradient_learner_tests gradient_learner_test.cc)
target_link_libraries(tltl_gradient_learner_tests PRIVATE tltl_arm2d_gradient tltl_arm2d_specs
                      tltl_warnings GTest::gtest_main)
gtest_discover_tests(tltl_gradient_learner_tests DISCOVERY_TIMEOUT 60)

# The toast-placing example (examples/toast); the interpreter comparison runs `tltlc eval`.
add_executable(tltl_toast_tests toast_test.cc)
target_link_libraries(tltl_toast_tests PRIVATE tltl_toast tltl_toast_specs tltl_warnings
                                               GTest::gtest_main)
target_compile_definitions(tltl_toast_tests PRIVATE TLTL_TLTLC="$<TARGET_FILE:tltlc>"
                           TLTL_TOAST_SPEC="${PROJECT_SOURCE_DIR}/examples/toast/toast.tltl")
add_dependencies(tltl_toast_tests tltlc)
gtest_discover_tests(tltl_toast_tests DISCOVERY_TIMEOUT 60)
# The toast trainer end to end: the paper's run (80 iterations x 10 samples, seed 1) learns
# the task with the TLTL reward; a bad flag value is an error (exit status 2) that names it.
add_test(NAME toast_train_tltl
         COMMAND tltl_toast_train --reward tltl --csv ${CMAKE_CURRENT_BINARY_DIR}/toast_tltl.csv)
set_tests_properties(toast_train_tltl PROPERTIES PASS_REGULAR_EXPRESSION " (8|9|10)/10 succeed"
                                                 TIMEOUT 120 LABELS example)
add_test(NAME toast_train_bad_flag COMMAND tltl_toast_train --reward nope)
set_tests_properties(toast_train_bad_flag PROPERTIES WILL_FAIL TRUE LABELS example)
add_test(NAME toast_train_bad_flag_message COMMAND tltl_toast_train --iterations 0)
set_tests_properties(toast_train_bad_flag_message PROPERTIES
                     PASS_REGULAR_EXPRESSION "bad value for --iterations: 0" LABELS example)
