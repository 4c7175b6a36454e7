// A batch of tanks advanced in one set of kernel launches gives, tank by tank, the same answer
// as each tank alone (the batch index must not couple anything). The batch shares one sub-step,
// the smallest its tanks need; here max_dt sets every tank's, so alone each takes the same
// steps. Where the flow's Courant limit sets them, a batched tank takes its batch's steps and
// differs from its run alone by the time discretisation (docs/validation.md).
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>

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
