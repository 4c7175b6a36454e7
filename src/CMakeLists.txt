# Kernels: the only sources that launch Kokkos work (DESIGN.md: no I/O, YAML or Eigen here).
add_library(shipslosh_kernels
  kernels/common/stream.cpp
  kernels/panel/rankine.cpp
  kernels/slosh/solver.cpp)
target_include_directories(shipslosh_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipslosh_kernels PUBLIC Kokkos::kokkos PRIVATE shipslosh_warnings)
if(SHIPSLOSH_SERIAL)
  target_compile_definitions(shipslosh_kernels PUBLIC SHIPSLOSH_USE_SERIAL)
endif()
# The triad's loop is short enough that where the linker happens to place it moved the measured
# bandwidth by 30 % on the CI machine (45-47 against 63-66 GB/s, docs/benchmarks.md, session 22):
# its function and loops start on 64-byte boundaries, wherever the rest of the binary puts them.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(kernels/common/stream.cpp PROPERTIES
    COMPILE_OPTIONS "-falign-functions=64;-falign-loops=64")
endif()

configure_file(host/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/host/version.hpp @ONLY)

# Host: cases, I/O, CLI glue, jobs.
add_library(shipslosh_host
  host/analysis/linear_sloshing.cpp
  host/case/yaml_reader.cpp
  host/hydro/hydrostatics.cpp
  host/hydro/radiation.cpp
  host/hydro/rankine_solver.cpp
  host/mesh/panel_mesh.cpp
  host/ship/waves.cpp
  host/ship/cummins.cpp
  host/ship/radiation_state_space.cpp
  host/ship/hydro_database.cpp
  host/case/tank_case.cpp
  host/case/hydro_case.cpp
  host/case/run_case.cpp
  host/case/sweep_case.cpp
  host/io/hdf5.cpp
  host/io/recorder.cpp
  host/io/xdmf.cpp
  host/io/progress.cpp
  host/jobs/motion.cpp
  host/jobs/tank_job.cpp
  host/jobs/run_info.cpp
  host/jobs/bench_job.cpp
  host/jobs/hydro_job.cpp
  host/jobs/run_job.cpp
  host/jobs/sweep_job.cpp)
target_include_directories(shipslosh_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                 ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shipslosh_host
  PUBLIC shipslosh_kernels Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES}
  PRIVATE shipslosh_warnings)
target_include_directories(shipslosh_host SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(shipslosh_host PUBLIC ${HDF5_C_DEFINITIONS})

add_executable(shipslosh host/cli/main.cpp)
target_link_libraries(shipslosh PRIVATE shipslosh_host shipslosh_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(shipslosh PRIVATE CLI11::CLI11)
endif()
