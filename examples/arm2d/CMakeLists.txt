# The 2-D three-link arm: the environment library, the specs of tasks 1 and 2 (compiled at
# build time), and the training program.
add_library(tltl_arm2d STATIC arm2d.cc)
target_include_directories(tltl_arm2d PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tltl_arm2d PUBLIC tltl::runtime PRIVATE tltl_warnings)

# task2_literal.tltl: the literal reading of the paper's equation (13) (tested, not trained).
tltl_add_specs(tltl_arm2d_specs SPECS task1.tltl task2.tltl task2_literal.tltl)

# The initial policy and the exploration flags shared by the training programs.
add_library(tltl_arm2d_exploration STATIC exploration.cc)
target_link_libraries(tltl_arm2d_exploration PUBLIC tltl::runtime CLI11::CLI11
                                             PRIVATE tltl_arm2d tltl_warnings)

add_executable(tltl_arm2d_train train.cc)
target_link_libraries(tltl_arm2d_train PRIVATE tltl_arm2d tltl_arm2d_exploration tltl_arm2d_specs
                                               CLI11::CLI11 tltl_warnings)

# The comparison rewards of the paper (discrete, continuous; task 2's goal-order tracking) and
# the reward-comparison study (docs/results.md).
add_library(tltl_arm2d_rewards STATIC rewards.cc)
target_link_libraries(tltl_arm2d_rewards PUBLIC tltl_arm2d PRIVATE tltl_arm2d_specs tltl_warnings)

add_executable(tltl_arm2d_study study.cc)
target_link_libraries(tltl_arm2d_study PRIVATE tltl_arm2d_rewards tltl_arm2d_exploration
                                               tltl_arm2d_specs CLI11::CLI11 tltl_warnings)

# The gradient-based learner (docs/gradient-learner.md): backpropagation through time of the
# arm model and Adam on the feed-forward terms; tltl_arm2d_grad compares it with REPS.
add_library(tltl_arm2d_gradient STATIC arm2d_gradient.cc)
target_link_libraries(tltl_arm2d_gradient PUBLIC tltl_arm2d PRIVATE tltl_warnings)
add_executable(tltl_arm2d_grad grad_train.cc)
target_link_libraries(tltl_arm2d_grad PRIVATE tltl_arm2d_gradient tltl_arm2d_specs CLI11::CLI11
                                              tltl_warnings)

# Where the training time goes, per environment step (docs/runtime.md, "Training cost").
add_executable(tltl_arm2d_cost cost.cc)
target_link_libraries(tltl_arm2d_cost PRIVATE tltl_arm2d_rewards tltl_arm2d_exploration
                                              CLI11::CLI11 tltl_warnings)
