#include "host/jobs/run_job.hpp"

#include "host/checkpoint/checkpoint.hpp"
#include "host/coupling/run_output.hpp"
#include "host/io/files.hpp"
#include "host/io/progress.hpp"
#include "host/io/recorder.hpp"
#include "host/io/stop_signal.hpp"
#include "host/jobs/hydro_job.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

namespace shipslosh::jobs {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace

CoupledRunSummary run_coupled_job(const config::RunCase& c, const JobOptions& options) {
  const auto job_start = Clock::now();
  CoupledRunSummary summary;
  summary.result_file = options.out_dir + "/results.h5";
  const std::string checkpoint_path = options.out_dir + "/checkpoint.h5";
  std::optional<checkpoint::File> resume_from;
  if (options.resume) {
    // Everything about resuming is checked before any file is touched.
    checkpoint::require_checkpoint(checkpoint_path, summary.result_file);
    resume_from.emplace(checkpoint_path);
    checkpoint::require_resumable(checkpoint_path, summary.result_file, resume_from->case_yaml(),
                                  c.yaml);
  }
  std::filesystem::create_directories(options.out_dir);
  io::write_text_file(options.out_dir + "/case.effective.yaml", c.yaml + "\n");

  // The hull's database: computed once, cached beside the results (keyed by mesh and frequencies).
  const auto hydro_start = Clock::now();
  const HydroRunSummary hydro_run = run_hydro_job(
      c.ship.hydro, options.hydro_dir.empty() ? options.out_dir + "/hydro" : options.hydro_dir,
      options.progress);
  ship::HydroDatabase db = ship::read_hydro_database(hydro_run.result_file);
  db.mirror_y = config::hull_mirror_symmetric(c.ship.hydro);
  summary.hydro_seconds = seconds_since(hydro_start);
  if (options.progress)
    std::fprintf(stderr, "hydro database %s (%s)\n", hydro_run.result_file.c_str(),
                 hydro_run.cached ? "cached" : "computed");

  coupling::CoupledSimulation sim(c, db);
  const ship::ShipModel& model = sim.ship_model();
  summary.roll_natural_frequency = model.roll_natural_frequency();
  summary.roll_damping_coefficient = model.roll_damping_coefficient();
  summary.radiation_order = model.radiation_order();
  summary.radiation_fit_error = model.radiation_fit_error();

  const long resume_rows = resume_from ? resume_from->root().at("job").integer("rows") : 0;
  std::unique_ptr<io::ResultFile> result_file =
      options.resume ? io::ResultFile::resume(summary.result_file, resume_rows)
                     : std::make_unique<io::ResultFile>(summary.result_file);
  io::ResultFile& file = *result_file;
  coupling::RunOutput output(c, sim, file, options.resume, hydro_run.result_file);

  const long nsteps = c.steps;
  const long sample_every = std::max(1L, std::lround(c.interval / c.dt));
  long first_step = 0;
  if (resume_from) {
    const checkpoint::Reader root = resume_from->root();
    first_step = root.at("job").integer("next_step");
    sim.restore(root.at("simulation"));
    output.restore(root.at("output"));
    if (options.progress)
      std::fprintf(stderr, "resuming at t = %g s (step %ld of %ld)\n", first_step * c.dt,
                   first_step, nsteps);
  } else {
    output.record(0);
  }
  resume_from.reset();

  // A checkpoint holds the simulation, where the output stands and where the loop stands; the
  // result file's rows up to it are kept on resuming.
  auto save_checkpoint = [&](long next_step) {
    file.flush();
    checkpoint::write_file(checkpoint_path, c.yaml, [&](const checkpoint::Writer& out) {
      out.at("job").put("next_step", double(next_step));
      out.at("job").put("rows", double(file.rows_on_disk()));
      sim.save(out.at("simulation"));
      output.save(out.at("output"));
    });
  };
  const long crash_after = io::crash_after_samples_for_tests();
  auto last_checkpoint = Clock::now();
  const int nruns = int(sim.runs().size());
  io::Progress bar(nruns > 1 ? "run (" + std::to_string(nruns) + " ships)" : "run", c.end_time);
  for (long n = first_step; n < nsteps; ++n) {
    sim.step(n);
    const double t1 = (n + 1) * c.dt;
    if ((n + 1) % sample_every == 0) {
      output.record(t1);
      if (crash_after >= 0 && (n + 1) / sample_every >= crash_after)
        std::_Exit(9);
      const int stop_signal = io::stop_requested();
      const bool checkpoint_due =
          c.checkpoint_interval > 0 && seconds_since(last_checkpoint) >= c.checkpoint_interval;
      if (n + 1 < nsteps && (checkpoint_due || stop_signal != 0)) {
        save_checkpoint(n + 1);
        last_checkpoint = Clock::now();
        if (stop_signal != 0) {
          std::ostringstream what;
          what << "stopped by " << io::signal_name(stop_signal) << " at t = " << t1 << " s (step "
               << n + 1 << " of " << nsteps << "): " << checkpoint_path << " and "
               << file.partial_path() << " hold the run";
          throw io::RunInterrupted(stop_signal, what.str());
        }
      }
    }
    if (options.progress)
      bar.update(t1, n + 1);
  }
  if (options.progress)
    bar.finish(c.end_time, nsteps);

  summary.runs = sim.results();
  output.write_tables(summary.runs);
  file.commit();
  std::filesystem::remove(checkpoint_path);
  summary.tank_seconds = sim.times().tank_seconds;
  summary.ship_seconds = sim.times().ship_seconds;
  summary.tank_launches = sim.times().tank_launches;
  summary.tank_substeps = sim.times().tank_substeps;
  summary.io_seconds = output.io_seconds();
  summary.wall_seconds = seconds_since(job_start);
  return summary;
}

} // namespace shipslosh::jobs
