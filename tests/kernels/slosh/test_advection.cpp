// The momentum predictor's TVD reconstruction (MUSCL with Koren's limiter): exact where the
// velocity is linear, the upwind value at an extremum, and never outside the neighbours' range.
#include "kernels/slosh/momentum.hpp"

#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>

using shipslosh::slosh::koren_face;

TEST_CASE("Koren's face value is exact for linear data and bounded by its neighbours",
          "[slosh][advection]") {
  SECTION("linear data: the face value is the midpoint, whatever the slope") {
    for (double slope : {-3.0, -0.1, 0.2, 5.0}) {
      const double um = 1 - slope, u0 = 1, u1 = 1 + slope;
      CHECK(std::abs(koren_face(um, u0, u1) - (1 + 0.5 * slope)) < 1e-15);
    }
  }
  SECTION("smooth data: the face value of a parabola is off by h^2/12") {
    // u = (x - 1)^2 at x = -h, 0, h, face at h/2. The smooth branch, u0 + (u0 - um)/6 +
    // (u1 - u0)/3 (the kappa = 1/3 scheme, exact for cell averages), misses point values by
    // h^2/12: second order, where first-order upwind is off by u' h/2.
    for (double h : {0.1, 0.05, 0.025}) {
      const double exact = (0.5 * h - 1) * (0.5 * h - 1);
      const double face = koren_face((h + 1) * (h + 1), 1, (h - 1) * (h - 1));
      CHECK(std::abs(face - (exact - h * h / 12)) < 1e-14);
    }
  }
  SECTION("at an extremum the upwind value (no new extremum is made)") {
    CHECK(koren_face(0.0, 1.0, 0.5) == 1.0);
    CHECK(koren_face(2.0, 1.0, 1.5) == 1.0);
    CHECK(koren_face(1.0, 1.0, 3.0) == 1.0);
  }
  SECTION("monotone data: between the upwind value and the next one") {
    for (double um : {0.0, 0.5, 0.9, 0.99})
      for (double u1 : {1.01, 1.5, 3.0, 100.0}) {
        const double face = koren_face(um, 1.0, u1);
        CHECK(face >= 1.0);
        CHECK(face <= u1);
        CHECK(face <= 1.0 + (1.0 - um)); // the limiter's phi <= 2
      }
  }
}
