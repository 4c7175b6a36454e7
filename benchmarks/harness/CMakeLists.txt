# The sloshing-core and panel-method benchmarks (docs/benchmarks.md): timed runs on standard
# tanks and bodies, the triad bandwidth of the same run, a memory model of each kernel, the
# interFoam comparison. Kernel code (it times kernels through Kokkos' tools), so with a CUDA
# Kokkos it is compiled by nvcc; Eigen on the host only (EIGEN_NO_CUDA), as in the panel drivers.
add_library(shipslosh_bench_harness bench_harness.cpp)
target_include_directories(shipslosh_bench_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(shipslosh_bench_harness PUBLIC shipslosh_host PRIVATE shipslosh_kernel_code shipslosh_warnings)
target_compile_definitions(shipslosh_bench_harness PRIVATE EIGEN_NO_CUDA)
