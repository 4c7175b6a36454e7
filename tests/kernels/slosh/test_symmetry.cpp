// Invariances of the discrete sloshing core: a 3-D tank forced in its y-z
// plane equals the 2-D tank of one cell across; swapping the roles of x and y changes nothing;
// a mirror-symmetric problem stays mirror-symmetric; every backend agrees with Serial to round-off.
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>

using namespace shipslosh;
using namespace shipslosh::slosh;

namespace {

// Sway along `axis` (0 = x, 1 = y) near resonance, returns the fraction field after `steps`
// fixed steps as (i, j, k) of tank 0 with the swayed axis mapped to "a" and the other to "c":
// out[(a * nc + c) * nz + k].
template <class Space>
std::vector<double> swayed(const GridShape& g, int axis, int steps, double heave = 0) {
  PressureSolverSettings ps;
  ps.tolerance = 1e-13;
  SloshSolver<Space> solver(g, {1000, 0}, ps, TimeStepSettings{});
  std::vector<TankKinematics> kin(g.nb);
  solver.fill(std::vector<double>(g.nb, 0.5 * g.lz), kin);
  for (int n = 0; n < steps; ++n) {
    const double t = n * 2e-3;
    for (auto& k : kin) {
      k.apparent_gravity = {0, 0, -9.81 + heave * std::sin(9.0 * t)};
      k.apparent_gravity[axis] = 2.0 * std::sin(5.0 * t);
    }
    solver.upload_kinematics(kin);
    solver.step(2e-3);
  }
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().surface.fraction);
  const int na = axis == 0 ? g.nx : g.ny, nc = axis == 0 ? g.ny : g.nx;
  std::vector<double> out(std::size_t(na) * nc * g.nz);
  for (int a = 1; a <= na; ++a)
    for (int c = 1; c <= nc; ++c)
      for (int k = 1; k <= g.nz; ++k) {
        const int i = axis == 0 ? a : c, j = axis == 0 ? c : a;
        out[(std::size_t(a - 1) * nc + (c - 1)) * g.nz + (k - 1)] = f(0, i, j, k);
      }
  return out;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0;
  for (std::size_t n = 0; n < a.size(); ++n)
    d = std::max(d, std::abs(a[n] - b[n]));
  return d;
}

} // namespace

TEMPLATE_TEST_CASE("swapping the x and y axes of a 2-D tank changes nothing", "[slosh][symmetry]",
                   SHIPSLOSH_TEST_SPACES) {
  const auto along_y = swayed<TestType>({1, 1, 40, 24, 0.05, 1.0, 0.6}, 1, 300);
  const auto along_x = swayed<TestType>({1, 40, 1, 24, 1.0, 0.05, 0.6}, 0, 300);
  const double d = max_difference(along_y, along_x);
  INFO("max fraction difference " << d);
  CHECK(d < 1e-10);
}

TEMPLATE_TEST_CASE("a 3-D tank forced in its y-z plane equals the tank of one cell across",
                   "[slosh][symmetry]", SHIPSLOSH_TEST_SPACES) {
  const auto thin = swayed<TestType>({1, 1, 40, 24, 0.05, 1.0, 0.6}, 1, 300);
  const auto wide = swayed<TestType>({1, 4, 40, 24, 0.2, 1.0, 0.6}, 1, 300);
  // Every x-slice of the wide tank equals the thin tank.
  const std::size_t per_slice = thin.size();
  double d = 0;
  for (int slice = 0; slice < 4; ++slice)
    for (std::size_t n = 0; n < per_slice; ++n) {
      const std::size_t a = n / (24), k = n % 24; // thin: (a, c = 0, k)
      d = std::max(d, std::abs(wide[(a * 4 + slice) * 24 + k] - thin[n]));
    }
  INFO("max fraction difference " << d);
  CHECK(d < 1e-10);
}

TEMPLATE_TEST_CASE("a mirror-symmetric problem keeps a mirror-symmetric solution",
                   "[slosh][symmetry]", SHIPSLOSH_TEST_SPACES) {
  // Heave only (no sway: amplitude zero along y) with a symmetric initial disturbance from the
  // heave itself: the solution must equal its mirror image j -> ny + 1 - j.
  const GridShape g{1, 1, 40, 24, 0.05, 1.0, 0.6};
  PressureSolverSettings ps;
  ps.tolerance = 1e-13;
  SloshSolver<TestType> solver(g, {1000, 0}, ps, TimeStepSettings{});
  std::vector<double> columns(g.ny);
  for (int j = 1; j <= g.ny; ++j)
    columns[j - 1] = 0.3 + 0.01 * std::cos(2 * M_PI * (g.yc(j) + 0.5));
  std::vector<TankKinematics> kin(1);
  solver.fill_columns(columns, kin);
  for (int n = 0; n < 400; ++n) {
    kin[0].apparent_gravity = {0, 0, -9.81 + 3.0 * std::sin(9.0 * n * 2e-3)};
    solver.upload_kinematics(kin);
    solver.step(2e-3);
  }
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().surface.fraction);
  double d = 0, moved = 0;
  for (int j = 1; j <= g.ny; ++j)
    for (int k = 1; k <= g.nz; ++k) {
      d = std::max(d, std::abs(f(0, 1, j, k) - f(0, 1, g.ny + 1 - j, k)));
      moved = std::max(moved, std::abs(f(0, 1, j, k) - (k <= 12 ? 1.0 : 0.0)));
    }
  INFO("max asymmetry " << d << ", largest change of a fraction " << moved);
  CHECK(moved > 0.1); // the surface did move
  CHECK(d < 1e-10);
}

#if defined(KOKKOS_ENABLE_SERIAL)
// The parallel backends differ from Serial only in the order of their reductions (and a GPU in
// fused multiply-adds); the pressure tolerance is 1e-13.
TEMPLATE_TEST_CASE("every backend agrees with Serial to round-off", "[slosh][backends]",
                   SHIPSLOSH_TEST_SPACES) {
  const GridShape g{2, 6, 20, 12, 0.6, 1.0, 0.6};
  const auto serial = swayed<Kokkos::Serial>(g, 1, 200, 1.0);
  const auto other = swayed<TestType>(g, 1, 200, 1.0);
  const double d = max_difference(serial, other);
  INFO("max fraction difference " << d);
  CHECK(d < 1e-10);
}
#endif
