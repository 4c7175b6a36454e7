# Performance is measured here, never asserted in tests; results go to docs/benchmarks.md.
add_executable(bench_slosh_core slosh_core.cpp)
target_link_libraries(bench_slosh_core PRIVATE shipslosh_host shipslosh_warnings)
add_executable(bench_panel_method panel_method.cpp)
target_link_libraries(bench_panel_method PRIVATE shipslosh_host shipslosh_warnings)
add_executable(bench_slosh_kernels slosh_kernels.cpp)
target_link_libraries(bench_slosh_kernels PRIVATE shipslosh_host shipslosh_warnings)
