# The toast-placing task: the environment library (Baxter's arm kinematics, the gripper, the
# comparison reward), its spec (compiled at build time), and the training program.
tltl_add_specs(tltl_toast_specs SPECS toast.tltl)

add_library(tltl_toast STATIC toast.cc)
target_include_directories(tltl_toast PUBLIC ${PROJECT_SOURCE_DIR})
# Public: toast.h takes the scene's regions from the spec's constants.
target_link_libraries(tltl_toast PUBLIC tltl::runtime tltl_toast_specs PRIVATE tltl_warnings)

add_executable(tltl_toast_train train.cc)
target_link_libraries(tltl_toast_train PRIVATE tltl_toast tltl_toast_specs CLI11::CLI11 tltl_warnings)
