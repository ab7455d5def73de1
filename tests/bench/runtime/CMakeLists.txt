# Runtime benchmarks (Google Benchmark): rollout throughput and the REPS update share.
add_executable(tltl_runtime_bench runtime_bench.cc)
target_link_libraries(tltl_runtime_bench PRIVATE tltl::runtime benchmark::benchmark tltl_warnings)
