// The `sweep` job's case: a `run` case and the parameters to vary in it, as a grid (every
// combination) or zipped (the i-th values together). Every point is validated as a run case of
// its own before anything is computed. Keys, units and ranges: docs/case-format.md.
#pragma once

#include "host/case/run_case.hpp"

#include <string>
#include <vector>

namespace shipslosh::config {

struct SweepParameter {
  std::string key;                 // a key path of the run case, e.g. tanks.0.filling
  std::vector<std::string> values; // each as YAML text
  std::vector<std::string> where;  // file:line:column of each value
};

struct SweepPoint {
  std::vector<std::string> values; // one per parameter
  RunCase run;
};

struct SweepCase {
  std::string source, title;
  std::string base_file; // resolved path of the run case
  bool zip = false;      // false: grid
  std::vector<SweepParameter> parameters;
  std::vector<SweepPoint> points; // grid: the first parameter varies slowest
  std::string yaml;               // the effective sweep case
};

SweepCase load_sweep_case(const std::string& path, const std::vector<std::string>& overrides = {});

} // namespace shipslosh::config
