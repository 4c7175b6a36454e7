// The `tank` job: one tank under prescribed motion, time series and snapshots to HDF5.
#pragma once

#include "host/case/tank_case.hpp"
#include "host/io/recorder.hpp"
#include "kernels/slosh/api.hpp"

#include <string>

namespace shipslosh::jobs {

struct JobOptions {
  std::string out_dir = "out";
  bool progress = true;
  bool resume = false;   // continue from DIR/checkpoint.h5 and DIR/results.h5.partial
  std::string hydro_dir; // `run`: where the hull's database is cached (default DIR/hydro)
};

struct TankRunSummary {
  std::string result_file;
  long steps = 0;
  long pressure_iterations = 0;
  long samples = 0;
  int snapshots = 0;
  double wall_seconds = 0;
  double cell_updates_per_second = 0;   // liquid+gas cells x steps / wall time of the steps
  double volume_drift = 0;              // max |V - V0| / V0 over the run
};

TankRunSummary run_tank_job(const config::TankCase& c, const JobOptions& options);

// Resuming (`--resume`), checked before any file is touched: the checkpoint must exist (first
// call), then belong to the same case and have its partial results beside it (second call).
// Both throw config::InputError naming the file.
void require_checkpoint(const std::string& checkpoint_path, const std::string& result_file);
void require_resumable(const std::string& checkpoint_path, const std::string& result_file,
                       const std::string& checkpoint_case, const std::string& case_yaml);

// Snapshot `index` of tank b of the solver's batch under `base` (e.g. "/tanks/<name>"): its volume
// fraction and pressure over the interior cells as (nx, ny, nz) arrays, and the time.
void write_snapshot(io::ResultFile& file, const slosh::TankBatch& solver, int b, const std::string& base,
                    int index, double time);

// The faces a tank's members close (and their openings re-open), for tank `tank_index` of a batch.
std::vector<slosh::FacePatch> member_patches(const config::TankSpec& t, int tank_index);

}  // namespace shipslosh::jobs
