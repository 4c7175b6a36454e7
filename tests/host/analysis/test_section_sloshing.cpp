// The finite-element sloshing modes of a section (host/analysis/section_sloshing.hpp) against the
// two exact solutions there are: the rectangle (omega^2 = g k tanh(k h), k = n pi / b; and the
// box's modes along a prismatic tank, k^2 = (pi / L)^2 + (n pi / b)^2) and the
// 90-degree V-shaped tank (Lamb 1932, §258: odd mode phi = y z with omega^2 = g / h; even mode
// cosh(ky) cos(kz) + cos(ky) cosh(kz) with tan(kh) + tanh(kh) = 0, omega^2 = g k tanh(k h)),
// each at the second order of linear elements; then the LNG section's modes converging to a
// limit (docs/references.md §6).
#include "host/analysis/linear_sloshing.hpp"
#include "host/analysis/section_sloshing.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>

using namespace shipslosh;
using Catch::Approx;

namespace {

constexpr double g = 9.81;

// The order of convergence from three meshes, each twice as fine as the one before.
double observed_order(double coarse, double medium, double fine, double exact) {
  return std::log2(std::abs(coarse - exact) / std::abs(medium - exact)) * 0.5 +
         std::log2(std::abs(medium - exact) / std::abs(fine - exact)) * 0.5;
}

// The root of tan(x) + tanh(x) = 0 in (pi/2, pi), by bisection.
double lamb_even_root() {
  double lo = M_PI / 2 + 1e-9, hi = M_PI;
  for (int n = 0; n < 200; ++n) {
    const double mid = (lo + hi) / 2;
    (std::tan(mid) + std::tanh(mid) < 0 ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

} // namespace

TEST_CASE("section modes of a rectangle: Faltinsen's frequencies at second order",
          "[section][sloshing]") {
  tank::TankSection s;
  s.breadth = 1;
  s.height = 1;
  const double depth = 0.5;
  double by_mesh[3][4];
  int level = 0;
  for (int across : {64, 128, 256}) {
    const auto modes = analysis::section_modes(s, depth, g, 4, {across, across / 2});
    REQUIRE(modes.size() == 4);
    for (int n = 1; n <= 4; ++n) {
      by_mesh[level][n - 1] = modes[n - 1].frequency;
      CHECK(modes[n - 1].antisymmetric == (n % 2 == 1));
    }
    ++level;
  }
  for (int n = 1; n <= 4; ++n) {
    const double exact = analysis::natural_frequency(n, s.breadth, depth, g);
    CHECK(by_mesh[2][n - 1] == Approx(exact).epsilon(1e-3));
    const double order =
        observed_order(by_mesh[0][n - 1], by_mesh[1][n - 1], by_mesh[2][n - 1], exact);
    CHECK(order > 1.8);
    CHECK(order < 2.2);
  }
}

TEST_CASE("section modes along a prismatic tank: the rectangular box's frequencies at second "
          "order",
          "[section][sloshing]") {
  // A box of length L: phi = cos(kx x) cos(ky y) cosh(k z), x and y from an end and a side
  // wall, z from the bottom, k^2 = kx^2 + ky^2 with kx = pi / L and ky = n pi / b, and
  // omega^2 = g k tanh(k h). The lowest is n = 0, uniform across.
  tank::TankSection s;
  s.breadth = 1;
  s.height = 1;
  const double depth = 0.4, length = 1.5, kx = M_PI / length;
  double by_mesh[3][4];
  int level = 0;
  for (int across : {64, 128, 256}) {
    const auto modes = analysis::section_modes(s, depth, g, 4, {across, across / 2}, kx);
    REQUIRE(modes.size() == 4);
    for (int n = 0; n < 4; ++n) {
      by_mesh[level][n] = modes[n].frequency;
      CHECK(modes[n].antisymmetric == (n % 2 == 1));
    }
    ++level;
  }
  for (int n = 0; n < 4; ++n) {
    const double k = std::hypot(kx, n * M_PI / s.breadth);
    const double exact = std::sqrt(g * k * std::tanh(k * depth));
    INFO("n = " << n << ": " << by_mesh[2][n] << " rad/s, exact " << exact);
    CHECK(by_mesh[2][n] == Approx(exact).epsilon(1e-3));
    const double order = observed_order(by_mesh[0][n], by_mesh[1][n], by_mesh[2][n], exact);
    CHECK(order > 1.8);
    CHECK(order < 2.2);
  }
}

TEST_CASE("section modes of the 90-degree V tank: Lamb's odd and even modes at second order",
          "[section][sloshing]") {
  // Chamfers meeting at the bottom's centre at 45 degrees; the liquid below their top.
  tank::TankSection s;
  s.breadth = 2;
  s.height = 2;
  s.lower = {1, 1};
  const double depth = 0.6;
  const double odd_exact = std::sqrt(g / depth);
  const double x = lamb_even_root();
  const double even_exact = std::sqrt(g * (x / depth) * std::tanh(x));
  double odd[3], even[3];
  int level = 0;
  for (int across : {16, 32, 64}) {
    const auto modes = analysis::section_modes(s, depth, g, 2, {across, across / 2});
    REQUIRE(modes.size() == 2);
    CHECK(modes[0].antisymmetric);
    CHECK_FALSE(modes[1].antisymmetric);
    odd[level] = modes[0].frequency;
    even[level] = modes[1].frequency;
    ++level;
  }
  CHECK(odd[2] == Approx(odd_exact).epsilon(1e-3));
  CHECK(even[2] == Approx(even_exact).epsilon(2e-3));
  CHECK(observed_order(odd[0], odd[1], odd[2], odd_exact) > 1.8);
  CHECK(observed_order(even[0], even[1], even[2], even_exact) > 1.8);
}

TEST_CASE("section modes of the LNG section converge at every kind of filling",
          "[section][sloshing]") {
  // sloshingTank3D's section (40 x 30 m, 45-degree chamfers of 5 m low and 10 m high), filled
  // within the lower chamfers, between the chamfers and within the upper ones. Where the
  // surface meets a vertical wall the modes are smooth and the differences between meshes
  // shrink by 4 per halving. Where it meets the upper chamfer the liquid has a 135-degree corner
  // there, whose singular flow lowers the order (ratios of 3.45 and 3.62 measured on meshes of
  // 64 to 512 elements across). Richardson's estimate with the observed ratio puts the finest
  // mesh within 1e-3 of the limit.
  tank::TankSection s;
  s.breadth = 40;
  s.height = 30;
  s.lower = {5, 5};
  s.upper = {10, 10};
  for (double depth : {3.0, 12.0, 25.0}) {
    double f[3];
    int level = 0;
    for (int across : {32, 64, 128}) {
      const auto modes = analysis::section_modes(s, depth, g, 1, {across, across / 2});
      REQUIRE(modes.size() == 1);
      CHECK(modes[0].antisymmetric);
      f[level++] = modes[0].frequency;
    }
    INFO("depth " << depth << " m: omega_1 = " << f[2] << " rad/s");
    const double ratio = (f[0] - f[1]) / (f[1] - f[2]);
    const bool surface_on_chamfer = depth > s.height - s.upper.height;
    CHECK(ratio > (surface_on_chamfer ? 2.5 : 3.4));
    CHECK(ratio < 4.6);
    const double limit = f[2] + (f[2] - f[1]) / (ratio - 1);
    CHECK(f[2] == Approx(limit).epsilon(1e-3));
  }
}
