# Two kinds of code (docs/architecture.md, "Two compilers"):
# - kernel code, which includes Kokkos: the kernels, the Kokkos-free facades over them
#   (TankBatch, KokkosSession), and the few host files that drive the panel kernels. With a CUDA
#   Kokkos it is compiled by nvcc (Kokkos' launcher redirects every command that carries
#   Kokkos::kokkos' KOKKOS_DEPENDENCE definition);
# - host code (src/host), which never includes Kokkos and is compiled by the host compiler
#   alone; it links Kokkos, through shipslosh_kernels, for the link only.
# The kernels: the only sources that launch Kokkos work (no I/O, YAML or Eigen here).
add_library(shipslosh_kernels
  kernels/common/runtime.cpp
  kernels/common/stream.cpp
  kernels/panel/rankine.cpp
  kernels/slosh/solver.cpp
  kernels/slosh/tank_batch.cpp)
target_include_directories(shipslosh_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipslosh_kernels PRIVATE Kokkos::kokkos shipslosh_warnings)
if(SHIPSLOSH_SERIAL)
  target_compile_definitions(shipslosh_kernels PRIVATE SHIPSLOSH_USE_SERIAL)
endif()
# For code that includes kernel headers or Kokkos itself (kernel tests, benchmarks, the panel
# drivers): the kernels with Kokkos' compile options.
add_library(shipslosh_kernel_code INTERFACE)
target_link_libraries(shipslosh_kernel_code INTERFACE shipslosh_kernels Kokkos::kokkos)
if(SHIPSLOSH_SERIAL)
  target_compile_definitions(shipslosh_kernel_code INTERFACE SHIPSLOSH_USE_SERIAL)
endif()
# The triad's loop is short enough that where the linker happens to place it moved the measured
# bandwidth by 30 % on the CI machine (45-47 against 63-66 GB/s, docs/benchmarks.md): its
# function and loops start on 64-byte boundaries, wherever the rest of the binary puts them
# (nvcc_wrapper hands the flags to the host compiler).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang|NVIDIA")
  set_source_files_properties(kernels/common/stream.cpp PROPERTIES
    COMPILE_OPTIONS "-falign-functions=64;-falign-loops=64")
endif()

configure_file(host/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/host/version.hpp @ONLY)

# The host files that drive the panel kernels: they keep matrices in the kernels' memory
# (host/hydro/panel_device.hpp), so they are kernel code.
add_library(shipslosh_panel_drivers OBJECT
  host/hydro/radiation.cpp
  host/hydro/rankine_solver.cpp)
target_include_directories(shipslosh_panel_drivers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                          ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(shipslosh_panel_drivers SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(shipslosh_panel_drivers PRIVATE shipslosh_kernel_code Eigen3::Eigen yaml-cpp
                                                      shipslosh_warnings)
# Eigen runs on the host only here: without EIGEN_NO_CUDA, nvcc would compile every Eigen
# function for the device as well (and warn that each calls host functions).
target_compile_definitions(shipslosh_panel_drivers PRIVATE ${HDF5_C_DEFINITIONS} EIGEN_NO_CUDA)

# Host: cases, I/O, CLI glue, jobs.
add_library(shipslosh_host
  $<TARGET_OBJECTS:shipslosh_panel_drivers>
  host/analysis/linear_sloshing.cpp
  host/analysis/peak_statistics.cpp
  host/analysis/section_sloshing.cpp
  host/case/yaml_reader.cpp
  host/hydro/hydrostatics.cpp
  host/mesh/panel_mesh.cpp
  host/ship/waves.cpp
  host/ship/cummins.cpp
  host/ship/radiation_state_space.cpp
  host/ship/hydro_database.cpp
  host/case/tank_case.cpp
  host/case/hydro_case.cpp
  host/case/run_case.cpp
  host/case/sweep_case.cpp
  host/io/files.cpp
  host/io/hdf5.cpp
  host/io/output_lock.cpp
  host/io/recorder.cpp
  host/io/xdmf.cpp
  host/io/progress.cpp
  host/io/sealed_file.cpp
  host/io/stop_signal.cpp
  host/tank/motion.cpp
  host/tank/section.cpp
  host/tank/setup.cpp
  host/tank/snapshots.cpp
  host/ship/ship_model.cpp
  host/checkpoint/checkpoint.cpp
  host/coupling/coupled_simulation.cpp
  host/coupling/run_output.cpp
  host/jobs/tank_job.cpp
  host/io/run_info.cpp
  host/parallel/processes.cpp
  host/jobs/hydro_job.cpp
  host/jobs/hydro_output.cpp
  host/jobs/run_job.cpp
  host/jobs/sweep_job.cpp
  host/jobs/peaks_job.cpp)
target_include_directories(shipslosh_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shipslosh_host
  PUBLIC shipslosh_kernels Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES}
  PRIVATE shipslosh_warnings)
target_include_directories(shipslosh_host SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
if(SHIPSLOSH_WITH_MPI)
  # MPI's C API only (its C++ bindings are left out), in host code: the kernels never see it.
  target_link_libraries(shipslosh_host PRIVATE MPI::MPI_C)
  set_source_files_properties(host/parallel/processes.cpp PROPERTIES
    COMPILE_DEFINITIONS "SHIPSLOSH_HAVE_MPI;OMPI_SKIP_MPICXX;MPICH_SKIP_MPICXX")
endif()
target_compile_definitions(shipslosh_host PUBLIC ${HDF5_C_DEFINITIONS})

add_executable(shipslosh host/cli/main.cpp)
# `shipslosh bench` is a thin command over the benchmark harness (benchmarks/harness).
target_link_libraries(shipslosh PRIVATE shipslosh_host shipslosh_bench_harness shipslosh_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(shipslosh PRIVATE CLI11::CLI11)
endif()
