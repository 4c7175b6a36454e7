// The one translation from a case's tank (geometry, grid, members, probes, solver keys) to the
// sloshing core's setup, shared by the `tank` job and the coupled run.
#pragma once

#include "host/case/tank_case.hpp"
#include "host/tank/section.hpp"
#include "kernels/slosh/api.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shipslosh::tank {

// The grid of `batch` tanks shaped as t (cells and extent).
slosh::GridShape grid_shape(const config::TankSpec& t, int batch = 1);
slosh::FluidParameters fluid_parameters(const config::FluidSpec& fluid);
slosh::PressureSolverSettings pressure_settings(const config::SolverSpec& solver);
slosh::TimeStepSettings step_settings(const config::SolverSpec& solver);

// Tanks that can share one batched solver have equal keys (same cells, same extent).
std::string batch_key(const config::TankSpec& t);

// The faces a tank's members close (and their openings re-open), for entry `tank_index` of a batch.
std::vector<slosh::FacePatch> member_patches(const config::TankSpec& t, int tank_index);

// The cells of the tank's wave probes (their columns) and pressure probes (a sensor's cut into
// the pieces of its rectangle on the wall cells' faces), for entry `tank_index`.
struct ProbeCells {
  std::vector<slosh::ProbeCell> wave;
  std::vector<slosh::PressureProbe> pressure;
};
ProbeCells probe_cells(const config::TankSpec& t, int tank_index);

// A chamfered tank's section, and its cut cells as entry `tank_index` of a batch.
TankSection section_of(const config::TankSpec& t);
slosh::CutGeometry cut_geometry(const config::TankSpec& t, int tank_index);

// A batched solver for same-shaped tanks (equal batch_key), each filled to its still level under
// its initial kinematics, with its members and probes in place.
std::unique_ptr<slosh::TankBatch>
make_tank_batch(const std::vector<const config::TankSpec*>& tanks, const config::FluidSpec& fluid,
                const config::SolverSpec& solver,
                const std::vector<slosh::TankKinematics>& initial);

} // namespace shipslosh::tank
