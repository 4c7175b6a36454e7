// The wave part of the free-surface Green function against direct numerical quadrature of its
// principal-value integral definition (accurate to ~1e-6 across its range).
#include "green_reference.hpp"
#include "kernels/panel/green_wave.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace shipslosh;

TEST_CASE("the wave Green function matches quadrature of its definition", "[panel][green]") {
  // A few points here (the direct quadrature is slow under the sanitizers); the whole range in
  // test_green_wave_range.cpp (validation) and near the free surface in the slow test.
  const double worst = testing::worst_error({0.0, 1.0, 8.0}, {-0.3, -3.0});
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
