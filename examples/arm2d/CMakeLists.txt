# The 2-D three-link arm: the environment library, the specs of tasks 1 and 2 (compiled at
# build time), and the training program.
add_library(tltl_arm2d STATIC arm2d.cc)
target_include_directories(tltl_arm2d PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tltl_arm2d PUBLIC tltl::runtime PRIVATE tltl_warnings)

# task2_literal.tltl: the literal reading of the paper's equation (13) (tested, not trained).
# task2_dense.tltl: task 2 with a finite rho_max, for the study's dense TLTL reward.
tltl_add_specs(tltl_arm2d_specs SPECS task1.tltl task2.tltl task2_literal.tltl task2_dense.tltl)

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
# Public: rewards.h takes the layouts from the specs' constants.
target_link_libraries(tltl_arm2d_rewards PUBLIC tltl_arm2d tltl_arm2d_specs PRIVATE tltl_warnings)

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

# The layout pictures of the two tasks, drawn by `tltlc plot` from the specs (goals green,
# obstacles red, the end-effector bounds dashed): build/default/examples/arm2d/task{1,2}_spec.png
# and .svg. Not part of `all`: cmake --build --preset default --target tltl_arm2d_layouts
set(layouts)
foreach(task task1 task2)
  foreach(ext png svg)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/${task}_spec.${ext})
    add_custom_command(OUTPUT ${out}
                       COMMAND tltlc plot ${CMAKE_CURRENT_SOURCE_DIR}/${task}.tltl --x ee[0]
                               --y ee[1] -o ${out}
                       DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${task}.tltl tltlc
                       COMMENT "tltlc plot ${task}.tltl -o ${task}_spec.${ext}" VERBATIM)
    list(APPEND layouts ${out})
  endforeach()
endforeach()
add_custom_target(tltl_arm2d_layouts DEPENDS ${layouts})

# Where the training time goes, per environment step (docs/runtime.md, "Training cost").
add_executable(tltl_arm2d_cost cost.cc)
target_link_libraries(tltl_arm2d_cost PRIVATE tltl_arm2d_rewards tltl_arm2d_exploration
                                              CLI11::CLI11 tltl_warnings)
