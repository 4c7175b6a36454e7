// The `hydro` job: hydrostatics, added mass, damping, excitation, the radiation impulse response
// and RAOs of one floating body, written in the WEC-Sim BEMIO HDF5 layout (docs/output-format.md).
#pragma once

#include "host/case/hydro_case.hpp"

#include <string>

namespace shipslosh::jobs {

struct HydroRunSummary {
  std::string result_file;
  bool cached = false; // an up-to-date database was found and kept
  int frequencies = 0;
  double seconds_per_frequency = 0;
};

// FNV-1a over the mesh coordinates and the problem's parameters: the database's cache key (hex).
std::string hydro_cache_key(const config::HydroCase& c);

HydroRunSummary run_hydro_job(const config::HydroCase& c, const std::string& out_dir,
                              bool progress);

} // namespace shipslosh::jobs
