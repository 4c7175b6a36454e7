// Forced sway of a 2-D tank below resonance against Faltinsen's (1978) linear solution from rest
// with the co-moving start (docs/references.md §1), at the grid of the default case.
#include "forced_sway_helper.hpp"
#include "host/analysis/linear_sloshing.hpp"
#include "kernels/slosh/solver.hpp"

#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;
using namespace shipslosh::slosh;

TEMPLATE_TEST_CASE("forced sway below resonance follows the linear solution", "[slosh][validation]",
                   SHIPSLOSH_TEST_SPACES) {
  const testing::SwayErrors e = testing::forced_sway_errors<TestType>(100, 60);
  std::printf(
      "forced sway 100x60: wall elevation (antisymmetric) %.2f %%, horizontal force %.2f %% "
      "RMS over 3 periods; force identity %.2f %%\n",
      100 * e.elevation, 100 * e.force, 100 * e.identity);
  // 3 %: the accuracy asked of the linear part at this grid (measured 1.45 % and 2.0 %).
  CHECK(e.elevation < 0.03);
  CHECK(e.force < 0.03);
  // The force identity F_y = -m (eta1'' + y_G'') of a vertical-walled tank (docs/references.md §1)
  // at every sample, within 1 % of the force amplitude (measured 0.33 %).
  CHECK(e.identity < 0.01);
}

TEMPLATE_TEST_CASE("forced roll below and above resonance follows the modal solution",
                   "[slosh][validation][roll]", SHIPSLOSH_TEST_SPACES) {
  // Roll theta0 sin(sigma t) about O, the centre of the still free surface (docs/references.md §1).
  const double l = 1.0, H = 0.6, h = 0.3, g = 9.81, rho = 1000, L = 0.1, theta0 = 0.002;
  const double omega1 = std::sqrt(g * M_PI / l * std::tanh(M_PI * h / l));
  // The Zhukovsky part of the reference: the square's 0.1565 (docs/references.md §1) from the
  // series.
  CHECK(std::abs((1.0 / 6 - analysis::torsion_constant(1, 1)) / (1.0 / 6) - 0.1565) < 5e-4);
  for (const double ratio : {0.6, 1.4}) {
    const double sigma = ratio * omega1;
    const GridShape grid{1, 1, 100, 60, L, l, H};
    PressureSolverSettings ps;
    TimeStepSettings ts;
    ts.max_dt = 0.005;
    SloshSolver<TestType> solver(grid, {rho, 0}, ps, ts);
    auto at = [&](double t, std::vector<TankKinematics>& out) {
      const double th = theta0 * std::sin(sigma * t), th1 = theta0 * sigma * std::cos(sigma * t);
      TankKinematics k;
      k.apparent_gravity = {0, -g * std::sin(th), -g * std::cos(th)};
      k.angular_velocity = {th1, 0, 0};
      k.angular_acceleration = {-sigma * sigma * th, 0, 0};
      k.origin_from_reference = {0, 0, -h};
      k.moment_point = {0, 0, h};
      out.assign(1, k);
    };
    std::vector<TankKinematics> kin0;
    at(0, kin0);
    solver.fill({h}, kin0);
    const double end = 3 * 2 * M_PI / sigma, dt_out = 0.005;
    double err2 = 0, ref2 = 0;
    for (int n = 1; n * dt_out <= end + 1e-12; ++n) {
      solver.advance((n - 1) * dt_out, dt_out, at);
      const double t = n * dt_out;
      const double measured = solver.loads()[0].moment[0] / L;
      const double ref = analysis::forced_roll_moment(t, theta0, sigma, l, h, g, rho);
      err2 += (measured - ref) * (measured - ref);
      ref2 += ref * ref;
    }
    const double error = std::sqrt(err2 / ref2);
    std::printf("forced roll sigma = %.1f omega1: moment RMS error %.2f %% over 3 periods\n", ratio,
                100 * error);
    CHECK(error < 0.05);
  }
}
