// The `run` job: the hull's database (computed or cached), the coupled simulation
// (host/coupling/coupled_simulation.hpp) stepped to the end with its output, checkpoints and
// stops, and the table of amplitudes and statistics of every run.
#pragma once

#include "host/case/run_case.hpp"
#include "host/coupling/coupled_simulation.hpp"
#include "host/jobs/tank_job.hpp"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace shipslosh::jobs {

using RunResult = coupling::RunResult;

struct CoupledRunSummary {
  std::string result_file;
  std::vector<RunResult> runs;
  double roll_natural_frequency = 0;   // frozen ship [rad/s]
  double roll_damping_coefficient = 0; // B44 [N m s]
  int radiation_order = 0;             // total order of the state-space memory (0: convolution)
  double radiation_fit_error = 0;      // its worst relative error over the pairs
  double wall_seconds = 0, tank_seconds = 0, ship_seconds = 0, io_seconds = 0, hydro_seconds = 0;
  long tank_launches = 0; // the tank groups' sub-step launches
  long tank_substeps = 0; // the sub-steps of all tanks together (each takes its own)
};

CoupledRunSummary run_coupled_job(const config::RunCase& c, const JobOptions& options);

} // namespace shipslosh::jobs
