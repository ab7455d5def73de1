# tltl::runtime: time-varying linear-Gaussian policies, episodic and step-based REPS,
# deterministic parallel rollouts and the trainer (docs/runtime.md). Headers are included
# as "runtime/<name>.h", so the include root is the repository root.
add_library(tltl_runtime STATIC
  adam.cc
  gaussian_update.cc
  objective.cc
  output_file.cc
  parallel_for.cc
  point_mass.cc
  policy.cc
  policy_run.cc
  progress.cc
  reps_update.cc
  reps_weights.cc
  rng.cc
  trainer.cc
  training_log.cc
  trajectory.cc
  trajectory_csv.cc
)
add_library(tltl::runtime ALIAS tltl_runtime)
# Exported (by the install rules) as tltl::runtime too, the name used in the build tree.
set_target_properties(tltl_runtime PROPERTIES EXPORT_NAME runtime)
include(GNUInstallDirs)
target_include_directories(tltl_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tltl>)
target_compile_features(tltl_runtime PUBLIC cxx_std_20)
# tltl_warnings is build-only, so the target can be exported by the install rules.
target_link_libraries(tltl_runtime
  PUBLIC Eigen3::Eigen fmt::fmt Threads::Threads
  PRIVATE $<BUILD_INTERFACE:tltl_warnings>)
# The headers include each other as "runtime/<name>.h": install them under
# <includedir>/tltl/runtime so that the INSTALL_INTERFACE directory above resolves them.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tltl/runtime
        FILES_MATCHING PATTERN "*.h" PATTERN "examples" EXCLUDE)

# Example: trains the point-mass reaching task and prints progress.
add_executable(tltl_point_mass_demo examples/point_mass_demo.cc)
target_link_libraries(tltl_point_mass_demo PRIVATE tltl::runtime CLI11::CLI11 tltl_warnings)
