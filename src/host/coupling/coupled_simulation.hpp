// The coupled simulation (docs/coupling.md): ships in waves, each with its computed tanks. A case
// with several wave frequencies or modes is a batch of independent runs advanced together, and
// several cases (the points of a sweep, `members`) can be one batch too, each with its own ship
// model; the tanks of the same shape, of every run of every member, share one batched sloshing
// solver. One coupling step:
//   predict     each ship's motion over the step (constant, then linearly varying, acceleration)
//   tanks       every tank group advances under its runs' predicted motion
//   loads       each run's tank loads: the dynamic part, and the remainder exchanged explicitly
//   (repeated for coupling_iterations passes, the tanks rewound in between)
//   ships       each ship takes its step under waves, tank loads and roll damping
//   statistics  steady-state fits and motion statistics
#pragma once

#include "host/case/run_case.hpp"
#include "host/checkpoint/checkpoint.hpp"
#include "host/ship/ship_model.hpp"
#include "host/ship/waves.hpp"
#include "host/tank/motion.hpp"
#include "kernels/slosh/api.hpp"

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace shipslosh::coupling {

using ship::Matrix6;
using ship::Vector6;
using ship::Vector6c;

// One run of the batch and, for regular waves, its steady-state amplitudes: complex amplitudes of
// e^{-i omega t} per unit wave amplitude, fitted over the case's last `steady_periods` periods.
struct RunResult {
  std::string name; // "coupled_3", or "" for a single run
  config::TankMode mode = config::TankMode::coupled;
  double omega = 0;  // [rad/s], 0 unless regular waves
  Vector6c response; // motions of G [m/m, rad/m]
  // |response - the same fit over the steady periods before| / |response|: small once settled
  static constexpr double not_measured = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 6> response_change{not_measured, not_measured, not_measured,
                                        not_measured, not_measured, not_measured};
  Vector6c reference;  // frequency-domain RAO of the frozen (loaded, rigid-liquid) ship
  Vector6c tank_load;  // sum of the tanks' dynamic force and moment about G [N/m, N m/m]
  Vector6c excitation; // wave excitation about G, as applied [N/m, N m/m]
  std::array<double, 6> mean{}, std_dev{}, max_abs{}; // statistics of the motions of G
};

// Least-squares amplitude of x(t) ~ c0 + c1 (t - t_ref) + Re[z e^{-i w t}] (z = c2 + i c3),
// accumulated sample by sample. The mean and trend take up the drift of the unrestrained motions
// (surge, sway, yaw keep the velocity the ramp gave them), which would otherwise leak into z.
class HarmonicFit {
public:
  void add(double t, double w, const Vector6& x);
  long samples() const;
  Vector6c amplitude() const;
  void save(const checkpoint::Writer& out) const;
  void load(const checkpoint::Reader& in);

private:
  Eigen::Matrix4d normal_ = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 6> rhs_ = Eigen::Matrix<double, 4, 6>::Zero();
  double t_ref_ = -1;
};

// One ship of the batch: its integrator, its waves, its tank loads and what is fitted of it.
struct ShipRun {
  int member = 0;           // the case it belongs to
  std::string name, prefix; // prefix: "" or "/runs/<name>" in its member's results
  config::TankMode mode = config::TankMode::coupled;
  double omega = 0;
  std::unique_ptr<ship::CumminsIntegrator> integrator;
  std::vector<double> excitation_omega;         // per wave component
  std::vector<Vector6c> excitation_coefficient; // a e^{i eps} X(omega, beta)
  ship::WaveField waves;
  Vector6 tank_remainder = Vector6::Zero(); // the explicit tank loads of the last step (about O)
  Vector6 tank_dynamic = Vector6::Zero();   // the tanks' dynamic loads (about O, earth axes)
  Vector6 excitation_now = Vector6::Zero();
  HarmonicFit fit_motion, fit_tank, fit_excitation;
  // The motion fitted over the steady periods before the last ones: how far the response still
  // moves between the two windows says whether the amplitudes have settled.
  HarmonicFit fit_motion_before;
  // statistics of the motions of G after the ramp
  Vector6 sum = Vector6::Zero(), sum2 = Vector6::Zero(), peak = Vector6::Zero();
  long count = 0;
};

// Same-shaped tanks (of any runs) in one batched solver.
struct TankGroup {
  std::vector<int> run, tank; // per batch entry
  std::unique_ptr<slosh::TankBatch> solver;
  std::vector<slosh::TankLoads> rest; // loads of the liquid at rest (ship frame = earth)
};

// The motion of a run over the coming step, as its tanks see it. First pass: constant
// acceleration from the step's start. The tanks' remainder load is then exchanged one step late;
// an error in it is passed on with gain |M_liquid - M_frozen| / (M + A_inf) < 1, so the exchange
// is stable for any cargo mass. (A linearly extrapolated acceleration multiplies that gain by up
// to 3 for a step-to-step oscillation, and diverged with cargo 3.2 times the dry mass.) A
// coupling iteration takes the step again with the acceleration varying linearly to the trial
// value at the step's end: the exchange becomes implicit (second order) and stays stable, since
// the same gain below one makes the iteration contract.
struct StepPrediction {
  Vector6 x = Vector6::Zero(), v = Vector6::Zero(), a = Vector6::Zero(), jerk = Vector6::Zero();
  double t0 = 0;
  tank::MotionSample at(double t) const;
};

// Wall time spent in each stage, and the tanks' sub-steps: the launches of the tank groups, and
// the sub-steps of all tanks together (each tank takes its own within a launch).
struct StageTimes {
  double tank_seconds = 0, ship_seconds = 0;
  long tank_launches = 0, tank_substeps = 0;
};

// One case of a batch and its hull's database (both outlive the simulation).
struct BatchMember {
  const config::RunCase* run_case = nullptr;
  const ship::HydroDatabase* database = nullptr;
};

// Why two cases cannot be members of one batch ("" if they can): the members step together, so
// they share the coupling step, its count and passes, and the tank solver's settings; their tanks
// share launches, so the liquid and gravity too (one set of fluid parameters per tank batch).
std::string batch_conflict(const config::RunCase& a, const config::RunCase& b);

class CoupledSimulation {
public:
  CoupledSimulation(const config::RunCase& c, const ship::HydroDatabase& db);
  // Several cases in one batch; throws std::invalid_argument naming a batch_conflict.
  explicit CoupledSimulation(const std::vector<BatchMember>& members);

  // Called with the time at the end of each part of a coupling step (output.probe_interval) on
  // its last pass, where the tanks' probes are read at their own rate.
  using ProbeSampler = std::function<void(double t)>;

  // One coupling step, from t = n dt to (n + 1) dt.
  void step(long n, const ProbeSampler& sample_probes = {});

  // Every run of every member, member by member: member m's are run_range(m).
  const std::vector<ShipRun>& runs() const { return runs_; }
  const std::vector<TankGroup>& groups() const { return groups_; }
  int member_count() const { return int(members_.size()); }
  std::pair<std::size_t, std::size_t> run_range(int member) const; // [first, last)
  const config::RunCase& member_case(int member = 0) const { return *members_[member].c; }
  const ship::ShipModel& ship_model(int member = 0) const { return *members_[member].model; }
  const StageTimes& times() const { return times_; }
  // The half-cosine ramp of member's waves and external force at t.
  double ramp(double t, int member = 0) const;
  // Regular waves: the period of member's first frequency (0 otherwise).
  double period(int member = 0) const { return members_[member].period; }

  // Steady-state amplitudes (regular waves) and statistics of every run of a member.
  std::vector<RunResult> results(int member = 0) const;

  void save(const checkpoint::Writer& out) const;
  void restore(const checkpoint::Reader& in);

private:
  void predict(double t0);
  void advance_tanks(double t0, double t1, const ProbeSampler& sample_probes);
  void exchange_loads(double t1);
  void advance_ships(double t1);
  void accumulate(ShipRun& r, double t1);
  Vector6 excitation(const ShipRun& r, double t) const;
  // The force on r at the step's end but for the radiation memory: waves, tank loads, roll damping.
  Vector6 ship_force(const ShipRun& r, const Vector6& excitation_at_end) const;

  struct Member {
    const config::RunCase* c = nullptr;
    std::unique_ptr<ship::ShipModel> model;
    std::size_t first_run = 0, run_count = 0;
    double period = 0, fit_window = 0;
  };
  const config::RunCase& case_of(const ShipRun& r) const { return *members_[r.member].c; }
  const ship::ShipModel& model_of(const ShipRun& r) const { return *members_[r.member].model; }
  void add_member_runs(int member, const ship::HydroDatabase& db);
  void build_tank_groups(double g);

  std::vector<Member> members_;
  // What every member shares (batch_conflict): the first member's.
  const config::RunCase& shared_;
  std::vector<ShipRun> runs_;
  std::vector<TankGroup> groups_;
  std::vector<StepPrediction> prediction_;
  StageTimes times_;
};

} // namespace shipslosh::coupling
