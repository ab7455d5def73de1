# The 2-D three-link arm: the environment library, the specs of tasks 1 and 2 (compiled at
# build time), and the training program.
add_library(tltl_arm2d STATIC arm2d.cc)
target_include_directories(tltl_arm2d PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tltl_arm2d PUBLIC tltl::runtime PRIVATE tltl_warnings)

tltl_add_specs(tltl_arm2d_specs SPECS task1.tltl task2.tltl)

add_executable(tltl_arm2d_train train.cc)
target_link_libraries(tltl_arm2d_train PRIVATE tltl_arm2d tltl_arm2d_specs tltl_warnings)
