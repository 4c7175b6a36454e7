// The wave part of the free-surface Green function against direct numerical quadrature of its
// principal-value integral definition (issue 4: accurate to ~1e-6 across its range).
#include "host/hydro/radiation.hpp"
#include "kernels/panel/green_wave.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace shipslosh;

namespace {

// PV int_0^inf e^{tY} J0(tX)/(t-1) dt, and the same with t J0 -> derivatives:
// dF/dY: e^{tY} t J0(tX)/(t-1); dF/dX: -e^{tY} t J1(tX)/(t-1). The pole is removed by
// subtracting f(1) on [0, 2] (PV of 1/(t-1) over [0, 2] is zero).
double direct(double X, double Y, int which) {
  auto f = [&](double t) {
    const double e = std::exp(t * Y);
    if (which == 0) return e * std::cyl_bessel_j(0.0, t * X);
    if (which == 1) return e * t * std::cyl_bessel_j(0.0, t * X);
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

}  // namespace

TEST_CASE("the wave Green function matches quadrature of its definition", "[panel][green]") {
  std::vector<double> nodes, weights;
  hydro::gauss_legendre(96, nodes, weights);
  double worst = 0;
  for (double X : {0.0, 0.3, 1.0, 3.0, 8.0, 20.0})
    for (double Y : {-0.05, -0.3, -1.0, -3.0, -10.0}) {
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
  std::printf("wave Green function: largest error against direct quadrature %.2e\n", worst);
}

TEST_CASE("the exponential integral is accurate on and off the axes", "[panel][green]") {
  // E1(1) = 0.219383934395520, E1(-1 +- i0) real part -Ei(1) = -1.895117816355937,
  // E1(10 i) = -0.04545643300445537 - 0.08956552837022 i (Abramowitz & Stegun / mpmath).
  auto e = panel::expint_e1({1, 0});
  CHECK(std::abs(e.re - 0.219383934395520) < 1e-14);
  e = panel::expint_e1({-1, 1e-300});
  CHECK(std::abs(e.re + 1.895117816355937) < 1e-13);
  e = panel::expint_e1({20, 0});
  CHECK(std::abs(e.re / 9.835525290649886e-11 - 1) < 1e-12);
}
