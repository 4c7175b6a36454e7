// A batch of tanks advanced in one set of kernel launches gives, tank by tank, the same answer
// as each tank alone (the batch index must not couple anything), each tank with its own
// sub-steps.
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace shipslosh;
using namespace shipslosh::slosh;

TEMPLATE_TEST_CASE("a batch equals its tanks run one by one", "[slosh][batch]",
                   SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  const std::vector<double> level = {0.15, 0.3, 0.42};
  const std::vector<double> amplitude = {0.5, 0.2, 0.05}; // lateral acceleration [m/s^2]
  const int nb = int(level.size());
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  TimeStepSettings ts;
  ts.max_dt = 2e-3;
  auto forcing = [&](int first, int count) {
    return [=](double t, std::vector<TankKinematics>& out) {
      out.assign(count, TankKinematics{});
      for (int b = 0; b < count; ++b)
        out[b].apparent_gravity[1] = amplitude[first + b] * std::sin(5.0 * t);
    };
  };
  GridShape g{nb, 1, 30, 20, 0.05, 1.0, 0.6};
  SloshSolver<Space> batch(g, {1000, 0}, ps, ts);
  std::vector<TankKinematics> kin(nb);
  batch.fill(level, kin);
  const auto batch_forcing = forcing(0, nb);
  for (int n = 0; n < 50; ++n)
    batch.advance(n * 0.01, 0.01, batch_forcing);
  const auto batch_loads = batch.loads();
  for (int b = 0; b < nb; ++b) {
    GridShape one = g;
    one.nb = 1;
    SloshSolver<Space> single(one, {1000, 0}, ps, ts);
    std::vector<TankKinematics> k1(1);
    single.fill({level[b]}, k1);
    const auto f = forcing(b, 1);
    for (int n = 0; n < 50; ++n)
      single.advance(n * 0.01, 0.01, f);
    const auto l = single.loads()[0];
    INFO("tank " << b);
    // Per-tank CG stops independently, so the two runs differ only by the solver tolerance.
    const double scale = std::abs(l.force[2]);
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(batch_loads[b].force[c] - l.force[c]) < 1e-8 * scale);
    CHECK(std::abs(batch_loads[b].volume - l.volume) < 1e-12);
  }
}

namespace {

// Tank b's forcing: a lateral acceleration a_b sin(w t) along y and, in 3-D, half of it along x.
struct Forcing {
  std::vector<double> amplitude;
  double omega = 5.0;
  bool along_x = false;

  KinematicsAt for_tanks(int first, int count) const {
    const Forcing self = *this;
    return [self, first, count](double t, std::vector<TankKinematics>& out) {
      out.assign(count, TankKinematics{});
      for (int b = 0; b < count; ++b) {
        const double a = self.amplitude[first + b] * std::sin(self.omega * t);
        out[b].apparent_gravity[1] = a;
        if (self.along_x)
          out[b].apparent_gravity[0] = 0.5 * a;
      }
    };
  }
};

struct Outcome {
  std::vector<TankLoads> loads;
  long launches = 0, substeps = 0;
  std::vector<long> per_step; // sub-steps of each outer step (one tank alone)
};

template <class Space>
Outcome run(GridShape g, const std::vector<double>& level, const Forcing& forcing, int first,
            const PressureSolverSettings& ps, const TimeStepSettings& ts, int steps, double dt) {
  SloshSolver<Space> solver(g, {1000, 0}, ps, ts);
  solver.fill(std::vector<double>(level.begin() + first, level.begin() + first + g.nb),
              std::vector<TankKinematics>(g.nb));
  const KinematicsAt at = forcing.for_tanks(first, g.nb);
  Outcome out;
  for (int n = 0; n < steps; ++n) {
    solver.advance(n * dt, dt, at);
    out.launches += solver.last_substeps();
    out.substeps += solver.last_tank_substeps();
    out.per_step.push_back(solver.last_substeps());
  }
  out.loads = solver.loads();
  return out;
}

// Each tank of the batch against itself alone: the same sub-steps, the same loads (to the
// pressure solver's tolerance: the batch's tanks stop their CG on their own, but share the
// multigrid's rebuild cycle and, on a CPU, split the threads differently).
template <class Space>
void check_own_substeps(const GridShape& g, const std::vector<double>& level,
                        const Forcing& forcing, double cfl) {
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  TimeStepSettings ts;
  ts.max_dt = 0.02; // the outer step: the Courant limit alone splits it
  ts.cfl = cfl;
  const int steps = 40;
  const double dt = 0.02;
  const Outcome batch = run<Space>(g, level, forcing, 0, ps, ts, steps, dt);
  long substeps_alone = 0;
  std::vector<long> most(steps, 0);
  std::vector<long> totals;
  for (int b = 0; b < g.nb; ++b) {
    GridShape one = g;
    one.nb = 1;
    const Outcome alone = run<Space>(one, level, forcing, b, ps, ts, steps, dt);
    substeps_alone += alone.substeps;
    totals.push_back(alone.substeps);
    for (int n = 0; n < steps; ++n)
      most[n] = std::max(most[n], alone.per_step[n]);
    INFO("tank " << b << ": " << alone.substeps << " sub-steps alone");
    const TankLoads& l = alone.loads[0];
    const double scale = std::abs(l.force[2]);
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(batch.loads[b].force[c] - l.force[c]) < 1e-8 * scale);
    CHECK(std::abs(batch.loads[b].volume - l.volume) < 1e-12);
  }
  // Not vacuous: the tanks need different numbers of sub-steps.
  REQUIRE(*std::min_element(totals.begin(), totals.end()) <
          *std::max_element(totals.begin(), totals.end()));
  CHECK(batch.substeps == substeps_alone);
  long launches = 0;
  for (const long m : most)
    launches += m;
  CHECK(batch.launches == launches);
}

} // namespace

// Where the flow's Courant limit sets the sub-steps, each tank of a batch takes its own: the
// launches are those of the tank that needs the most, a tank that has reached the end of the
// outer step sits the rest out, and every tank takes the steps, and gives the answer, of its
// run alone. In 3-D the tanks' split sweeps then run in different orders within one launch.
// The flows are gentle enough that a CPU's threads, which add a batch's sums in another order
// than a tank's alone, leave differences of round-off (in a violent flow a cell that crosses
// the liquid threshold on one side of a rounding amplifies them).
TEMPLATE_TEST_CASE("each tank of a batch takes the sub-steps it needs alone", "[slosh][batch]",
                   SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  SECTION("2-D, three fillings and three forcings") {
    check_own_substeps<Space>(GridShape{3, 1, 30, 20, 0.05, 1.0, 0.6}, {0.15, 0.3, 0.42},
                              Forcing{{2.0, 0.6, 0.05}}, 0.05);
  }
  SECTION("3-D, a calm tank beside a forced one") {
    Forcing forcing{{0.02, 0.8}};
    forcing.along_x = true;
    check_own_substeps<Space>(GridShape{2, 8, 10, 8, 0.8, 1.0, 0.6}, {0.3, 0.3}, forcing, 0.02);
  }
}
