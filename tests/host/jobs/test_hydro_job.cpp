// The `hydro` job end to end: the BEMIO layout, units and descriptions, the physics it must keep
// (symmetric A and B, heave RAO -> 1 in long waves), the cache, and bad hydro cases.
#include "host/io/hdf5.hpp"

#include "cli_runner.hpp"

#include <catch2/catch_test_macros.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

using namespace shipslosh::io;

namespace {
using Result = shipslosh::testing::CliResult;
Result run(const std::string& args) { return shipslosh::testing::run_cli(args); }
const char* small_case = R"(job: hydro
body:
  name: ball
  mesh: {generator: hemisphere, radius: 1.0, divisions: 6}
  centre_of_gravity: [0, 0, -0.375]
frequencies: {min: 0.5, max: 3.0, count: 4}
headings: {min: 0, max: 90, count: 2}
)";
} // namespace

TEST_CASE("the hydro job writes a BEMIO database", "[hydro][job]") {
  const std::string dir = "/tmp/shipslosh_hydro_" + std::to_string(getpid());
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  std::ofstream(dir + "/case.yaml") << small_case;
  const Result r = run("hydro " + dir + "/case.yaml --out " + dir + "/out");
  INFO(r.out);
  REQUIRE(r.code == 0);
  H5File f = open_file_read(dir + "/out/hydro.h5");
  std::vector<hsize_t> shape;
  const auto w = read_dataset(f.get(), "/simulation_parameters/w", shape);
  CHECK(shape == std::vector<hsize_t>{4});
  const auto a = read_dataset(f.get(), "/body1/hydro_coeffs/added_mass/all", shape);
  CHECK(shape == std::vector<hsize_t>{6, 6, 4});
  const auto b = read_dataset(f.get(), "/body1/hydro_coeffs/radiation_damping/all", shape);
  const auto x = read_dataset(f.get(), "/body1/hydro_coeffs/excitation/re", shape);
  CHECK(shape == std::vector<hsize_t>{6, 2, 4});
  const auto rao = read_dataset(f.get(), "/body1/rao/mag", shape);
  const auto k =
      read_dataset(f.get(), "/body1/hydro_coeffs/radiation_damping/impulse_response_fun/K", shape);
  CHECK(shape[0] == 6);
  CHECK(shape[2] > 10);
  // Every dataset has units and a description.
  for (const char* path : {"/simulation_parameters/w", "/body1/hydro_coeffs/added_mass/all",
                           "/body1/hydro_coeffs/excitation/phase", "/body1/properties/name"}) {
    H5Dataset ds(H5Dopen2(f.get(), path, H5P_DEFAULT), "open");
    INFO(path);
    CHECK_NOTHROW(read_string_attribute(ds.get(), "units"));
    CHECK_FALSE(read_string_attribute(ds.get(), "description").empty());
  }
  // Symmetric coefficient matrices; the heave RAO tends to 1 in long waves (ka = 0.025 here).
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int q = 0; q < 4; ++q) {
        const double aij = a[(i * 6 + j) * 4 + q], aji = a[(j * 6 + i) * 4 + q];
        CHECK(std::abs(aij - aji) < 5e-3 * std::abs(a[(2 * 6 + 2) * 4 + q]));
      }
  CHECK(std::abs(rao[(2 * 2 + 0) * 4 + 0] - 1) < 0.01);
  // Run again: the database is up to date and kept.
  const Result again = run("hydro " + dir + "/case.yaml --out " + dir + "/out");
  CHECK(again.code == 0);
  CHECK(again.out.find("is up to date") != std::string::npos);
  std::system(("rm -rf " + dir).c_str());
}

TEST_CASE("the hydro job in finite depth records the depth and keys its cache by it",
          "[hydro][job][depth]") {
  const std::string dir = "/tmp/shipslosh_hydro_depth_" + std::to_string(getpid());
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  auto write_case = [&](const std::string& depth) {
    std::ofstream(dir + "/case.yaml")
        << "job: hydro\nbody:\n  mesh: {generator: cylinder, radius: 1, draft: 0.5, "
           "panels: [24, 3, 5], graded: true}\nenvironment: {depth: "
        << depth
        << "}\nfrequencies: {min: 1, max: 3, count: 3}\nheadings: {min: 0, max: 0, count: 1}\n"
           "output:\n  field_points:\n    - {x: 6, y: 0}\n    - {x: 0, y: 6, z: -0.3}\n";
  };
  write_case("10");
  const Result r = run("hydro " + dir + "/case.yaml --out " + dir + "/out");
  INFO(r.out);
  REQUIRE(r.code == 0);
  std::vector<hsize_t> shape;
  std::vector<double> a10;
  {
    H5File f = open_file_read(dir + "/out/hydro.h5");
    const auto h = read_dataset(f.get(), "/simulation_parameters/water_depth", shape);
    CHECK(h == std::vector<double>{10.0});
    a10 = read_dataset(f.get(), "/body1/hydro_coeffs/added_mass/all", shape);
    // The wave field at the two points: 1 heading x 2 points x 3 frequencies; on the free surface
    // 6 radii from a cylinder of radius 1 the elevation is the unit incident wave plus a little
    // scattered one.
    const auto re = read_dataset(f.get(), "/body1/shipslosh_field/wave/re", shape);
    CHECK(shape == std::vector<hsize_t>{1, 2, 3});
    const auto im = read_dataset(f.get(), "/body1/shipslosh_field/wave/im", shape);
    for (int q = 0; q < 3; ++q)
      CHECK(std::abs(std::hypot(re[q], im[q]) - 1) < 0.2);
    read_dataset(f.get(), "/body1/shipslosh_field/radiation/re", shape);
    CHECK(shape == std::vector<hsize_t>{6, 2, 3});
  }
  // Another depth is another database (not the cached one), and a different answer at K h = 1.
  write_case("1.0");
  const Result again = run("hydro " + dir + "/case.yaml --out " + dir + "/out");
  CHECK(again.code == 0);
  CHECK(again.out.find("is up to date") == std::string::npos);
  H5File f = open_file_read(dir + "/out/hydro.h5");
  const auto a1 = read_dataset(f.get(), "/body1/hydro_coeffs/added_mass/all", shape);
  CHECK(std::abs(a1[(2 * 6 + 2) * 3] / a10[(2 * 6 + 2) * 3] - 1) > 0.05);
  std::system(("rm -rf " + dir).c_str());
}

TEST_CASE("bad hydro cases are clear errors", "[hydro][case]") {
  const std::string dir = "/tmp/shipslosh_hydro_bad_" + std::to_string(getpid());
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  struct Bad {
    std::string text, where, key, what;
  };
  const Bad table[] = {
      {"job: hydro\nbody:\n  mesh: {file: missing_hull.gdf}\nfrequencies: {min: 1, max: 2, count: "
       "2}\n"
       "headings: {min: 0, max: 0, count: 1}\n",
       ":3:", "body.mesh.file", "cannot open the mesh file"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1, divisions: 7}\n"
       "frequencies: {min: 1, max: 2, count: 2}\nheadings: {min: 0, max: 0, count: 1}\n",
       ":3:", "body.mesh.divisions", "must be even"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1}\nenvironment: {depth: 0.8}\n"
       "frequencies: {min: 1, max: 2, count: 2}\nheadings: {min: 0, max: 0, count: 1}\n",
       ":4:", "environment.depth", "must exceed the body's draft"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1}\nenvironment: {depth: 5}\n"
       "frequencies: {min: 1, max: 2, count: 2}\nheadings: {min: 0, max: 0, count: 1}\n"
       "output:\n  field_points:\n    - {x: 3, y: 0, z: -7}\n",
       ":9:", "output.field_points.0.z", "outside the allowed range"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1}\nenvironment: {depth: "
       "shallow}\n"
       "frequencies: {min: 1, max: 2, count: 2}\nheadings: {min: 0, max: 0, count: 1}\n",
       ":4:", "environment.depth", "expected 'infinite' or a positive depth"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1}\nenvironment: {depth: -5}\n"
       "frequencies: {min: 1, max: 2, count: 2}\nheadings: {min: 0, max: 0, count: 1}\n",
       ":4:", "environment.depth", "expected 'infinite' or a positive depth"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1}\nfrequencies: {min: 2, max: "
       "1, count: 2}\n"
       "headings: {min: 0, max: 0, count: 1}\n",
       ":4:", "frequencies.max", "must not be below min"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1}\nfrequencies: {min: 1, max: "
       "2, count: 2}\n"
       "headings: {min: 0, max: 0, count: 1}\nsolver: {linear_solver: cg}\n",
       ":6:", "solver.linear_solver", "not one of"},
      {"job: hydro\nbody:\n  mesh: {generator: hemisphere, radius: 1}\nfrequencies: {min: 1, max: "
       "2, count: 2}\n"
       "headings: {min: 0, max: 0, count: 1}\nsolver: {linear_solver: lu, gmres_tolerance: 1e-8}\n",
       ":6:", "solver.gmres_tolerance", "linear_solver: gmres or auto only"},
  };
  int n = 0;
  for (const auto& b : table) {
    const std::string file = dir + "/bad" + std::to_string(n++) + ".yaml";
    std::ofstream(file) << b.text;
    const Result r = run("hydro " + file + " --out " + dir + "/out");
    INFO(r.out);
    CHECK(r.code == 2);
    CHECK(r.out.find(file + b.where) != std::string::npos);
    CHECK(r.out.find(" " + b.key + ": ") != std::string::npos);
    CHECK(r.out.find(b.what) != std::string::npos);
    CHECK(access((dir + "/out").c_str(), F_OK) != 0);
  }
  std::system(("rm -rf " + dir).c_str());
}
