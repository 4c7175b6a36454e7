// The `peaks` job (docs/peak-statistics.md): the statistics of the peaks of a finished run's
// series (by default every pressure probe): peaks over a threshold, declustered; generalised
// Pareto and Weibull fits with bootstrap intervals; the levels exceeded with given probabilities.
// Written to one HDF5 file (docs/output-format.md, "Peak statistics").
#pragma once

#include "host/analysis/peak_statistics.hpp"

#include <string>
#include <vector>

namespace shipslosh::jobs {

struct PeaksOptions {
  std::string result_file;          // a run's results.h5 (tank, run or sweep point)
  std::vector<std::string> series;  // dataset paths, "PATH:COLUMN" for a column; empty: probes
  double threshold = 0;             // in the series' units; used when threshold_quantile < 0
  double threshold_quantile = 0.95; // of the analysed samples, when >= 0
  double separation = 0;            // [s] exceedances closer than it are one peak
  double skip = 0;                  // [s] samples before it (the start-up) are left out
  analysis::PeakFitSettings fit;
  std::string out_file; // default: peaks.h5 beside the result file
};

struct SeriesPeaks {
  std::string series, units;
  double threshold = 0, duration = 0; // duration analysed [s]
  long samples = 0;
  std::vector<analysis::Peak> peaks;
  std::vector<analysis::PeakFit> fits; // generalised Pareto, Weibull
};

struct PeaksSummary {
  std::string out_file;
  std::vector<SeriesPeaks> series;
};

PeaksSummary run_peaks_job(const PeaksOptions& options);

} // namespace shipslosh::jobs
