# Window-reduction benchmark (Google Benchmark): the generated G[0,h] kernel's plain scan
# against a monotonic deque and the van Herk/Gil-Werman block algorithm. Not a ctest test.
tltl_add_specs(tltl_window_bench_specs SPECS windows.tltl)

add_executable(tltl_window_bench window_bench.cc)
target_link_libraries(tltl_window_bench PRIVATE tltl_window_bench_specs benchmark::benchmark
                                                tltl_warnings)
target_compile_options(tltl_window_bench PRIVATE -O3 -march=native)
