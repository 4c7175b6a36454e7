// The result file: what is written reads back (from C++ and from h5py), units are attached,
// the final name appears only on commit, and an abandoned run leaves a readable partial file.
#include "host/io/hdf5.hpp"
#include "host/io/recorder.hpp"
#include "host/io/run_info.hpp"
#include "host/io/xdmf.hpp"
#include "paths.hpp"

#include <catch2/catch_test_macros.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace shipslosh::io;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("shipslosh_io_" + std::to_string(getpid()));
  fs::create_directories(p);
  return p / name;
}
} // namespace

TEST_CASE("time series round-trip through the HDF5 result file", "[io][hdf5]") {
  const fs::path path = scratch("roundtrip.h5");
  fs::remove(path);
  const int rows = 1000; // several flushes of 64 rows
  {
    ResultFile file(path.string(), 64, 1e9);
    shipslosh::io::write_run_attributes(file.id(), "tank", "tank: {length: 1}\n", "case.yaml");
    const int t = file.add_series("/time", 1, "s");
    const int f = file.add_series("/tanks/a/force", 3, "N");
    for (int n = 0; n < rows; ++n) {
      const double row[3] = {double(n), -2.0 * n, 0.5 + n};
      file.append(t, 0.01 * n);
      file.append(f, row);
      file.end_row();
      if (n == 500) {
        CHECK(fs::exists(file.partial_path()));
        CHECK_FALSE(fs::exists(path));
      }
    }
    const double field[6] = {1, 2, 3, 4, 5, 6};
    write_dataset(file.id(), "/tanks/a/snapshots/0/fraction", {1, 2, 3}, field, "1");
    file.commit();
  }
  REQUIRE(fs::exists(path));
  CHECK_FALSE(fs::exists(path.string() + ".partial"));

  H5File file = open_file_read(path.string());
  std::vector<hsize_t> shape;
  const auto time = read_dataset(file.get(), "/time", shape);
  REQUIRE(shape == std::vector<hsize_t>{rows});
  CHECK(time[999] == 0.01 * 999);
  const auto force = read_dataset(file.get(), "/tanks/a/force", shape);
  REQUIRE(shape == std::vector<hsize_t>{rows, 3});
  CHECK(force[3 * 700 + 1] == -1400.0);
  H5Dataset ds(H5Dopen2(file.get(), "/tanks/a/force", H5P_DEFAULT), "open");
  CHECK(read_string_attribute(ds.get(), "units") == "N");
  H5Group root = require_group(file.get(), "/");
  CHECK(read_string_attribute(root.get(), "case") == "tank: {length: 1}\n");
  CHECK(read_string_attribute(root.get(), "kokkos_version") == shipslosh::io::kokkos_version());
  CHECK_FALSE(read_string_attribute(root.get(), "backend").empty());
  file.reset();

  // The same file read by h5py, as a user's script would.
  const std::string cmd = "/usr/bin/python3 " + std::string(SHIPSLOSH_SOURCE_DIR) +
                          "/tests/host/io/read_roundtrip.py " + path.string();
  CHECK(std::system(cmd.c_str()) == 0);
  fs::remove(path);
}

TEST_CASE("an abandoned run leaves a readable partial file and no final file", "[io][hdf5]") {
  const fs::path path = scratch("abandoned.h5");
  fs::remove(path);
  fs::remove(path.string() + ".partial");
  {
    ResultFile file(path.string(), 16, 1e9);
    const int t = file.add_series("/time", 1, "s");
    for (int n = 0; n < 40; ++n) {
      file.append(t, double(n));
      file.end_row();
    }
    // No commit: the run "failed" here.
  }
  CHECK_FALSE(fs::exists(path));
  REQUIRE(fs::exists(path.string() + ".partial"));
  H5File file = open_file_read(path.string() + ".partial");
  std::vector<hsize_t> shape;
  const auto time = read_dataset(file.get(), "/time", shape);
  CHECK(shape[0] == 40);
  CHECK(time[39] == 39.0);
  fs::remove(path.string() + ".partial");
}

TEST_CASE("a file in a folder that is gone is refused with the system's reason", "[io][hdf5]") {
  const fs::path folder = scratch("gone");
  fs::create_directories(folder);
  const std::string path = (folder / "state.h5").string();
  { H5File created = create_file(path); }
  fs::remove_all(folder);
  // HDF5's own reason depends on the moment the folder went (an open racing the removal reads
  // "can't retrieve stat info"); every open and create names the folder's reason.
  prepare_library();
  for (const auto& open : {open_file_read, open_file_write, create_file}) {
    try {
      open(path);
      FAIL("opened a file in a removed folder");
    } catch (const Hdf5Error& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find("'" + path + "'") != std::string::npos);
      CHECK(std::string(e.what()).find("No such file or directory") != std::string::npos);
    }
  }
}

TEST_CASE("the XDMF file names every snapshot and field", "[io][xdmf]") {
  const fs::path path = scratch("snap.xdmf");
  SnapshotGrid g;
  g.tank = "t1";
  g.cells = {1, 4, 3};
  g.spacing = {0.1, 0.25, 0.2};
  g.times = {0, 0.5};
  g.fields = {"fraction", "pressure"};
  write_xdmf(path.string(), "results.h5", g);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("results.h5:/tanks/t1/snapshots/1/pressure") != std::string::npos);
  CHECK(text.find("Dimensions=\"2 5 4\"") != std::string::npos);
  fs::remove(path);
}
