// Hydrostatics by the divergence theorem: exact for a box, second-order
// convergent for a cylinder and a hemisphere, identical for symmetric and full meshes.
#include "host/hydro/hydrostatics.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("box hydrostatics are exact", "[hydro][hydrostatics]") {
  const double L = 4, B = 2, T = 1.5;
  for (auto m :
       {mesh::box(L, B, T, 8, 4, 3), mesh::symmetrize(mesh::box(L, B, T, 8, 4, 3), true)}) {
    const auto h = hydro::compute_hydrostatics(m);
    CHECK_THAT(h.volume, WithinRel(L * B * T, 1e-13));
    CHECK_THAT(h.centre_of_buoyancy[0], WithinAbs(0, 1e-13));
    CHECK_THAT(h.centre_of_buoyancy[1], WithinAbs(0, 1e-13));
    CHECK_THAT(h.centre_of_buoyancy[2], WithinRel(-T / 2, 1e-13));
    CHECK_THAT(h.waterplane_area, WithinRel(L * B, 1e-13));
    CHECK_THAT(h.waterplane_ixx, WithinRel(L * B * B * B / 12, 1e-13));
    CHECK_THAT(h.waterplane_iyy, WithinRel(B * L * L * L / 12, 1e-13));
    CHECK_THAT(h.waterplane_ixy, WithinAbs(0, 1e-13));
    CHECK_THAT(h.wetted_area, WithinRel(L * B + 2 * (L + B) * T, 1e-13));
    for (int c = 0; c < 2; ++c)
      CHECK_THAT(h.normal_integral[c], WithinAbs(0, 1e-12));
    // GM_T = B^2 / (12 T) + z_B - z_G, for G on the waterline.
    const auto gm = hydro::metacentric_heights(h, 0.0);
    CHECK_THAT(gm[0], WithinRel(B * B / (12 * T) - T / 2, 1e-12));
    CHECK_THAT(gm[1], WithinRel(L * L / (12 * T) - T / 2, 1e-12));
    // Restoring matrix of the freely floating box (m = rho V), G at the waterline.
    const double rho = 1025, g = 9.81;
    const auto C = hydro::restoring_matrix(h, {rho * h.volume, {0, 0, 0}}, rho, g);
    CHECK_THAT(C(2, 2), WithinRel(rho * g * L * B, 1e-13));
    CHECK_THAT(C(3, 3), WithinRel(rho * g * h.volume * gm[0], 1e-12));
    CHECK_THAT(C(4, 4), WithinRel(rho * g * h.volume * gm[1], 1e-12));
    CHECK_THAT(C(2, 4), WithinAbs(0, 1e-9));
  }
}

TEST_CASE("cylinder and hemisphere hydrostatics converge at second order",
          "[hydro][hydrostatics]") {
  const double R = 1, T = 0.5;
  double previous_cyl = 0, previous_hemi = 0;
  for (int n : {16, 32, 64}) {
    const auto hc = hydro::compute_hydrostatics(mesh::vertical_cylinder(R, T, n, 4, 4));
    const auto hh = hydro::compute_hydrostatics(mesh::hemisphere(R, n, n / 2));
    const double ec = std::abs(hc.volume / (M_PI * R * R * T) - 1);
    const double eh = std::abs(hh.volume / (2.0 / 3 * M_PI * R * R * R) - 1);
    // The inscribed polygon's area is exactly (n/2) sin(2 pi/n) R^2.
    CHECK_THAT(hc.volume, WithinRel(0.5 * n * std::sin(2 * M_PI / n) * R * R * T, 1e-12));
    CHECK_THAT(hc.centre_of_buoyancy[2], WithinRel(-T / 2, 1e-12));
    std::printf("n = %d: cylinder volume error %.3e, hemisphere %.3e\n", n, ec, eh);
    if (previous_cyl > 0) {
      CHECK(std::log2(previous_cyl / ec) > 1.9);
      CHECK(std::log2(previous_hemi / eh) > 1.9);
    }
    previous_cyl = ec;
    previous_hemi = eh;
  }
}
