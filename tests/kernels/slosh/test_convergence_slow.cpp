// Grid-convergence studies at grids too fine for CI (label `slow`, run by hand:
// `ctest --test-dir build/openmp -L slow`); their numbers go to docs/validation.md.
#include "forced_sway_helper.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

TEST_CASE("forced sway converges under grid refinement", "[slosh][slow]") {
  // The force identity is exact for the continuous problem, so its error must fall with the
  // grid. The elevation's distance from linear theory need not: it tends to the weak
  // nonlinearity's own departure (0.75 %, the next test), from below with TVD advection.
  double previous = 0;
  for (const auto& [ny, nz] : {std::pair{50, 30}, std::pair{100, 60}, std::pair{200, 120}}) {
    // The time step shrinks with the cells, so that space and time are refined together.
    const double max_dt = 0.005 * 100.0 / ny;
    const auto e = shipslosh::testing::forced_sway_errors(ny, nz, max_dt);
    std::printf(
        "forced sway %dx%d, dt <= %.4f s: elevation %.2f %%, force %.2f %%, identity %.2f %%\n", ny,
        nz, max_dt, 100 * e.elevation, 100 * e.force, 100 * e.identity);
    if (previous > 0)
      CHECK(e.identity < previous);
    previous = e.identity;
  }
}

namespace {
double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v)
    s += x * x;
  return std::sqrt(s / double(v.size()));
}
} // namespace

TEST_CASE("forced sway: the converged solution is the same from TVD and from upwind runs",
          "[slosh][slow]") {
  // The departure from linear theory, zeta - zeta_linear, on 100x60, 200x120, 400x240 (the step
  // refined with the cells), extrapolated per scheme with its observed order: the two schemes
  // solve the same equations, so their limits must agree to the extrapolations' own uncertainty,
  // and the limit's distance from linear theory is the weakly nonlinear physics the linear
  // comparison cannot remove. Each grid's distance from the limit is its discretisation error.
  using shipslosh::slosh::Advection;
  std::vector<double> limit[2], linear;
  double order[2], finest_error[2];
  for (int s = 0; s < 2; ++s) {
    std::vector<double> departure[3];
    for (int level = 0; level < 3; ++level) {
      shipslosh::testing::SwayRun run;
      run.ny = 100 << level;
      run.nz = 60 << level;
      run.max_dt = 0.005 / (1 << level);
      run.advection = s == 0 ? Advection::tvd : Advection::upwind;
      shipslosh::testing::SwaySeries series;
      shipslosh::testing::forced_sway_errors(run, &series);
      for (std::size_t n = 0; n < series.elevation.size(); ++n)
        departure[level].push_back(series.elevation[n] - series.linear[n]);
      if (s == 0 && level == 0)
        linear = series.linear;
    }
    std::vector<double> d01(departure[0].size()), d12(d01.size());
    for (std::size_t n = 0; n < d01.size(); ++n) {
      d01[n] = departure[0][n] - departure[1][n];
      d12[n] = departure[1][n] - departure[2][n];
    }
    order[s] = std::log2(rms(d01) / rms(d12));
    for (std::size_t n = 0; n < d01.size(); ++n)
      limit[s].push_back(departure[2][n] - d12[n] / (std::pow(2.0, order[s]) - 1));
    const double scale = rms(linear);
    std::vector<double> e[3];
    for (int level = 0; level < 3; ++level)
      for (std::size_t n = 0; n < d01.size(); ++n)
        e[level].push_back(departure[level][n] - limit[s][n]);
    std::printf(
        "forced sway, %s: observed order %.2f; limit departs from linear theory by %.3f %%; "
        "100x60, 200x120, 400x240 are %.3f, %.3f, %.3f %% from it\n",
        s == 0 ? "TVD" : "upwind", order[s], 100 * rms(limit[s]) / scale, 100 * rms(e[0]) / scale,
        100 * rms(e[1]) / scale, 100 * rms(e[2]) / scale);
    finest_error[s] = rms(e[2]);
    CHECK(order[s] > 0.7);
  }
  std::vector<double> gap(linear.size());
  for (std::size_t n = 0; n < gap.size(); ++n)
    gap[n] = limit[0][n] - limit[1][n];
  const double scale = rms(linear);
  std::printf("forced sway: the two limits differ by %.3f %% of the linear amplitude\n",
              100 * rms(gap) / scale);
  // The limits are closer to each other than upwind's finest run is to its own limit (measured
  // 0.15 % against 0.23 %): the extrapolation adds what a finer grid would. A scheme converging
  // to something else would differ by the departure's own size (0.76 %).
  CHECK(rms(gap) < finest_error[1]);
  CHECK(finest_error[0] < finest_error[1]);
}
