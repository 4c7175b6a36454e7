// Free decay of the first sloshing mode of a 2-D rectangular tank: the period against linear
// theory, omega_1^2 = g k_1 tanh(k_1 h), k_1 = pi / l (Faltinsen 1978; docs/references.md §1),
// for a shallow (h/l = 0.1) and a deep (h/l = 0.5) filling, on two grids each.
#include "kernels/slosh/solver.hpp"

#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;
using namespace shipslosh::slosh;

namespace {

struct DecayResult {
  double period = 0;
  double relative_error = 0;
  int crossings = 0;
};

// Starts from the mode shape h + A cos(k_1 (y + l/2)) at rest and measures the mean period of
// the mode-1 amplitude from its upward zero crossings (linearly interpolated) over `periods`.
template <class Space>
DecayResult free_decay(double l, double h, double amplitude, int ny, int nz, double height,
                       int periods) {
  const double g = 9.81, k1 = M_PI / l;
  const double omega1 = std::sqrt(g * k1 * std::tanh(k1 * h)), period1 = 2 * M_PI / omega1;
  const GridShape grid{1, 1, ny, nz, 0.1, l, height};
  PressureSolverSettings ps;
  ps.tolerance = 1e-10;
  TimeStepSettings ts;
  ts.max_dt = period1 / 400;
  SloshSolver<Space> solver(grid, {1000, 0}, ps, ts);
  std::vector<double> columns(ny);
  for (int j = 1; j <= ny; ++j) {
    // Cell-averaged mode shape, so the initial volume is exactly l h.
    const double y0 = grid.yf(j - 1) + 0.5 * l, y1 = grid.yf(j) + 0.5 * l;
    columns[j - 1] = h + amplitude * (std::sin(k1 * y1) - std::sin(k1 * y0)) / (k1 * (y1 - y0));
  }
  std::vector<TankKinematics> kin(1);
  solver.fill_columns(columns, kin);
  // Every column is a wave probe: the elevation is projected on the mode shape, so the free
  // second-order mode-2 oscillation the cosine start excites (which makes the wall signal
  // non-periodic by O(A), strongly so in shallow water) does not bias the measured period.
  std::vector<ProbeCell> probes;
  std::vector<double> weight(ny);
  for (int j = 1; j <= ny; ++j) {
    probes.push_back({0, 1, j, 1});
    const double y0 = grid.yf(j - 1) + 0.5 * l, y1 = grid.yf(j) + 0.5 * l;
    weight[j - 1] = (std::sin(k1 * y1) - std::sin(k1 * y0)) / k1;
  }
  solver.set_probes(probes, {});
  auto still = [](double, std::vector<TankKinematics>& out) { out.assign(1, TankKinematics{}); };
  const double dt_out = period1 / 200;
  std::vector<double> wave, pressure;
  double previous = amplitude, t = 0;
  std::vector<double> ups;
  while (t < (periods + 0.3) * period1) {
    solver.advance(t, dt_out, still);
    t += dt_out;
    solver.read_probes(wave, pressure);
    double eta = 0;
    for (int j = 0; j < ny; ++j)
      eta += weight[j] * (wave[j] - h);
    if (previous < 0 && eta >= 0)
      ups.push_back(t - dt_out * eta / (eta - previous));
    previous = eta;
  }
  DecayResult r;
  r.crossings = int(ups.size());
  if (ups.size() >= 2)
    r.period = (ups.back() - ups.front()) / (ups.size() - 1);
  r.relative_error = r.period / period1 - 1;
  return r;
}

} // namespace

TEMPLATE_TEST_CASE("free-decay period of the first mode matches linear theory",
                   "[slosh][validation]", SHIPSLOSH_TEST_SPACES) {
  struct Setup {
    const char* label;
    double h, amplitude, height;
    int ny, nz;
  };
  // Amplitudes keep the nonlinear frequency shift (Tadjbakhsh & Keller 1960) below 2e-4.
  std::vector<double> errors;
  for (const Setup& s : {Setup{"h/l = 0.5, 40x40", 0.5, 0.005, 1.0, 40, 40},
                         Setup{"h/l = 0.5, 80x80", 0.5, 0.005, 1.0, 80, 80},
                         Setup{"h/l = 0.1, 80x16", 0.1, 0.001, 0.2, 80, 16},
                         Setup{"h/l = 0.1, 160x32", 0.1, 0.001, 0.2, 160, 32}}) {
    const DecayResult r = free_decay<TestType>(1.0, s.h, s.amplitude, s.ny, s.nz, s.height, 3);
    INFO(s.label << ": period error " << 100 * r.relative_error << " %, " << r.crossings
                 << " crossings");
    std::printf("free decay %s: period error %+.3f %%\n", s.label, 100 * r.relative_error);
    REQUIRE(r.crossings >= 3);
    CHECK(std::abs(r.relative_error) < 0.01);
    errors.push_back(r.relative_error);
  }
  // The deep case converges (measured: +0.058 % -> +0.014 %, order 2); at least first order.
  CHECK(std::abs(errors[1]) < 0.5 * std::abs(errors[0]));
}

TEMPLATE_TEST_CASE("a full-height baffle makes two independent tanks",
                   "[slosh][validation][members]", SHIPSLOSH_TEST_SPACES) {
  // Baffle normal to y at mid-length and at l/3: the left compartment sloshes
  // in its own first mode, omega^2 = g (pi / l_c) tanh(pi h / l_c); the right one stays at rest.
  for (const int parts : {2, 3}) {
    const double l = 1.0, h = 0.3, g = 9.81, A = 0.003;
    const int ny = 60, nz = 40, wall = ny / parts;
    const GridShape grid{1, 1, ny, nz, 0.1, l, 0.6};
    const double lc = l / parts, kc = M_PI / lc, omega = std::sqrt(g * kc * std::tanh(kc * h));
    const double period = 2 * M_PI / omega;
    PressureSolverSettings ps;
    TimeStepSettings ts;
    ts.max_dt = period / 400;
    SloshSolver<TestType> solver(grid, {1000, 0}, ps, ts);
    std::vector<FacePatch> baffle(1);
    baffle[0].axis = 1;
    baffle[0].face = wall;
    baffle[0].lo = {1, 1, 1};
    baffle[0].hi = {1, ny, nz};
    solver.set_face_patches(baffle);
    std::vector<double> columns(ny, h);
    std::vector<ProbeCell> probes;
    std::vector<double> weight(ny, 0.0);
    for (int j = 1; j <= ny; ++j) {
      probes.push_back({0, 1, j, 1});
      if (j > wall)
        continue;
      const double y0 = grid.yf(j - 1) + 0.5 * l, y1 = grid.yf(j) + 0.5 * l;
      weight[j - 1] = (std::sin(kc * y1) - std::sin(kc * y0)) / kc;
      columns[j - 1] = h + A * weight[j - 1] / (y1 - y0);
    }
    std::vector<TankKinematics> kin(1);
    solver.fill_columns(columns, kin);
    solver.set_probes(probes, {});
    auto still = [](double, std::vector<TankKinematics>& out) { out.assign(1, TankKinematics{}); };
    const double dt_out = period / 200;
    std::vector<double> wave, pressure, ups;
    double previous = 1, t = 0, right_max = 0;
    while (t < 3.3 * period) {
      solver.advance(t, dt_out, still);
      t += dt_out;
      solver.read_probes(wave, pressure);
      double a1 = 0;
      for (int j = 0; j < ny; ++j) {
        a1 += weight[j] * (wave[j] - h);
        if (j >= wall)
          right_max = std::max(right_max, std::abs(wave[j] - h));
      }
      if (previous < 0 && a1 >= 0)
        ups.push_back(t - dt_out * a1 / (a1 - previous));
      previous = a1;
    }
    REQUIRE(ups.size() >= 2);
    const double measured = (ups.back() - ups.front()) / (ups.size() - 1);
    INFO("compartment period error " << 100 * (measured / period - 1) << " %, right side max |eta| "
                                     << right_max << " m");
    std::printf("baffle at l/%d: compartment period error %+.3f %%, other side max |eta| %.1e m\n",
                parts, 100 * (measured / period - 1), right_max);
    CHECK(std::abs(measured / period - 1) < 0.01);
    // Nothing crosses the baffle, so the right compartment stays at rest, up to what the pressure
    // tolerance leaves: dt div u <= 1e-10 per step moves a column by ~1e-10 dz per step, about
    // 2e-9 m over the ~1000 steps here (measured 3e-10 m).
    CHECK(right_max < 1e-8);
  }
}
