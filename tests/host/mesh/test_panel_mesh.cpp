// Panel meshes: readers round-trip, symmetric halves, and bad meshes are clear errors.
#include "host/hydro/hydrostatics.hpp"
#include "host/mesh/panel_mesh.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace shipslosh;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::WithinRel;

namespace {
std::string scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("shipslosh_mesh_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
} // namespace

TEST_CASE("a GDF mesh round-trips", "[mesh]") {
  const auto m = mesh::symmetrize(mesh::vertical_cylinder(1, 0.5, 24, 3, 3), false);
  const std::string path = scratch("cyl.gdf");
  mesh::write_gdf(m, path);
  auto back = mesh::read_mesh(path);
  CHECK(back.size() == m.size());
  CHECK(back.symmetric_y);
  CHECK_THAT(hydro::compute_hydrostatics(back).volume,
             WithinRel(hydro::compute_hydrostatics(m).volume, 1e-14));
}

TEST_CASE("Nemoh and STL meshes are read", "[mesh]") {
  // A unit-draft 2 x 2 box bottom and sides as Nemoh quads (no symmetry).
  const auto box = mesh::box(2, 2, 1, 1, 1, 1);
  const std::string dat = scratch("box.dat");
  {
    std::ofstream out(dat);
    out << "2 0\n";
    for (std::size_t v = 0; v < box.vertices.size(); ++v)
      out << v + 1 << " " << box.vertices[v][0] << " " << box.vertices[v][1] << " "
          << box.vertices[v][2] << "\n";
    out << "0 0. 0. 0.\n";
    for (const auto& p : box.panels)
      out << p[0] + 1 << " " << p[1] + 1 << " " << p[2] + 1 << " " << p[3] + 1 << "\n";
    out << "0 0 0 0\n";
  }
  CHECK_THAT(hydro::compute_hydrostatics(mesh::read_mesh(dat)).volume, WithinRel(4.0, 1e-14));
  // The same box as ASCII and binary STL triangles.
  const std::string ascii = scratch("box_ascii.stl"), binary = scratch("box_binary.stl");
  {
    std::ofstream a(ascii);
    std::ofstream b(binary, std::ios::binary);
    a << "solid box\n";
    char header[80] = {};
    b.write(header, 80);
    const std::uint32_t count = std::uint32_t(2 * box.panels.size());
    b.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& p : box.panels)
      for (const auto& tri :
           {std::array<int, 3>{p[0], p[1], p[2]}, std::array<int, 3>{p[0], p[2], p[3]}}) {
        a << "facet normal 0 0 0\n outer loop\n";
        float rec[12] = {};
        for (int k = 0; k < 3; ++k) {
          const auto& v = box.vertices[tri[k]];
          a << "  vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
          for (int c = 0; c < 3; ++c)
            rec[3 + 3 * k + c] = float(v[c]);
        }
        a << " endloop\nendfacet\n";
        b.write(reinterpret_cast<const char*>(rec), 48);
        const std::uint16_t attr = 0;
        b.write(reinterpret_cast<const char*>(&attr), 2);
      }
    a << "endsolid box\n";
  }
  CHECK_THAT(hydro::compute_hydrostatics(mesh::read_mesh(ascii)).volume, WithinRel(4.0, 1e-14));
  CHECK_THAT(hydro::compute_hydrostatics(mesh::read_mesh(binary)).volume, WithinRel(4.0, 1e-7));
}

TEST_CASE("bad meshes are clear errors", "[mesh][errors]") {
  SECTION("missing file") {
    CHECK_THROWS_WITH(mesh::read_mesh("/nonexistent/hull.gdf"),
                      ContainsSubstring("cannot open the mesh file"));
  }
  SECTION("unknown format") {
    CHECK_THROWS_WITH(mesh::read_mesh("hull.obj"), ContainsSubstring("unknown mesh format"));
  }
  SECTION("truncated GDF names the line") {
    const std::string path = scratch("short.gdf");
    std::ofstream(path) << "title\n1 9.81\n0 0\n2\n0 0 -1  1 0 -1  1 1 -1  0 1 -1\n0 0 -1 1 0\n";
    CHECK_THROWS_WITH(mesh::read_mesh(path),
                      ContainsSubstring("short.gdf:6: the file ends before panel 2"));
  }
  SECTION("non-numeric GDF value") {
    const std::string path = scratch("text.gdf");
    std::ofstream(path) << "title\n1 9.81\n0 0\n1\n0 0 -1  1 0 -1  1 1 -1  0 1 x\n";
    CHECK_THROWS_WITH(mesh::read_mesh(path), ContainsSubstring("text.gdf:5: 'x' is not a number"));
  }
  SECTION("Nemoh panel with an undefined node") {
    const std::string path = scratch("bad.dat");
    std::ofstream(path) << "2 0\n1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n0 0 0 0\n1 2 3 9\n0 0 0 0\n";
    CHECK_THROWS_WITH(mesh::read_mesh(path),
                      ContainsSubstring("bad.dat:6: panel refers to node 9"));
  }
  SECTION("panels above the waterline are rejected, or clipped on request") {
    auto hull = mesh::box(2, 1, 1, 2, 2, 2);
    for (auto& v : hull.vertices)
      v[2] += 0.25; // floats 0.25 m higher: the sides stick out
    auto rejected = hull;
    CHECK_THROWS_WITH(mesh::check_mesh(rejected), ContainsSubstring("above the waterline"));
    auto clipped = hull;
    const auto report = mesh::check_mesh(clipped, true);
    CHECK(report.above_waterline > 0);
    CHECK_THAT(hydro::compute_hydrostatics(clipped).volume, WithinRel(2 * 1 * 0.75, 1e-13));
  }
  SECTION("inward normals are detected, and fixed on request") {
    auto hull = mesh::vertical_cylinder(1, 0.5, 16, 2, 2);
    for (auto& p : hull.panels) {
      if (p[3] == p[2]) {
        std::swap(p[1], p[2]);
        p[3] = p[2];
      } else {
        std::reverse(p.begin(), p.end());
      }
    }
    auto rejected = hull;
    CHECK_THROWS_WITH(mesh::check_mesh(rejected), ContainsSubstring("normals point into the body"));
    const auto report = mesh::check_mesh(hull, false, true);
    CHECK(report.normals_inward);
    CHECK(hydro::compute_hydrostatics(hull).volume > 0);
  }
  SECTION("degenerate panel") {
    auto hull = mesh::box(2, 1, 1, 1, 1, 1);
    const auto p = hull.panels[0];
    hull.vertices[p[1]] = hull.vertices[p[0]];
    hull.vertices[p[2]] = hull.vertices[p[0]];
    CHECK_THROWS_WITH(mesh::check_mesh(hull), ContainsSubstring("panel 1 is degenerate"));
  }
}

TEST_CASE("mirror symmetry about y = 0 is recognised, and its absence", "[mesh][symmetry]") {
  // The ship hull's warped quads too: corners are matched, not centroids of a split.
  mesh::PanelMesh hull = mesh::ship_hull(100, 20, 6, 0.6, 0.95, 12, 5);
  CHECK(mesh::mirror_symmetric_y(hull));
  CHECK(mesh::mirror_symmetric_y(mesh::hemisphere(1.0, 16, 6)));
  CHECK(mesh::mirror_symmetric_y(mesh::symmetrize(mesh::box(10, 4, 2, 4, 4, 2), false)));
  mesh::PanelMesh shifted = hull;
  for (auto& v : shifted.vertices)
    v[1] += 0.01;
  CHECK_FALSE(mesh::mirror_symmetric_y(shifted));
  mesh::PanelMesh bent = hull;
  bent.vertices[0][2] -= 0.05; // one corner moved on one side only
  CHECK_FALSE(mesh::mirror_symmetric_y(bent));
}

TEST_CASE("the waterplane lid covers the waterplane, facing up", "[mesh][lid]") {
  // Its area against the body's waterplane area from the hydrostatics (the divergence theorem),
  // for a hemisphere, a box and the ship hull; normals +z, every panel inside the waterline.
  struct Body {
    const char* name;
    mesh::PanelMesh mesh;
    double size;
  };
  const std::vector<Body> bodies = {{"hemisphere", mesh::cubed_hemisphere(1.0, 14), 0.15},
                                    {"box", mesh::box(10, 4, 2, 10, 4, 2), 0.5},
                                    {"ship", mesh::ship_hull(100, 20, 6, 0.6, 0.95, 12, 5), 4.0}};
  for (const auto& b : bodies) {
    const auto lid = mesh::waterplane_lid(b.mesh, b.size);
    double area = 0;
    for (std::size_t p = 0; p < lid.size(); ++p) {
      const auto g = mesh::panel_geometry(lid, p);
      area += g.area;
      CHECK(g.normal[2] > 1 - 1e-12);
      CHECK(std::abs(g.centroid[2]) < 1e-12);
    }
    const double waterplane = hydro::compute_hydrostatics(b.mesh).waterplane_area;
    std::printf("waterplane lid of the %s: %zu panels, area %.5g, waterplane %.5g (%+.3f %%)\n",
                b.name, lid.size(), area, waterplane, 100 * (area / waterplane - 1));
    // The lid follows the waterline with straight chords between its stations: within 1 % of
    // its area (2.2 % with even stations on the hemisphere; cosine-spaced: 0.97 %).
    CHECK(std::abs(area / waterplane - 1) < 0.01);
  }
  // And converges on the waterplane as the panels shrink (chords: second order).
  auto lid_error = [](double size) {
    const auto body = mesh::cubed_hemisphere(1.0, 14);
    const auto lid = mesh::waterplane_lid(body, size);
    double area = 0;
    for (std::size_t p = 0; p < lid.size(); ++p)
      area += mesh::panel_geometry(lid, p).area;
    return std::abs(area / hydro::compute_hydrostatics(body).waterplane_area - 1);
  };
  const double coarse = lid_error(0.3), fine = lid_error(0.15);
  std::printf(
      "waterplane lid of the hemisphere: area error %.3e at 0.3, %.3e at 0.15 (order %.2f)\n",
      coarse, fine, std::log2(coarse / fine));
  CHECK(std::log2(coarse / fine) > 1.5);
  CHECK_THROWS_AS(mesh::waterplane_lid(mesh::sphere(1.0, 4), 0.2), mesh::MeshError); // no waterline
}
