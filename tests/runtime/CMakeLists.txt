# Runtime unit tests (GoogleTest): numerics of REPS, policy, rollouts, trainer, logging.
add_executable(tltl_runtime_tests
  gaussian_update_test.cc
  objective_test.cc
  output_file_test.cc
  parallel_for_test.cc
  point_mass_test.cc
  policy_run_test.cc
  policy_test.cc
  progress_test.cc
  reps_update_test.cc
  reps_weights_test.cc
  rng_test.cc
  rollout_engine_test.cc
  trainer_test.cc
  training_log_test.cc
  trajectory_test.cc
)
target_link_libraries(tltl_runtime_tests PRIVATE tltl::runtime GTest::gtest_main tltl_warnings)
gtest_discover_tests(tltl_runtime_tests DISCOVERY_TIMEOUT 60)
