// The finite-depth Green function (kernels/panel/finite_depth_green.hpp: the deep-water function
// plus a correction integral) against what it must satisfy, independently of how it is built:
// John's (1950) eigenfunction series, which converges where R is not small against the depth;
// the free-surface condition dG/dzeta = K G on zeta = 0 and the bottom condition dG/dzeta = 0 on
// zeta = -h, everywhere (where the series is useless); symmetry in z and zeta; and the
// infinite-frequency limit, zero on the free surface.
#include "host/hydro/panel_device.hpp"
#include "kernels/panel/finite_depth_green.hpp"

#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

using namespace shipslosh;

namespace {

struct PointValue {
  std::complex<double> value, d_zeta;
};

// The whole finite-depth G at (R, z; zeta) and its zeta derivative: the Rankine and image terms
// in closed form, the deep-water wave part by its direct rule (48-point theta rule), the
// correction by the kernel function.
PointValue finite_depth_green(double R, double z, double zeta, double K, double h) {
  static std::vector<double> nodes, weights;
  if (nodes.empty())
    hydro::gauss_legendre(48, nodes, weights);
  const panel::FiniteDepth p = panel::finite_depth_parameters(h, K, 0.0);
  const double r = std::hypot(R, z - zeta), r1 = std::hypot(R, z + zeta),
               r2 = std::hypot(R, z + zeta + 2 * h);
  std::complex<double> value = 1 / r + 1 / r2,
                       dz = (z - zeta) / (r * r * r) - (z + zeta + 2 * h) / (r2 * r2 * r2);
  if (p.infinite_frequency) {
    value -= 1 / r1;
    dz += (z + zeta) / (r1 * r1 * r1);
  } else {
    value += 1 / r1;
    dz -= (z + zeta) / (r1 * r1 * r1);
    const panel::WaveIntegral w =
        panel::wave_integral(K * R, K * (z + zeta), nodes.data(), weights.data(), 48);
    const double e = std::exp(K * (z + zeta)), j0 = std::cyl_bessel_j(0.0, K * R);
    value += std::complex<double>(2 * K * w.F, 2 * M_PI * K * e * j0);
    dz += std::complex<double>(2 * K * K * w.dF_dY, 2 * M_PI * K * K * e * j0);
  }
  const panel::DepthCorrection c = panel::finite_depth_correction(p, R, z, zeta);
  value += std::complex<double>(c.value.re, c.value.im);
  dz += std::complex<double>(c.d_zeta.re, c.d_zeta.im);
  return {value, dz};
}

// John's series (e^{-i omega t}, the outgoing wave i pi Res H0^(1)(k0 R)):
//   G = pi c0 [i J0(k0 R) - Y0(k0 R)] + 4 sum_n (k_n^2 + K^2) / (h (k_n^2 + K^2) - K)
//       cos k_n(z + h) cos k_n(zeta + h) K0(k_n R),
// c0 = 2 k0 cosh k0(z + h) cosh k0(zeta + h) / (sinh k0h cosh k0h + k0 h) the residue at k0, and
// k_n tan(k_n h) = -K with k_n in ((n - 1/2) pi / h, n pi / h) (Wehausen & Laitone 1960, 13.19).
std::complex<double> john_series(double R, double z, double zeta, double K, double h) {
  double k0 = std::max(K, std::sqrt(K / h));
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k0 * h);
    k0 -= (k0 * t - K) / (t + k0 * h * (1 - t * t));
  }
  const double sh = std::sinh(k0 * h), ch = std::cosh(k0 * h);
  const double propagating =
      2 * k0 * std::cosh(k0 * (z + h)) * std::cosh(k0 * (zeta + h)) / (sh * ch + k0 * h);
  std::complex<double> g =
      M_PI * propagating *
      std::complex<double>(-std::cyl_neumann(0.0, k0 * R), std::cyl_bessel_j(0.0, k0 * R));
  for (int n = 1; n < 400; ++n) {
    // k sin(kh) + K cos(kh) changes sign once in the interval: bisection to round-off.
    double a = (n - 0.5) * M_PI / h, b = n * M_PI / h;
    auto f = [&](double k) { return k * std::sin(k * h) + K * std::cos(k * h); };
    const double fa = f(a);
    for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
      const double m = 0.5 * (a + b);
      if ((f(m) > 0) == (fa > 0))
        a = m;
      else
        b = m;
    }
    const double kn = 0.5 * (a + b);
    const double term = 4 * (kn * kn + K * K) / (h * (kn * kn + K * K) - K) *
                        std::cos(kn * (z + h)) * std::cos(kn * (zeta + h)) *
                        std::cyl_bessel_k(0.0, kn * R);
    g += term;
    if (std::abs(term) < 1e-17 * std::abs(g))
      break;
  }
  return g;
}

} // namespace

TEST_CASE("the finite-depth Green function equals John's eigenfunction series",
          "[panel][green][depth][validation]") {
  // Kh from shallow (0.3) to nearly deep (12); heights from the surface to near the bottom;
  // R from a quarter of the depth (where the series still converges fast) to many depths.
  const double h = 10;
  double worst = 0;
  for (double Kh : {0.3, 1.0, 2.0, 5.0, 12.0})
    for (double R : {2.5, 5.0, 12.0, 40.0})
      for (double z : {0.0, -0.5, -3.0, -9.0})
        for (double zeta : {-0.2, -2.0, -7.5}) {
          const double K = Kh / h;
          const std::complex<double> ours = finite_depth_green(R, z, zeta, K, h).value;
          const std::complex<double> series = john_series(R, z, zeta, K, h);
          // Relative to the size of G's parts (1/R and the propagating wave's amplitude), as a
          // cancelling sum is only as accurate as its terms.
          const double scale = std::max(std::abs(series), 1 / R);
          const double err = std::abs(ours - series) / scale;
          if (err > worst) {
            worst = err;
            std::printf("finite-depth G: Kh %.1f R %.1f z %.1f zeta %.1f: ours (%.9f, %.9f) series "
                        "(%.9f, %.9f)\n",
                        Kh, R, z, zeta, ours.real(), ours.imag(), series.real(), series.imag());
          }
          CHECK(err < 1e-6);
        }
  std::printf("finite-depth G against John's series: largest error %.2e\n", worst);
}

TEST_CASE("the finite-depth Green function satisfies the free-surface and bottom conditions",
          "[panel][green][depth][validation]") {
  // Close to the source too (R down to 0.01 h), where the series cannot be summed: on zeta = 0,
  // dG/dzeta = K G; on zeta = -h, dG/dzeta = 0. Both hold for the whole G only if the correction
  // is right, since the deep-water part alone satisfies neither with the bottom's image.
  const double h = 10;
  double worst_surface = 0, worst_bottom = 0;
  for (double Kh : {0.3, 1.0, 2.0, 5.0, 12.0})
    for (double R : {0.1, 0.7, 3.0, 15.0})
      for (double z : {-0.3, -2.0, -6.0, -9.8}) {
        const double K = Kh / h;
        const PointValue top = finite_depth_green(R, z, 0.0, K, h),
                         bottom = finite_depth_green(R, z, -h, K, h);
        const double scale = std::max(std::abs(top.value) * K, std::abs(top.d_zeta));
        worst_surface = std::max(worst_surface, std::abs(top.d_zeta - K * top.value) / scale);
        worst_bottom =
            std::max(worst_bottom, std::abs(bottom.d_zeta) /
                                       std::max(std::abs(bottom.value) / h, 1 / (R * R + 1)));
        CHECK(std::abs(top.d_zeta - K * top.value) < 1e-6 * scale);
        CHECK(std::abs(bottom.d_zeta) <
              1e-6 * std::max(std::abs(bottom.value) / h, 1 / (R * R + 1)));
        // Reciprocity: G(z; zeta) = G(zeta; z).
        const std::complex<double> a = finite_depth_green(R, z, -1.3, K, h).value,
                                   b = finite_depth_green(R, -1.3, z, K, h).value;
        CHECK(std::abs(a - b) < 1e-9 * std::abs(a));
      }
  std::printf("finite-depth G: surface condition %.2e, bottom condition %.2e (relative)\n",
              worst_surface, worst_bottom);
}

TEST_CASE("the infinite-frequency finite-depth Green function vanishes on the free surface",
          "[panel][green][depth][validation]") {
  // phi = 0 on z = 0 and dG/dzeta = 0 on the bottom, to the 1e-8 of the Bessel J0 and J1
  // approximations the integral uses.
  const double h = 10;
  for (double R : {0.1, 1.0, 5.0, 30.0})
    for (double zeta : {-0.2, -3.0, -9.0}) {
      const PointValue at_surface = finite_depth_green(R, 0.0, zeta, 0.0, h);
      const PointValue at_bottom = finite_depth_green(R, zeta, -h, 0.0, h);
      const double scale = 1 / std::hypot(R, zeta);
      CHECK(std::abs(at_surface.value) < 1e-8 * scale);
      CHECK(std::abs(at_bottom.d_zeta) < 1e-7 * scale / h);
    }
}
