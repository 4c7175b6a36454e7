// `shipslosh peaks` end to end: a result file holding a record of pulses whose heights were drawn
// from a known generalised Pareto distribution is analysed as a run's would be.
#include "host/io/hdf5.hpp"
#include "host/io/recorder.hpp"

#include "cli_runner.hpp"

#include <catch2/catch_test_macros.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

namespace fs = std::filesystem;
using namespace shipslosh;

TEST_CASE("the peaks command recovers the distribution a record's peaks were drawn from",
          "[cli][peaks]") {
  const fs::path dir = fs::temp_directory_path() / ("shipslosh_peaks_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string results = (dir / "results.h5").string();
  // One pulse a second, 0.05 s to each side of its apex, on a swell below the threshold; the
  // excesses over 2000 Pa are generalised Pareto with shape 0.2 and scale 500 Pa.
  const int pulses = 400;
  const double threshold = 2000, shape = 0.2, scale = 500;
  std::mt19937_64 random(7);
  std::vector<double> heights;
  for (int p = 0; p < pulses; ++p) {
    const double u = (double(random() >> 11) + 1) * 0x1p-53;
    heights.push_back(threshold + scale / shape * std::expm1(-shape * std::log(u)));
  }
  {
    io::ResultFile file(results);
    const int time = file.add_series("/time", 1, "s");
    const int wall = file.add_series("/tanks/tank/probes/wall", 1, "Pa");
    const int level = file.add_series("/tanks/tank/probes/level", 1, "m");
    for (int i = 0; i < pulses * 100; ++i) {
      const double t = 0.01 * i, from_apex = std::abs(t - (std::floor(t) + 0.5));
      const double swell = 1000 + 200 * std::sin(0.3 * t);
      const double pulse = heights[std::size_t(t)] * (1 - from_apex / 0.06);
      file.append(time, t);
      file.append(wall, std::max(swell, pulse));
      file.append(level, 1e4); // a wave probe, far above: not a pressure, not analysed
      file.end_row();
    }
    file.commit();
  }
  const auto r = testing::run_cli("peaks " + results + " --threshold 2000 --resamples 200");
  INFO(r.out);
  REQUIRE(r.code == 0);
  io::H5File file = io::open_file_read((dir / "peaks.h5").string());
  CHECK_FALSE(io::exists(file.get(), "/series/1"));
  std::vector<hsize_t> shape_of;
  const auto found = io::read_dataset(file.get(), "/series/0/peak_value", shape_of);
  REQUIRE(found.size() == std::size_t(pulses));
  for (int p = 0; p < pulses; ++p)
    CHECK(std::abs(found[std::size_t(p)] - heights[std::size_t(p)]) < 1e-9 * heights[0]);
  const auto parameters =
      io::read_dataset(file.get(), "/series/0/generalized_pareto/parameters", shape_of);
  // Within 4 asymptotic standard errors of the MLE (Smith 1985): (1 + shape) / sqrt(n) for the
  // shape, sqrt(2 (1 + shape) / n) relative for the scale.
  CHECK(std::abs(parameters[0] - shape) < 4 * (1 + shape) / std::sqrt(pulses));
  CHECK(std::abs(parameters[3] / scale - 1) < 4 * std::sqrt(2 * (1 + shape) / pulses));
  CHECK((parameters[1] < parameters[0] && parameters[0] < parameters[2]));
  const auto levels = io::read_dataset(file.get(), "/series/0/generalized_pareto/levels", shape_of);
  REQUIRE(shape_of == std::vector<hsize_t>{4, 4});
  // The true 1 % level lies inside the fit's interval.
  const double true_level = threshold + scale / shape * (std::pow(0.01, -shape) - 1);
  CHECK(levels[4] == 0.01);
  CHECK((levels[6] < true_level && true_level < levels[7]));

  // Bad input: a named series that is not there; nothing is written.
  fs::remove(dir / "peaks.h5");
  const auto missing = testing::run_cli("peaks " + results + " --series /tanks/tank/probes/roof");
  CHECK(missing.code == 2);
  CHECK(missing.out.find(results + ": /tanks/tank/probes/roof: no such series") !=
        std::string::npos);
  const auto high = testing::run_cli("peaks " + results + " --threshold 1e9");
  CHECK(high.code == 2);
  CHECK(high.out.find("only 0 peaks over the threshold") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "peaks.h5"));
  fs::remove_all(dir);
}
