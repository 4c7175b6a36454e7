// Forced sway of a 2-D tank below resonance against Faltinsen's (1978) linear solution from rest
// with the co-moving start (REFERENCES.md section 1), at the grid of the default case.
#include "host/analysis/linear_sloshing.hpp"
#include "kernels/slosh/solver.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;
using namespace shipslosh::slosh;


TEST_CASE("forced sway below resonance follows the linear solution", "[slosh][validation]") {
  const double l = 1.0, H = 0.6, h = 0.3, g = 9.81, a = 0.005;
  const double omega1 = std::sqrt(g * M_PI / l * std::tanh(M_PI * h / l));
  const double sigma = 0.95 * omega1;
  const GridShape grid{1, 1, 100, 60, 0.1, l, H};
  PressureSolverSettings ps;
  ps.tolerance = 1e-10;
  TimeStepSettings ts;
  ts.max_dt = 0.005;
  SloshSolver<ExecSpace> solver(grid, {1000, 0}, ps, ts);
  auto at = [&](double t, std::vector<TankKinematics>& out) {
    out.assign(1, TankKinematics{});
    out[0].apparent_gravity[1] = a * sigma * sigma * std::sin(sigma * t);  // -eta1''
  };
  std::vector<TankKinematics> kin0;
  at(0, kin0);
  solver.fill({h}, kin0);
  // Columns next to both walls: the linear response is antisymmetric, zeta(-y) = -zeta(y), so
  // (zeta(y) - zeta(-y)) / 2 removes the second-order symmetric part the theory does not have.
  const int column = 2;
  const double y = grid.yc(column);
  solver.set_probes({{0, 1, column, 1}, {0, 1, grid.ny + 1 - column, 1}}, {});
  const double periods = 3, end = periods * 2 * M_PI / sigma, dt_out = 0.01;
  double sum_err2 = 0, sum_ref2 = 0, force_err2 = 0, force_ref2 = 0;
  std::vector<double> wave, pressure;
  // The force identity F_y = -m (eta1'' + y_G'') of a vertical-walled tank (REFERENCES.md 1),
  // with y_G'' by central differences of the liquid centroid between samples.
  const double mass = 1000 * grid.lx * l * h;
  std::vector<double> force_y{solver.loads()[0].force[1]}, centroid_y{solver.loads()[0].centroid[1]};
  for (int n = 1; n * dt_out <= end + 1e-12; ++n) {
    solver.advance((n - 1) * dt_out, dt_out, at);
    solver.read_probes(wave, pressure);
    const auto loads = solver.loads()[0];
    force_y.push_back(loads.force[1]);
    centroid_y.push_back(loads.centroid[1]);
    const double t = n * dt_out;
    const double ref = analysis::forced_sway_elevation(y, t, a, sigma, l, h, g);
    const double antisymmetric = 0.5 * (wave[0] - wave[1]);
    const double force_ref = grid.lx * analysis::forced_sway_force(t, a, sigma, l, h, g, 1000);
    force_err2 += (loads.force[1] - force_ref) * (loads.force[1] - force_ref);
    force_ref2 += force_ref * force_ref;
    sum_err2 += (antisymmetric - ref) * (antisymmetric - ref);
    sum_ref2 += ref * ref;
  }
  const double rms_error = std::sqrt(sum_err2 / sum_ref2);
  double force_max = 0, identity_error = 0;
  for (std::size_t n = 1; n + 1 < force_y.size(); ++n) {
    const double t = n * dt_out;
    const double eta1_dd = -a * sigma * sigma * std::sin(sigma * t);
    const double yg_dd = (centroid_y[n + 1] - 2 * centroid_y[n] + centroid_y[n - 1]) / (dt_out * dt_out);
    force_max = std::max(force_max, std::abs(force_y[n]));
    identity_error = std::max(identity_error, std::abs(force_y[n] + mass * (eta1_dd + yg_dd)));
  }
  INFO("force identity: largest error " << identity_error / force_max << " of the largest force");
  // 1 % of the force amplitude at every sample (issue 3, check 4); measured 0.33 %.
  CHECK(identity_error < 0.01 * force_max);
  INFO("relative RMS error of the antisymmetric wall elevation over 3 periods: " << rms_error);
  // 3 %: the accuracy issue 3 asks of the linear part at this grid (measured 1.6 %).
  CHECK(rms_error < 0.03);
  const double force_error = std::sqrt(force_err2 / force_ref2);
  std::printf("forced sway: wall elevation (antisymmetric) %.2f %%, horizontal force %.2f %% RMS over 3 periods\n",
              100 * rms_error, 100 * force_error);
  CHECK(force_error < 0.03);
}

TEST_CASE("forced roll below and above resonance follows the modal solution", "[slosh][validation][roll]") {
  // Roll theta0 sin(sigma t) about O, the centre of the still free surface (REFERENCES.md 1).
  const double l = 1.0, H = 0.6, h = 0.3, g = 9.81, rho = 1000, L = 0.1, theta0 = 0.002;
  const double omega1 = std::sqrt(g * M_PI / l * std::tanh(M_PI * h / l));
  // The Zhukovsky part of the reference: the square's 0.1565 (REFERENCES.md 1) from the series.
  CHECK(std::abs((1.0 / 6 - analysis::torsion_constant(1, 1)) / (1.0 / 6) - 0.1565) < 5e-4);
  for (const double ratio : {0.6, 1.4}) {
    const double sigma = ratio * omega1;
    const GridShape grid{1, 1, 100, 60, L, l, H};
    PressureSolverSettings ps;
    TimeStepSettings ts;
    ts.max_dt = 0.005;
    SloshSolver<ExecSpace> solver(grid, {rho, 0}, ps, ts);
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
