// The `sweep` job: every point of a sweep case is a `run` (its own frequencies and modes advanced
// as one batch), written to OUT/points/<k>/ with the run layout; then one table of all runs of all
// points, OUT/sweep.h5 (docs/output-format.md). Each hull's database is computed once for all
// points. With resume, finished points whose case is unchanged are kept, an interrupted point
// continues from its checkpoint, and only the rest is computed. Started by mpirun or srun, the
// points to run are dealt out over the processes, and rank 0 writes the table.
#pragma once

#include "host/case/sweep_case.hpp"
#include "host/jobs/run_job.hpp"

#include <array>
#include <exception>
#include <string>
#include <vector>

namespace shipslosh::jobs {

// One run of one point, as the table holds it.
struct SweepRow {
  int point = 0;
  double omega = 0; // [rad/s], 0 unless regular waves
  bool coupled = false;
  bool regular = false;
  std::array<double, 6> amplitude{}; // RAO of G (regular waves) [m/m, rad/m]
  std::array<double, 6> std_dev{};   // of the motions of G [m, rad]
};

struct SweepSummary {
  std::string table_file;
  int points = 0, computed = 0, reused = 0, resumed = 0;
  std::vector<SweepRow> rows;
  double wall_seconds = 0;
};

// The exit code a sweep's failure ends each process with: 2 bad input or a busy folder, 3 a
// failed run, 4 stopped by a signal (docs/output-format.md, "Exit codes and what survives").
int sweep_exit_code(const std::exception_ptr& failure);

// Where each point's hull database lives: OUT/hydro when every point has the same hull, else
// OUT/hydro/<its cache key>, so that each hull is computed once.
std::vector<std::string> sweep_hydro_dirs(const config::SweepCase& c, const std::string& out_dir);

// The directory of point k of n.
std::string sweep_point_dir(const std::string& out_dir, std::size_t k, std::size_t n);

SweepSummary run_sweep_job(const config::SweepCase& c, const JobOptions& options);

} // namespace shipslosh::jobs
