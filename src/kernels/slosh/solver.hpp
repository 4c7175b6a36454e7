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
  using TankKinematicsAt = slosh::TankKinematicsAt;

  SloshSolver(const GridShape& shape, const FluidParameters& fluid,
              const PressureSolverSettings& pressure, const TimeStepSettings& stepping);

  // Liquid at rest up to `level` [m] above the bottom of each tank, hydrostatic pressure for the
  // apparent gravity of `kin` (its z component).
  void fill(const std::vector<Real>& level, const std::vector<TankKinematics>& kin);
  // Liquid at rest up to a height per cell column: height[(b * nx + i) * ny + j] (0-based i, j),
  // the pressure hydrostatic in each column (a start for free-decay and initial-value problems).
  void fill_columns(const std::vector<Real>& height, const std::vector<TankKinematics>& kin);
  // Advance every tank from time t by dt_outer, each with as many sub-steps as its own stability
  // needs: a launch steps the tanks that have not reached t + dt_outer, the others sit it out
  // (kernels skip them), so that a tank takes the steps it would take alone.
  void advance(Real t, Real dt_outer, const TankKinematicsAt& kinematics);
  // The same with the kinematics of all tanks at one time (asked once per distinct time).
  void advance(Real t, Real dt_outer, const KinematicsAt& kinematics);
  // Loads at the end of the last step. The pressure of a sub-step belongs to the surface at its
  // start, so the force and moment are extrapolated linearly from the last two sub-steps to
  // the end of the step (second order in time; measured: the force identity of a swayed tank
  // holds to 0.33 % instead of 2.6 % at dt = 5 ms); volume and centroid are those of the end state.
  std::vector<TankLoads> loads();
  // Force and moment of the last sub-step, at its start time (no extrapolation).
  std::vector<TankLoads> substep_loads();
  void set_probes(const std::vector<ProbeCell>& wave, const std::vector<PressureProbe>& pressure);
  // Internal members (baffles, webs, swash bulkheads, plates): close (or re-open) faces.
  // Setup only: copies the face flags through the host once.
  void set_face_patches(const std::vector<FacePatch>& patches);
  // The cut cells of prismatic tanks (api.hpp, CutGeometry): before fill and face patches.
  void set_cut_cells(const std::vector<CutGeometry>& geometry);
  // The probes' values: at the end of the last step, or with `mean` set, each probe's mean over
  // its tank's sub-steps since the read before (each sub-step's value weighted by its length;
  // the value at the end of the last step where the tank has taken none). Read again with no
  // sub-step between, the means are those of the first read (several batch members read one
  // group). remember() and rewind() keep the partial sums; a saved state carries none, since the
  // jobs read the probes before every checkpoint.
  void read_probes(std::vector<Real>& wave_height, std::vector<Real>& pressure);
  void set_probe_mean(bool mean);

  SloshState save_state() const;
  // A copy of the state kept in Space's memory, to take a step again (a coupling iteration):
  // device-to-device copies only, nothing through the host.
  void remember();
  void rewind();
  // Restores a state saved from a solver of the same shape (members are set separately).
  void restore_state(const SloshState& state);

  const GridShape& shape() const { return shape_; }
  const SloshFields<memory_space>& fields() const { return fields_; }
  // Statistics of the outer step: the launches (the most sub-steps of any tank), the sub-steps
  // of all tanks together, each tank's last sub-step, the largest pressure iteration count.
  int last_substeps() const { return last_substeps_; }
  int last_tank_substeps() const { return last_tank_substeps_; }
  const std::vector<Real>& last_substep_lengths() const { return dt_step_; }
  StepStatistics last_step() const { return last_; }
  long total_steps() const { return total_steps_; }
  long total_pressure_iterations() const { return total_iterations_; }
  // Multigrid coarse hierarchies built so far (MultigridSettings::rebuild_every).
  long preconditioner_rebuilds() const { return multigrid_.rebuilds(); }

  // One sub-step of length dt of every tank with the kinematics already set (public for tests).
  StepStatistics step(Real dt);
  // One sub-step of tank b of length dt[b]; a tank with dt[b] = 0 sits it out.
  StepStatistics step(const std::vector<Real>& dt);
  // One sub-step of every tank, of the stable length of the batch, from time t, kinematics
  // evaluated at its start.
  StepStatistics step_at(Real t, const KinematicsAt& kinematics);
  void upload_kinematics(const std::vector<TankKinematics>& kin);
  // Each tank's largest stable dt for its current velocity field and kinematics; also detects
  // NaN. stable_dt: the smallest of them.
  std::vector<Real> stable_dts();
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
  // Per tank: its last three sub-steps (0 before the first), the order of its next sweeps.
  std::vector<Real> dt_step_, dt_prev_, dt_prev2_;
  std::vector<int> sweep_parity_;
  std::vector<TankKinematics> kin_current_;
  std::vector<Real> gravity_magnitude_; // |g_app| of each tank's current kinematics
  Kokkos::View<int*[4], memory_space> wave_cells_, pressure_cells_;
  SensorPieces<memory_space> sensor_pieces_; // the sensors' pieces, probe by probe
  Vector<memory_space> wave_values_, pressure_values_;
  // The probes' running sums of value x sub-step, and each tank's time in them (set_probe_mean).
  bool probe_mean_ = false;
  Vector<memory_space> wave_sums_, pressure_sums_;
  std::vector<Real> probe_elapsed_;
  std::vector<int> wave_tank_, pressure_tank_;
  bool probe_means_current_ = false; // last_*_means_ are those of the current state
  std::vector<Real> last_wave_means_, last_pressure_means_;
  bool cells_classified_ = false;    // `liquid` is that of the current fraction
  bool sweep_rates_current_ = false; // fields_.surface.sweep_rates are those of the current state
  typename BatchArray<memory_space>::HostMirror sweep_rates_host_;
  int last_substeps_ = 0, last_tank_substeps_ = 0;
  long total_steps_ = 0;
  long total_iterations_ = 0;
  StepStatistics last_;
  Real time_ = 0; // simulated time of the state (set by advance)
  struct Backup {
    GridField<memory_space> u, v, w, fraction, pressure, pressure_prev, pressure_prev2, phi;
    BatchArray<memory_space> kinematics, load_step, load_prev;
    Vector<memory_space> wave_sums, pressure_sums;
    std::vector<Real> probe_elapsed, last_wave_means, last_pressure_means;
    bool probe_means_current = false;
    std::vector<TankKinematics> kin_current;
    std::vector<Real> dt_step, dt_prev, dt_prev2;
    std::vector<int> sweep_parity;
    Real time = 0;
    long total_steps = 0, total_iterations = 0;
    bool valid = false;
  } backup_;

  // The probes' values at the current state, into wave_values_ and pressure_values_.
  void evaluate_probes();
  // Adds the probes' values of the launch just taken to their sums (set_probe_mean).
  void add_to_probe_sums(const std::vector<Real>& dt);
  // The host copy of the kinematics (and gravity magnitudes) from kin; nothing copied yet.
  void set_kinematics(const std::vector<TankKinematics>& kin);
  // The liquid flags of the current fraction (and the cut cells' level fractions).
  void classify();
  // The transport's split sweeps of this launch, each tank in its own order.
  void sweep_fractions(const int tanks_of_parity[2]);
};

} // namespace shipslosh::slosh
