# Performance is measured here, never asserted in tests; results go to docs/benchmarks.md and
# the JSON it cites to benchmarks/results/.
add_executable(bench_slosh_core slosh_core.cpp)
target_link_libraries(bench_slosh_core PRIVATE shipslosh_bench_harness shipslosh_kernel_code shipslosh_warnings)
add_executable(bench_panel_method panel_method.cpp)
target_link_libraries(bench_panel_method PRIVATE shipslosh_bench_harness shipslosh_kernel_code shipslosh_warnings)
add_executable(bench_slosh_kernels slosh_kernels.cpp)
target_link_libraries(bench_slosh_kernels PRIVATE shipslosh_bench_harness shipslosh_kernel_code shipslosh_warnings)
