// The sloshing core on one execution space: a batch of same-sized rectangular tanks on a MAC grid,
// advanced together under prescribed tank kinematics, all state resident in Space's memory.
#pragma once

#include "kernels/slosh/grid.hpp"
#include "kernels/slosh/loads.hpp"
#include "kernels/slosh/momentum.hpp"
#include "kernels/slosh/pressure.hpp"

#include <array>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipslosh::slosh {

template <class Space> class SloshSolver {
public:
  using memory_space = typename Space::memory_space;
  using KinematicsAt = slosh::KinematicsAt;

  SloshSolver(const GridShape& shape, const FluidParameters& fluid,
              const PressureSolverSettings& pressure, const TimeStepSettings& stepping);

  // Liquid at rest up to `level` [m] above the bottom of each tank, hydrostatic pressure for the
  // apparent gravity of `kin` (its z component).
  void fill(const std::vector<Real>& level, const std::vector<TankKinematics>& kin);
  // Liquid at rest up to a height per cell column: height[(b * nx + i) * ny + j] (0-based i, j),
  // the pressure hydrostatic in each column (a start for free-decay and initial-value problems).
  void fill_columns(const std::vector<Real>& height, const std::vector<TankKinematics>& kin);
  // Advance every tank from time t by dt_outer with as many sub-steps as stability needs.
  void advance(Real t, Real dt_outer, const KinematicsAt& kinematics);
  // Loads at the end of the last step. The pressure of a sub-step belongs to the surface at its
  // start, so the force and moment are extrapolated linearly from the last two sub-steps to
  // the end of the step (second order in time; measured: the force identity of a swayed tank
  // holds to 0.33 % instead of 2.6 % at dt = 5 ms); volume and centroid are those of the end state.
  std::vector<TankLoads> loads();
  // Force and moment of the last sub-step, at its start time (no extrapolation).
  std::vector<TankLoads> substep_loads();
  void set_probes(const std::vector<ProbeCell>& wave, const std::vector<ProbeCell>& pressure);
  // Internal members (baffles, webs, swash bulkheads, plates): close (or re-open) faces.
  // Setup only: copies the face flags through the host once.
  void set_face_patches(const std::vector<FacePatch>& patches);
  void read_probes(std::vector<Real>& wave_height, std::vector<Real>& pressure);

  SloshState save_state() const;
  // A copy of the state kept in Space's memory, to take a step again (a coupling iteration):
  // device-to-device copies only, nothing through the host.
  void remember();
  void rewind();
  // Restores a state saved from a solver of the same shape (members are set separately).
  void restore_state(const SloshState& state);

  const GridShape& shape() const { return shape_; }
  const SloshFields<memory_space>& fields() const { return fields_; }
  // Statistics of the outer step: sub-steps taken, largest pressure iteration count, etc.
  int last_substeps() const { return last_substeps_; }
  StepStatistics last_step() const { return last_; }
  long total_steps() const { return total_steps_; }
  long total_pressure_iterations() const { return total_iterations_; }
  // Multigrid coarse hierarchies built so far (MultigridSettings::rebuild_every).
  long preconditioner_rebuilds() const { return multigrid_.rebuilds(); }

  // One sub-step of length dt with the kinematics already on the device (public for tests).
  StepStatistics step(Real dt);
  // One sub-step of the stable length from time t, kinematics evaluated at its start (advance()).
  StepStatistics step_at(Real t, const KinematicsAt& kinematics);
  void upload_kinematics(const std::vector<TankKinematics>& kin);
  // Largest stable dt for the current velocity field and kinematics; also detects NaN.
  Real stable_dt();
  // A failure message naming the step, the time and the worst cell.
  std::string describe_failure(const std::string& what, long bad_cells) const;

private:
  GridShape shape_;
  FluidParameters fluid_;
  PressureSolverSettings pressure_;
  TimeStepSettings stepping_;
  SloshFields<memory_space> fields_;
  MultigridPreconditioner<Space> multigrid_;
  BatchArray<memory_space> load_sums_;
  BatchArray<memory_space> load_step_, load_prev_; // pressure loads of the last two sub-steps
  Real dt_step_ = 0, dt_prev_ = 0, dt_prev2_ = 0;
  typename BatchArray<memory_space>::HostMirror kin_host_;
  std::vector<TankKinematics> kin_current_;
  Kokkos::View<int*[4], memory_space> wave_cells_, pressure_cells_;
  Vector<memory_space> wave_values_, pressure_values_;
  int sweep_parity_ = 0;
  bool cells_classified_ = false;    // `liquid` is that of the current fraction
  bool sweep_rates_current_ = false; // fields_.surface.sweep_rates are those of the current state
  Kokkos::View<Real*, HostSpace> sweep_rates_host_{"slosh::vof::sweep_rates_host", 3};
  int last_substeps_ = 0;
  long total_steps_ = 0;
  long total_iterations_ = 0;
  StepStatistics last_;
  Real time_ = 0; // simulated time of the state (set by advance)
  struct Backup {
    GridField<memory_space> u, v, w, fraction, pressure, pressure_prev, pressure_prev2, phi;
    BatchArray<memory_space> kinematics, load_step, load_prev;
    std::vector<TankKinematics> kin_current;
    Real dt_step = 0, dt_prev = 0, dt_prev2 = 0, time = 0;
    long total_steps = 0, total_iterations = 0;
    int sweep_parity = 0;
    bool valid = false;
  } backup_;
  Real gravity_magnitude_ = 9.81;
};

} // namespace shipslosh::slosh
