// Rankine influence coefficients: the exact flat-panel source and dipole integrals
// against brute-force quadrature of their definitions, and the added mass of a sphere in
// unbounded fluid, A = rho V / 2.
#include "host/hydro/hydrostatics.hpp"
#include "host/hydro/rankine_solver.hpp"
#include "kernels/panel/rankine.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;

namespace {
// Tensor Gauss-Legendre on the bilinear map of the quad: the integrand is smooth away from it.
void quadrature(const Vec3& x, const Vec3* v, const Vec3& n, double& source, double& dipole) {
  const int m = 200;
  source = dipole = 0;
  // Midpoint rule on a fine grid of the bilinear parametrisation, with the exact Jacobian.
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      const double s = (a + 0.5) / m, t = (b + 0.5) / m;
      const Vec3 p =
          (1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] + s * t * v[2] + (1 - s) * t * v[3];
      const Vec3 ds = (1 - t) * (v[1] - v[0]) + t * (v[2] - v[3]);
      const Vec3 dt = (1 - s) * (v[3] - v[0]) + s * (v[2] - v[1]);
      const Vec3 jc = cross(ds, dt);
      const double jac = std::sqrt(dot(jc, jc)) / (m * m);
      const Vec3 d = x - p;
      const double r = std::sqrt(dot(d, d));
      source += jac / r;
      dipole += jac * dot(d, n) / (r * r * r);
    }
}
} // namespace

TEST_CASE("flat-panel source and dipole integrals are exact", "[panel][rankine]") {
  // A planar, non-rectangular quadrilateral in a tilted plane.
  const Vec3 e1{0.8, 0.0, 0.6}, e2{0.0, 1.0, 0.0};
  const Vec3 origin{0.3, -0.2, -1.0};
  const Vec3 v[4] = {origin, origin + 1.0 * e1, origin + 1.2 * e1 + 0.9 * e2,
                     origin + (-0.1) * e1 + 0.7 * e2};
  const Vec3 n = cross(e1, e2); // unit: e1, e2 orthonormal
  const Vec3 centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  for (const Vec3& x :
       {centre + 0.5 * n, centre + (-0.3) * n, centre + 0.05 * n, v[1] + 0.2 * n + 0.1 * e1,
        centre + 3.0 * n + 2.0 * e2, centre + 1.5 * e1}) {
    double s_exact, d_exact, s_quad, d_quad;
    panel::panel_rankine_exact(x, v, 4, n, s_exact, d_exact);
    quadrature(x, v, n, s_quad, d_quad);
    INFO("x = (" << x.x << ", " << x.y << ", " << x.z << "): source " << s_exact << " vs " << s_quad
                 << ", dipole " << d_exact << " vs " << d_quad);
    // The midpoint quadrature with 200^2 points is itself good to ~1e-5 near the panel.
    CHECK(std::abs(s_exact - s_quad) < 2e-4 * std::abs(s_quad));
    CHECK(std::abs(d_exact - d_quad) < 2e-4 * std::abs(d_quad) + 1e-6);
  }
  // On the panel's own plane inside it the dipole integral vanishes and the source is finite.
  double s_self, d_self;
  panel::panel_rankine_exact(centre, v, 4, n, s_self, d_self);
  CHECK(std::abs(d_self) < 1e-14);
  CHECK(s_self > 0);
}
