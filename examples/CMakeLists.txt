# The paper's experiments, built on the runtime and on specs compiled by tltl_add_specs.
add_subdirectory(arm2d)
add_subdirectory(toast)
