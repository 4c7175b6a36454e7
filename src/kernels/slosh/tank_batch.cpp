// TankBatch: SloshSolver<ExecSpace> behind the Kokkos-free interface of kernels/slosh/api.hpp.
#include "kernels/slosh/solver.hpp"

namespace shipslosh::slosh {

std::size_t device_bytes_per_tank(const GridShape& g, bool cut_cells) {
  const std::size_t columns = std::size_t(g.nx + 2) * std::size_t(g.ny + 2);
  const std::size_t cells = columns * std::size_t(g.nz + 2);
  const double real_fields = 22 + 8 + 6.0 / 7.0 + (cut_cells ? 5 : 0);
  return std::size_t(real_fields * double(cells * sizeof(Real))) + (cut_cells ? 9 : 8) * cells +
         11 * columns * sizeof(int);
}

struct TankBatch::Solver {
  SloshSolver<ExecSpace> solver;
};

TankBatch::TankBatch(const GridShape& shape, const FluidParameters& fluid,
                     const PressureSolverSettings& pressure, const TimeStepSettings& stepping)
    : solver_(new Solver{SloshSolver<ExecSpace>(shape, fluid, pressure, stepping)}) {}
TankBatch::~TankBatch() = default;
TankBatch::TankBatch(TankBatch&&) noexcept = default;
TankBatch& TankBatch::operator=(TankBatch&&) noexcept = default;

void TankBatch::fill(const std::vector<Real>& level, const std::vector<TankKinematics>& kin) {
  solver_->solver.fill(level, kin);
}
void TankBatch::fill_columns(const std::vector<Real>& height,
                             const std::vector<TankKinematics>& kin) {
  solver_->solver.fill_columns(height, kin);
}
void TankBatch::advance(Real t, Real dt_outer, const TankKinematicsAt& kinematics) {
  solver_->solver.advance(t, dt_outer, kinematics);
}
void TankBatch::advance(Real t, Real dt_outer, const KinematicsAt& kinematics) {
  solver_->solver.advance(t, dt_outer, kinematics);
}
std::vector<TankLoads> TankBatch::loads() { return solver_->solver.loads(); }
std::vector<TankLoads> TankBatch::substep_loads() { return solver_->solver.substep_loads(); }
void TankBatch::set_probes(const std::vector<ProbeCell>& wave,
                           const std::vector<PressureProbe>& pressure) {
  solver_->solver.set_probes(wave, pressure);
}
void TankBatch::set_face_patches(const std::vector<FacePatch>& patches) {
  solver_->solver.set_face_patches(patches);
}

void TankBatch::set_cut_cells(const std::vector<CutGeometry>& geometry) {
  solver_->solver.set_cut_cells(geometry);
}
void TankBatch::read_probes(std::vector<Real>& wave_height, std::vector<Real>& pressure) {
  solver_->solver.read_probes(wave_height, pressure);
}
void TankBatch::set_probe_mean(bool mean) { solver_->solver.set_probe_mean(mean); }
SloshState TankBatch::save_state() const { return solver_->solver.save_state(); }
void TankBatch::remember() { solver_->solver.remember(); }
void TankBatch::rewind() { solver_->solver.rewind(); }
void TankBatch::restore_state(const SloshState& state) { solver_->solver.restore_state(state); }

void TankBatch::interior_fields(int b, std::vector<Real>& fraction,
                                std::vector<Real>& pressure) const {
  const GridShape& g = solver_->solver.shape();
  const auto& fields = solver_->solver.fields();
  // Only tank b comes to the host, not the batch.
  const auto tank = [&](const GridField<MemSpace>& v) {
    return Kokkos::create_mirror_view_and_copy(
        HostSpace(), Kokkos::subview(v, b, Kokkos::ALL, Kokkos::ALL, Kokkos::ALL));
  };
  const auto f = tank(fields.surface.fraction), p = tank(fields.pressure_solve.pressure);
  fraction.clear();
  pressure.clear();
  fraction.reserve(g.cells_per_tank());
  pressure.reserve(g.cells_per_tank());
  for (int i = 1; i <= g.nx; ++i)
    for (int j = 1; j <= g.ny; ++j)
      for (int k = 1; k <= g.nz; ++k) {
        fraction.push_back(f(i, j, k));
        pressure.push_back(p(i, j, k));
      }
}

const GridShape& TankBatch::shape() const { return solver_->solver.shape(); }
int TankBatch::last_substeps() const { return solver_->solver.last_substeps(); }
int TankBatch::last_tank_substeps() const { return solver_->solver.last_tank_substeps(); }
std::vector<Real> TankBatch::last_substep_lengths() const {
  return solver_->solver.last_substep_lengths();
}
StepStatistics TankBatch::last_step() const { return solver_->solver.last_step(); }
long TankBatch::total_steps() const { return solver_->solver.total_steps(); }
long TankBatch::total_pressure_iterations() const {
  return solver_->solver.total_pressure_iterations();
}
long TankBatch::preconditioner_rebuilds() const {
  return solver_->solver.preconditioner_rebuilds();
}

} // namespace shipslosh::slosh
