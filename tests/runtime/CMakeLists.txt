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

# docs/runtime.md's example is a real file (docs/examples/train_point_mass.cc): it must
# compile as shown, train, and save episodes that `tltlc eval` reads back with the same
# robustness; and the page must show the file verbatim.
tltl_add_specs(tltl_docs_example_specs SPECS ${PROJECT_SOURCE_DIR}/docs/examples/point_mass_reach.tltl)
add_executable(tltl_docs_runtime_example ${PROJECT_SOURCE_DIR}/docs/examples/train_point_mass.cc)
target_link_libraries(tltl_docs_runtime_example PRIVATE tltl::runtime tltl_docs_example_specs
                                                        tltl_warnings)
add_test(NAME docs.runtime_example
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:tltl_docs_runtime_example>"
                 -DDIR_FLAG=none -DTLTLC=$<TARGET_FILE:tltlc>
                 -DAPPROX_EQUAL=$<TARGET_FILE:tltl_approx_equal>
                 -DSPEC=${PROJECT_SOURCE_DIR}/docs/examples/point_mass_reach.tltl -DFORMULA=reach
                 -DEPISODES=10 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/docs_runtime_example
                 -P ${PROJECT_SOURCE_DIR}/tests/examples/eval_episodes.cmake)
set_tests_properties(docs.runtime_example PROPERTIES TIMEOUT 60 LABELS docs)
add_test(NAME docs.runtime_example_in_sync
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/runtime.md
                 -DSOURCE=${PROJECT_SOURCE_DIR}/docs/examples/train_point_mass.cc
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_example_sync.cmake)
set_tests_properties(docs.runtime_example_in_sync PROPERTIES LABELS docs)

# Dense rewards from a spec's prefix kernel, on the same spec.
add_executable(tltl_dense_reward_tests dense_reward_test.cc)
target_link_libraries(tltl_dense_reward_tests PRIVATE tltl::runtime tltl_docs_example_specs
                                                      GTest::gtest_main tltl_warnings)
gtest_discover_tests(tltl_dense_reward_tests DISCOVERY_TIMEOUT 60)
