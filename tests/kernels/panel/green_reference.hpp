// Direct quadrature of the wave Green function's definition, and the largest error of the
// kernel's evaluation against it over a grid of (X, Y): shared by the unit and the slow tests.
#pragma once

#include "host/hydro/radiation.hpp"
#include "kernels/panel/green_wave.hpp"

#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shipslosh::testing {

// PV int_0^inf e^{tY} J0(tX)/(t-1) dt, and the same with t J0 -> derivatives:
// dF/dY: e^{tY} t J0(tX)/(t-1); dF/dX: -e^{tY} t J1(tX)/(t-1). The pole is removed by
// subtracting f(1) on [0, 2] (PV of 1/(t-1) over [0, 2] is zero).
inline double direct(double X, double Y, int which) {
  auto f = [&](double t) {
    const double e = std::exp(t * Y);
    if (which == 0)
      return e * std::cyl_bessel_j(0.0, t * X);
    if (which == 1)
      return e * t * std::cyl_bessel_j(0.0, t * X);
    return -e * t * std::cyl_bessel_j(1.0, t * X);
  };
  std::vector<double> gx, gw;
  hydro::gauss_legendre(20, gx, gw);
  const double f1 = f(1.0);
  double sum = 0;
  const double h = std::min(0.05, 0.5 / std::max(1.0, X));
  const double t_end = 2 + 45 / std::abs(Y);
  for (double a = 0; a < t_end; a += h) {
    for (int q = 0; q < 20; ++q) {
      const double t = a + 0.5 * h * (gx[q] + 1);
      const double v = t < 2 ? (f(t) - f1) / (t - 1) : f(t) / (t - 1);
      sum += 0.5 * h * gw[q] * v;
    }
  }
  return sum;
}

inline double worst_error(const std::vector<double>& xs, const std::vector<double>& ys) {
  std::vector<double> nodes, weights;
  hydro::gauss_legendre(48, nodes, weights); // the rule the solver uses
  double worst = 0;
  for (double X : xs)
    for (double Y : ys) {
      const auto w = panel::wave_integral(X, Y, nodes.data(), weights.data(), int(nodes.size()));
      const double ref[3] = {direct(X, Y, 0), direct(X, Y, 1), direct(X, Y, 2)};
      const double got[3] = {w.F, w.dF_dY, w.dF_dX};
      for (int c = 0; c < 3; ++c) {
        const double err = std::abs(got[c] - ref[c]) / std::max(1.0, std::abs(ref[c]));
        INFO("X " << X << " Y " << Y << " component " << c << ": " << got[c] << " vs " << ref[c]);
        CHECK(err < 1e-6);
        worst = std::max(worst, err);
      }
    }
  return worst;
}

} // namespace shipslosh::testing
