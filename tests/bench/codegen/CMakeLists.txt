# Code generator benchmarks (Google Benchmark): the generated kernels of the paper's arm tasks,
# single and batch, against the reference interpreter and hand-fused loops. Not a test (ctest
# does not run it). Build and run, from the build directory:
#   cmake --build . --target run_tltl_codegen_bench
# or run tests/bench/codegen/tltl_codegen_bench directly (see docs/benchmarks.md).
set(arm2d ${PROJECT_SOURCE_DIR}/examples/arm2d)
tltl_add_specs(tltl_codegen_bench_specs SPECS ${arm2d}/task1.tltl ${arm2d}/task2.tltl)
# The same kernels in namespace no_errno::<spec>, for the -fno-math-errno variant.
tltl_add_specs(tltl_codegen_bench_specs_no_errno
               SPECS ${arm2d}/task1.tltl ${arm2d}/task2.tltl
               NAMESPACE no_errno)

# The goals are stated for plain -O3 -march=native (no -ffast-math), whatever the build type.
set(bench_flags -O3 -march=native)

# The generated kernels compiled with -fno-math-errno (its own library, so that it sees only
# the no_errno headers).
add_library(tltl_codegen_bench_no_errno STATIC kernels_no_errno.cc)
target_link_libraries(tltl_codegen_bench_no_errno PRIVATE tltl_codegen_bench_specs_no_errno
                                                          tltl_warnings)
target_compile_options(tltl_codegen_bench_no_errno PRIVATE ${bench_flags} -fno-math-errno)

add_executable(tltl_codegen_bench codegen_bench.cc hand_fused.cc read_floor.cc)
target_link_libraries(tltl_codegen_bench PRIVATE tltl_codegen_bench_specs
                                                 tltl_codegen_bench_no_errno tltl_compiler
                                                 benchmark::benchmark tltl_warnings)
target_compile_definitions(tltl_codegen_bench PRIVATE TLTL_BENCH_SPEC_DIR="${arm2d}")
target_compile_options(tltl_codegen_bench PRIVATE ${bench_flags})
# The hand-written baseline turns math errno off for its file, as an expert tuning one loop
# would, so that its sqrt is one instruction (and vectorizes). The generated kernels get no
# such flag: their batch kernels vectorize through detail::lane_sqrt instead.
set_source_files_properties(hand_fused.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# Builds the benchmark and runs it with the settings of docs/benchmarks.md: 5 short
# repetitions, randomly interleaved (robust medians on a shared machine), about 2 minutes.
add_custom_target(run_tltl_codegen_bench
                  COMMAND tltl_codegen_bench --benchmark_repetitions=5 --benchmark_min_time=0.1
                          --benchmark_enable_random_interleaving=true
                          --benchmark_report_aggregates_only=true
                  DEPENDS tltl_codegen_bench
                  USES_TERMINAL
                  COMMENT "Running the code generator benchmarks")

# The gradient and smooth kernels against the value kernel (issue 6, docs/gradients.md):
#   build/bench/tests/bench/codegen/tltl_grad_bench --benchmark_repetitions=5
tltl_add_specs(tltl_grad_bench_specs SPECS ${CMAKE_CURRENT_SOURCE_DIR}/wide_window.tltl)
add_executable(tltl_grad_bench grad_bench.cc)
target_link_libraries(tltl_grad_bench PRIVATE tltl_codegen_bench_specs tltl_grad_bench_specs
                                              benchmark::benchmark tltl_warnings)
target_compile_options(tltl_grad_bench PRIVATE ${bench_flags})

# The kernels over time (signal, prefix, monitor) against the value kernel:
#   build/bench/tests/bench/codegen/tltl_over_time_bench --benchmark_repetitions=5
add_executable(tltl_over_time_bench over_time_bench.cc)
target_link_libraries(tltl_over_time_bench PRIVATE tltl_codegen_bench_specs benchmark::benchmark
                                                   tltl_warnings)
target_compile_options(tltl_over_time_bench PRIVATE ${bench_flags})

# Bounded formulas read only their horizon (issue 16): G[0,w] and F[0,w] G[0,w] at N = 5000,
# single and batch:
#   build/bench/tests/bench/codegen/tltl_horizon_bench --benchmark_repetitions=5
tltl_add_specs(tltl_horizon_bench_specs SPECS ${CMAKE_CURRENT_SOURCE_DIR}/horizon.tltl)
add_executable(tltl_horizon_bench horizon_bench.cc)
target_link_libraries(tltl_horizon_bench PRIVATE tltl_horizon_bench_specs benchmark::benchmark
                                                 tltl_warnings)
target_compile_options(tltl_horizon_bench PRIVATE ${bench_flags})

# Past-time operators against the future formulas of the same shape (issue 13), value kernel
# at N = 500, 5000, 50000 and monitor push:
#   build/bench/tests/bench/codegen/tltl_past_bench --benchmark_repetitions=3
tltl_add_specs(tltl_past_bench_specs SPECS ${CMAKE_CURRENT_SOURCE_DIR}/past.tltl)
add_executable(tltl_past_bench past_bench.cc)
target_link_libraries(tltl_past_bench PRIVATE tltl_past_bench_specs benchmark::benchmark
                                              tltl_warnings)
target_compile_options(tltl_past_bench PRIVATE ${bench_flags})

# The single kernel against the same sweep on precomputed margins, and batch against single
# (issue 16): task 1, task 2 and the three-goal sequence at N = 500, 5000 and 50000:
#   build/bench/tests/bench/codegen/tltl_margins_bench --benchmark_repetitions=3
tltl_add_specs(tltl_margins_bench_specs
               SPECS ${PROJECT_SOURCE_DIR}/tests/codegen/goal_sequence.tltl
                     ${CMAKE_CURRENT_SOURCE_DIR}/margins/task1_margins.tltl
                     ${CMAKE_CURRENT_SOURCE_DIR}/margins/task2_margins.tltl
                     ${CMAKE_CURRENT_SOURCE_DIR}/margins/goals_margins.tltl)
add_executable(tltl_margins_bench margins_bench.cc)
target_link_libraries(tltl_margins_bench PRIVATE tltl_codegen_bench_specs tltl_margins_bench_specs
                                                 benchmark::benchmark tltl_warnings)
target_compile_options(tltl_margins_bench PRIVATE ${bench_flags})

# Formulas of infinite horizon where one compiler's kernels were far behind (issue 16, item 3):
#   build/bench/tests/bench/codegen/tltl_cliffs_bench --benchmark_repetitions=3
tltl_add_specs(tltl_cliffs_bench_specs SPECS ${CMAKE_CURRENT_SOURCE_DIR}/cliffs.tltl)
add_executable(tltl_cliffs_bench cliffs_bench.cc)
target_link_libraries(tltl_cliffs_bench PRIVATE tltl_cliffs_bench_specs benchmark::benchmark
                                                tltl_warnings)
target_compile_options(tltl_cliffs_bench PRIVATE ${bench_flags})

# Atoms over time (issue 16, item 2): the single kernels of task 1, task 2 and the goal
# sequence against the same sweep on precomputed margins (margins_*.tltl):
#   build/bench/tests/bench/codegen/tltl_blocks_bench --benchmark_repetitions=3
tltl_add_specs(tltl_blocks_bench_specs
               SPECS ${arm2d}/task1.tltl ${arm2d}/task2.tltl
                     ${PROJECT_SOURCE_DIR}/tests/codegen/goal_sequence.tltl
                     ${CMAKE_CURRENT_SOURCE_DIR}/margins_task1.tltl
                     ${CMAKE_CURRENT_SOURCE_DIR}/margins_task2.tltl
                     ${CMAKE_CURRENT_SOURCE_DIR}/margins_goals.tltl)
add_executable(tltl_blocks_bench blocks_bench.cc)
target_link_libraries(tltl_blocks_bench PRIVATE tltl_blocks_bench_specs benchmark::benchmark
                                                tltl_warnings)
target_compile_options(tltl_blocks_bench PRIVATE ${bench_flags})
