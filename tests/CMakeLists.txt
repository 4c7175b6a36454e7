find_package(Catch2 3 REQUIRED)
include(Catch)

# One shared main (tests/main.cpp) initialises Kokkos; every test executable links it.
add_library(shipslosh_test_main OBJECT main.cpp)
target_link_libraries(shipslosh_test_main PUBLIC Catch2::Catch2 Kokkos::kokkos)

function(shipslosh_test name label)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:shipslosh_test_main>)
  target_link_libraries(${name} PRIVATE shipslosh_host Catch2::Catch2 shipslosh_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SHIPSLOSH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHIPSLOSH_EXE="$<TARGET_FILE:shipslosh>")
  catch_discover_tests(${name}
    PROPERTIES LABELS ${label} ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=2"
    DISCOVERY_MODE PRE_TEST)
endfunction()

shipslosh_test(test_case_unit unit host/case/test_yaml_reader.cpp host/case/test_bad_inputs.cpp)
add_dependencies(test_case_unit shipslosh)
shipslosh_test(test_io_unit unit host/io/test_hdf5_roundtrip.cpp host/io/test_progress.cpp)
shipslosh_test(test_jobs_unit unit host/jobs/test_motion.cpp host/cli/test_cli.cpp
  host/jobs/test_hydro_job.cpp)
add_dependencies(test_jobs_unit shipslosh)
shipslosh_test(test_hydro_unit unit host/mesh/test_panel_mesh.cpp host/hydro/test_hydrostatics.cpp
  kernels/panel/test_rankine.cpp kernels/panel/test_green_wave.cpp)
shipslosh_test(test_ship_unit unit host/ship/test_ship_model.cpp)
shipslosh_test(test_coupled_validation validation host/ship/test_coupled.cpp)
shipslosh_test(test_hydro_validation validation host/hydro/test_hemisphere_hulme.cpp
  kernels/panel/test_sphere_added_mass.cpp kernels/panel/test_green_wave_range.cpp
  kernels/panel/test_finite_depth_green.cpp host/hydro/test_finite_depth_cylinder.cpp
  host/hydro/test_field_potential.cpp)
shipslosh_test(test_slosh_unit unit kernels/slosh/test_rest_and_conservation.cpp
  kernels/slosh/test_batch.cpp kernels/slosh/test_pressure_solver.cpp
  kernels/slosh/test_symmetry.cpp kernels/slosh/test_advection.cpp)
shipslosh_test(test_slosh_validation validation kernels/slosh/test_forced_sway.cpp
  kernels/slosh/test_free_decay.cpp kernels/slosh/test_static_and_filled.cpp
  kernels/slosh/test_violent_conservation.cpp kernels/slosh/test_momentum_balance.cpp)
shipslosh_test(test_slow slow kernels/slosh/test_convergence_slow.cpp
  kernels/panel/test_green_wave_slow.cpp host/hydro/test_finite_depth_cylinder_slow.cpp)
