// The chamfered section's exact geometry (host/tank/section.hpp): areas against the closed form,
// the cut cells' fractions summing to the section, each cut cell's wall (what its face apertures
// leave closed) equal to the chamfer's piece in it, and the heeled still liquid against the
// rectangle's closed form.
#include "host/tank/section.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <stdexcept>

using namespace shipslosh::tank;
using Catch::Approx;

namespace {

// The sloshingTank3D section of OpenFOAM's tutorials: 40 m across, 30 m high, 45-degree
// chamfers of 5 m low and 10 m high.
TankSection lng_section() {
  TankSection s;
  s.breadth = 40;
  s.height = 30;
  s.lower = {5, 5};
  s.upper = {10, 10};
  return s;
}

// An asymmetric-angle section: chamfers that are not at 45 degrees and end off the grid's lines.
TankSection odd_section() {
  TankSection s;
  s.breadth = 3.7;
  s.height = 2.3;
  s.lower = {0.83, 0.41};
  s.upper = {0.52, 0.77};
  return s;
}

double closed_form_area(const TankSection& s) {
  return s.breadth * s.height - s.lower.width * s.lower.height - s.upper.width * s.upper.height;
}

} // namespace

TEST_CASE("a chamfered section's outline has the area of the rectangle less its four corners",
          "[section]") {
  for (const TankSection& s : {lng_section(), odd_section(), TankSection{}}) {
    const Polygon p = outline(s);
    CHECK(area(p) == Approx(closed_form_area(s)).epsilon(1e-14));
    const Point2 c = centroid(p);
    CHECK(std::abs(c.y) < 1e-14 * s.breadth); // symmetric port and starboard
  }
  CHECK(outline(TankSection{}).size() == 4); // no chamfers: no extra vertices
  CHECK(outline(lng_section()).size() == 8);
}

TEST_CASE("out-of-range chamfers are refused, naming what is wrong", "[section]") {
  TankSection s = lng_section();
  s.lower.width = 21;
  CHECK_THROWS_AS(check_section(s), std::invalid_argument);
  s = lng_section();
  s.lower.height = 25; // 25 + 10 > 30
  CHECK_THROWS_AS(check_section(s), std::invalid_argument);
  s = lng_section();
  s.upper = {3, 0};
  CHECK_THROWS_AS(check_section(s), std::invalid_argument);
  s = lng_section();
  s.lower.width = NAN;
  CHECK_THROWS_AS(check_section(s), std::invalid_argument);
}

TEST_CASE("cut cells: the cells' fractions add up to the exact section, symmetric, in [0, 1]",
          "[section]") {
  for (const TankSection& s : {lng_section(), odd_section()})
    for (const auto& [ny, nz] : {std::pair{8, 6}, std::pair{37, 23}, std::pair{120, 90}}) {
      const CutCells c = cut_cells(s, ny, nz);
      const double cell_area = (s.breadth / ny) * (s.height / nz);
      double total = 0;
      for (int j = 1; j <= ny; ++j)
        for (int k = 1; k <= nz; ++k) {
          const double f = c.cell_at(j, k);
          REQUIRE(f >= 0);
          REQUIRE(f <= 1);
          CHECK(f == Approx(c.cell_at(ny + 1 - j, k)).margin(1e-13));
          total += f * cell_area;
        }
      CHECK(total == Approx(closed_form_area(s)).epsilon(1e-12));
    }
}

TEST_CASE("cut cells: what a cell's face apertures leave closed is the chamfer's piece in it",
          "[section]") {
  // The divergence theorem on the cell's open part: its walls' area vector (outward) is minus
  // the sum of its open faces' area vectors. Away from the bounding rectangle the only wall in a
  // cell is a chamfer's segment, whose length in the cell and outward normal are known exactly.
  const TankSection s = odd_section();
  const int ny = 41, nz = 29;
  const CutCells c = cut_cells(s, ny, nz);
  const double dy = s.breadth / ny, dz = s.height / nz;
  const Polygon p = outline(s);
  int cut = 0;
  for (int j = 2; j < ny; ++j)
    for (int k = 2; k < nz; ++k) {
      const double wall_y = -(c.y_face_at(j, k) - c.y_face_at(j - 1, k)) * dz;
      const double wall_z = -(c.z_face_at(j, k) - c.z_face_at(j, k - 1)) * dy;
      const double y0 = -s.breadth / 2 + (j - 1) * dy, z0 = (k - 1) * dz;
      const Polygon box{{y0, z0}, {y0 + dy, z0}, {y0 + dy, z0 + dz}, {y0, z0 + dz}};
      double expected_y = 0, expected_z = 0;
      for (std::size_t e = 0; e < p.size(); ++e) {
        const Point2 a = p[e], b = p[(e + 1) % p.size()];
        const double length = std::hypot(b.y - a.y, b.z - a.z);
        const double inside = length_inside(box, a, b);
        // Outward of a counter-clockwise outline: the edge direction turned clockwise.
        expected_y += inside * (b.z - a.z) / length;
        expected_z -= inside * (b.y - a.y) / length;
      }
      CHECK(wall_y == Approx(expected_y).margin(1e-12));
      CHECK(wall_z == Approx(expected_z).margin(1e-12));
      cut += expected_y != 0 || expected_z != 0;
      if (c.cell_at(j, k) == 0) {
        CHECK(c.y_face_at(j, k) == 0); // a closed cell has no open face
        CHECK(c.z_face_at(j, k) == 0);
      }
    }
  CHECK(cut > 4 * (ny + nz) / 10); // the check did meet the chamfers
}

TEST_CASE("the still liquid of a heeled rectangle: the closed-form centroid, volume kept",
          "[section]") {
  // A b x d rectangle of liquid heeled by phi (free surface not reaching bottom or roof): the
  // surface turns about its centre, y_G = b^2 tan(phi) / (12 d), z_G = d/2 + b^2 tan^2(phi) /
  // (24 d), in axes heeled with the tank; apparent gravity (g sin phi, -g cos phi).
  TankSection s;
  s.breadth = 2;
  s.height = 2;
  const double d = 0.8, g = 9.81;
  for (double phi : {0.0, 0.1, -0.25, 0.5}) {
    const StillLiquid w = still_liquid(s, d, g * std::sin(phi), -g * std::cos(phi));
    const double t = std::tan(phi);
    CHECK(w.area == Approx(s.breadth * d).epsilon(1e-13));
    CHECK(w.centroid.y == Approx(s.breadth * s.breadth * t / (12 * d)).margin(1e-13));
    CHECK(w.centroid.z == Approx(d / 2 + s.breadth * s.breadth * t * t / (24 * d)).epsilon(1e-13));
    CHECK(w.surface_offset == Approx(d * std::cos(phi)).epsilon(1e-13));
  }
  // A chamfered section keeps the upright volume whatever the heel, and upright its surface is
  // at the depth.
  const TankSection lng = lng_section();
  const double upright = still_liquid(lng, 12, 0, -g).area;
  CHECK(upright == Approx(40 * 12 - 25).epsilon(1e-14));
  CHECK(still_liquid(lng, 12, 0, -g).surface_offset == Approx(12).epsilon(1e-14));
  for (double phi : {0.2, 0.6, 1.2})
    CHECK(still_liquid(lng, 12, -g * std::sin(phi), -g * std::cos(phi)).area ==
          Approx(upright).epsilon(1e-12));
}
