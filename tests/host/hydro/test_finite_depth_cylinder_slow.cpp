// The truncated cylinder in depth 10 on three graded meshes, each with four
// times the panels of the last: the error against the matched-eigenfunction values falls
// monotonically, and the geometric (Aitken) extrapolation of the three lands on them.
#include "host/hydro/radiation.hpp"
#include "host/mesh/panel_mesh.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;

TEST_CASE("the finite-depth cylinder converges to the matched-eigenfunction solution",
          "[hydro][depth][slow]") {
  const double rho = 1025, g = 9.81, scale = rho * M_PI * 1.0 * 0.5;
  struct Reference {
    double K, a33, b33;
  };
  // K = 1 and 2, where all three meshes are in the asymptotic range (at K = 0.2 and 0.5 the
  // errors of a33 are already below 0.2 % and not monotone).
  const Reference reference[] = {{1.0, 0.9739, 0.2835}, {2.0, 0.9604, 0.0829}};
  double a[2][3], b[2][3];
  const int n_theta[3] = {30, 60, 120};
  for (int m = 0; m < 3; ++m) {
    const int n = n_theta[m];
    const auto cylinder = mesh::vertical_cylinder(1, 0.5, n, n / 15 * 2, n / 5, true);
    const hydro::FrequencySolver solver(cylinder, false, true, 10);
    for (int r = 0; r < 2; ++r) {
      const double omega = std::sqrt(reference[r].K * g);
      const auto f = solver.solve(omega, {}, rho, g).radiation;
      a[r][m] = f.added_mass(2, 2) / scale;
      b[r][m] = f.damping(2, 2) / (omega * scale);
      std::printf("cylinder in depth 10, %zu graded panels, K = %.1f: a33 %.5f (%+.2f %%), b33 "
                  "%.5f (%+.2f %%)\n",
                  cylinder.size(), reference[r].K, a[r][m], 100 * (a[r][m] / reference[r].a33 - 1),
                  b[r][m], 100 * (b[r][m] / reference[r].b33 - 1));
    }
  }
  auto aitken = [](const double* v) {
    return v[2] - (v[2] - v[1]) * (v[2] - v[1]) / ((v[2] - v[1]) - (v[1] - v[0]));
  };
  for (int r = 0; r < 2; ++r) {
    for (int m = 0; m < 2; ++m) {
      CHECK(std::abs(a[r][m + 1] - reference[r].a33) < std::abs(a[r][m] - reference[r].a33));
      CHECK(std::abs(b[r][m + 1] - reference[r].b33) < std::abs(b[r][m] - reference[r].b33));
    }
    const double a_limit = aitken(a[r]), b_limit = aitken(b[r]);
    std::printf("K = %.1f extrapolated: a33 %.5f (%+.3f %%), b33 %.5f (%+.3f %%)\n", reference[r].K,
                a_limit, 100 * (a_limit / reference[r].a33 - 1), b_limit,
                100 * (b_limit / reference[r].b33 - 1));
    // The reference's own four digits, and the extrapolation's: 0.1 %.
    CHECK(std::abs(a_limit / reference[r].a33 - 1) < 1e-3);
    CHECK(std::abs(b_limit / reference[r].b33 - 1) < 1e-3);
  }
}
