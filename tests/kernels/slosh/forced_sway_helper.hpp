// Forced sway of the docs/references.md §1 tank (l = 1 m, h = 0.3 m, a = 0.005 m, sigma = 0.95
// omega_1) on a ny x nz grid, against the linear solution from rest over the first 3 periods.
#pragma once

#include "host/analysis/linear_sloshing.hpp"
#include "kernels/slosh/solver.hpp"

#include <cmath>
#include <vector>

namespace shipslosh::testing {

struct SwayErrors {
  double elevation = 0; // antisymmetric wall elevation, relative RMS
  double force = 0;     // horizontal force, relative RMS
  double identity = 0;  // largest |F + m (eta1'' + y_G'')| over the largest |F|
};

struct SwayRun {
  int ny = 100, nz = 60;
  double max_dt = 0.005;    // [s]
  double amplitude = 0.005; // a [m]
  slosh::Advection advection = slosh::Advection::tvd;
};

// The antisymmetric wall elevation at the output times 0.01, 0.02, ... s over the first 3
// periods, and the linear solution at the same point (the column centre 1.5 cells from the wall).
struct SwaySeries {
  std::vector<double> elevation, linear;
};

template <class Space = ExecSpace>
SwayErrors forced_sway_errors(const SwayRun& run, SwaySeries* series = nullptr) {
  using namespace shipslosh::slosh;

  const int ny = run.ny, nz = run.nz;
  const double l = 1.0, H = 0.6, h = 0.3, g = 9.81, a = run.amplitude;
  const double omega1 = std::sqrt(g * M_PI / l * std::tanh(M_PI * h / l));
  const double sigma = 0.95 * omega1;
  const GridShape grid{1, 1, ny, nz, 0.1, l, H};
  PressureSolverSettings ps;
  ps.tolerance = 1e-10;
  TimeStepSettings ts;
  ts.max_dt = run.max_dt;
  ts.advection = run.advection;
  SloshSolver<Space> solver(grid, {1000, 0}, ps, ts);
  auto at = [&](double t, std::vector<TankKinematics>& out) {
    out.assign(1, TankKinematics{});
    out[0].apparent_gravity[1] = a * sigma * sigma * std::sin(sigma * t); // -eta1''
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
  // The force identity F_y = -m (eta1'' + y_G'') of a vertical-walled tank (docs/references.md §1),
  // with y_G'' by central differences of the liquid centroid between samples.
  const double mass = 1000 * grid.lx * l * h;
  std::vector<double> force_y{solver.loads()[0].force[1]},
      centroid_y{solver.loads()[0].centroid[1]};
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
    if (series) {
      series->elevation.push_back(antisymmetric);
      series->linear.push_back(ref);
    }
    sum_err2 += (antisymmetric - ref) * (antisymmetric - ref);
    sum_ref2 += ref * ref;
  }
  SwayErrors e;
  e.elevation = std::sqrt(sum_err2 / sum_ref2);
  e.force = std::sqrt(force_err2 / force_ref2);
  double force_max = 0, identity_error = 0;
  for (std::size_t n = 1; n + 1 < force_y.size(); ++n) {
    const double t = n * dt_out;
    const double eta1_dd = -a * sigma * sigma * std::sin(sigma * t);
    const double yg_dd =
        (centroid_y[n + 1] - 2 * centroid_y[n] + centroid_y[n - 1]) / (dt_out * dt_out);
    force_max = std::max(force_max, std::abs(force_y[n]));
    identity_error = std::max(identity_error, std::abs(force_y[n] + mass * (eta1_dd + yg_dd)));
  }
  e.identity = identity_error / force_max;
  return e;
}

template <class Space = ExecSpace>
SwayErrors forced_sway_errors(int ny, int nz, double max_dt = 0.005) {
  SwayRun run;
  run.ny = ny;
  run.nz = nz;
  run.max_dt = max_dt;
  return forced_sway_errors<Space>(run);
}

} // namespace shipslosh::testing
