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

std::string batch_case_text(const std::vector<const config::RunCase*>& cases) {
  if (cases.size() == 1)
    return cases.front()->yaml;
  std::string text;
  for (const auto* c : cases)
    text += "---\n" + c->yaml + "\n";
  return text;
}

CoupledRunSummary run_coupled_job(const config::RunCase& c, const JobOptions& options) {
  return run_coupled_batch({BatchPoint{&c, options.out_dir, options.hydro_dir, -1}}, options)
      .front();
}

namespace {

// What each point of a batch has of its own: its database, its result file and its output.
struct PointJob {
  std::string result_file;
  ship::HydroDatabase database;
  std::string database_file;
  std::unique_ptr<io::ResultFile> file;
  std::unique_ptr<coupling::RunOutput> output;
  long sample_every = 1;
  CoupledRunSummary summary;
};

// A point's hull database: computed once, cached (keyed by mesh and frequencies).
void load_database(const BatchPoint& point, bool progress, PointJob& job) {
  const config::RunCase& c = *point.run_case;
  const auto hydro_start = Clock::now();
  const std::string hydro_dir =
      point.hydro_dir.empty() ? point.out_dir + "/hydro" : point.hydro_dir;
  const HydroRunSummary hydro_run = run_hydro_job(c.ship.hydro, hydro_dir, progress);
  job.database = ship::read_hydro_database(hydro_run.result_file);
  job.database.mirror_y = config::hull_mirror_symmetric(c.ship.hydro);
  job.database_file = hydro_run.result_file;
  job.summary.hydro_seconds = seconds_since(hydro_start);
  if (progress)
    std::fprintf(stderr, "hydro database %s (%s)\n", hydro_run.result_file.c_str(),
                 hydro_run.cached ? "cached" : "computed");
}

// Each point's result file (new, or cut to the checkpoint's rows) and its output. The probes on
// their own clock (output.probe_interval, the same for every member) have rows of their own.
void open_outputs(const coupling::CoupledSimulation& sim,
                  const std::vector<const config::RunCase*>& cases,
                  const checkpoint::File* resume_from, std::vector<PointJob>& jobs) {
  const std::size_t np = jobs.size();
  const bool probe_clock = cases.front()->probe_parts > 1;
  std::vector<double> resume_rows(np, 0), resume_probe_rows(np, 0);
  if (resume_from) {
    const checkpoint::Reader job = resume_from->root().at("job");
    job.into("rows", resume_rows.data(), np);
    if (probe_clock)
      job.into("probe_rows", resume_probe_rows.data(), np);
  }
  for (std::size_t m = 0; m < np; ++m) {
    PointJob& pj = jobs[m];
    const config::RunCase& c = *cases[m];
    std::vector<long> keep_rows{std::lround(resume_rows[m])};
    if (probe_clock)
      keep_rows.push_back(std::lround(resume_probe_rows[m]));
    pj.file = resume_from ? io::ResultFile::resume(pj.result_file, keep_rows)
                          : std::make_unique<io::ResultFile>(pj.result_file);
    pj.output = std::make_unique<coupling::RunOutput>(sim, int(m), *pj.file, resume_from != nullptr,
                                                      pj.database_file);
    pj.sample_every = std::max(1L, std::lround(c.interval / c.dt));
  }
}

// Each point's tables and committed file, with the batch's timings.
std::vector<CoupledRunSummary> finish_points(const coupling::CoupledSimulation& sim,
                                             std::vector<PointJob>& jobs,
                                             const std::string& checkpoint_path,
                                             Clock::time_point job_start) {
  for (std::size_t m = 0; m < jobs.size(); ++m) {
    PointJob& pj = jobs[m];
    CoupledRunSummary& summary = pj.summary;
    const ship::ShipModel& model = sim.ship_model(int(m));
    summary.result_file = pj.result_file;
    summary.roll_natural_frequency = model.roll_natural_frequency();
    summary.roll_damping_coefficient = model.roll_damping_coefficient();
    summary.radiation_order = model.radiation_order();
    summary.radiation_fit_error = model.radiation_fit_error();
    summary.runs = sim.results(int(m));
    pj.output->write_tables(summary.runs);
    pj.file->commit();
    summary.io_seconds = pj.output->io_seconds();
  }
  // The checkpoint goes once every point's results are in place: a kill between two commits
  // leaves it, and the points not yet committed resumed.
  std::filesystem::remove(checkpoint_path);
  std::vector<CoupledRunSummary> summaries;
  summaries.reserve(jobs.size());
  for (auto& pj : jobs) {
    CoupledRunSummary& summary = pj.summary;
    summary.tank_seconds = sim.times().tank_seconds;
    summary.ship_seconds = sim.times().ship_seconds;
    summary.tank_launches = sim.times().tank_launches;
    summary.tank_substeps = sim.times().tank_substeps;
    summary.wall_seconds = seconds_since(job_start);
    summaries.push_back(std::move(summary));
  }
  return summaries;
}

} // namespace

std::vector<CoupledRunSummary> run_coupled_batch(const std::vector<BatchPoint>& points,
                                                 const JobOptions& options) {
  const auto job_start = Clock::now();
  const std::size_t np = points.size();
  std::vector<const config::RunCase*> cases;
  cases.reserve(np);
  for (const auto& p : points)
    cases.push_back(p.run_case);
  const std::string case_text = batch_case_text(cases);
  std::vector<PointJob> jobs(np);
  for (std::size_t m = 0; m < np; ++m)
    jobs[m].result_file = points[m].out_dir + "/results.h5";
  const std::string checkpoint_path = points.front().out_dir + "/checkpoint.h5";
  std::optional<checkpoint::File> resume_from;
  if (options.resume) {
    // Everything about resuming is checked before any file is touched.
    checkpoint::require_checkpoint(checkpoint_path, jobs.front().result_file);
    resume_from.emplace(checkpoint_path);
    for (std::size_t m = 0; m < np; ++m)
      checkpoint::require_resumable(checkpoint_path, jobs[m].result_file, resume_from->case_yaml(),
                                    case_text);
  }
  for (std::size_t m = 0; m < np; ++m) {
    std::filesystem::create_directories(points[m].out_dir);
    io::write_text_file(points[m].out_dir + "/case.effective.yaml", cases[m]->yaml + "\n");
    // A batch started afresh: a checkpoint left in a point's folder by an earlier batch would
    // resume it from results this run overwrites.
    if (!options.resume)
      std::filesystem::remove(points[m].out_dir + "/checkpoint.h5");
  }

  std::vector<coupling::BatchMember> members;
  for (std::size_t m = 0; m < np; ++m) {
    load_database(points[m], options.progress, jobs[m]);
    members.push_back({cases[m], &jobs[m].database});
  }
  coupling::CoupledSimulation sim(members);
  const bool probe_clock = cases.front()->probe_parts > 1;
  open_outputs(sim, cases, resume_from ? &*resume_from : nullptr, jobs);

  const config::RunCase& shared = *cases.front();
  const long nsteps = shared.steps;
  double checkpoint_interval = 0; // the shortest any member asks for
  for (const auto* c : cases)
    if (c->checkpoint_interval > 0)
      checkpoint_interval = checkpoint_interval > 0
                                ? std::min(checkpoint_interval, c->checkpoint_interval)
                                : c->checkpoint_interval;
  long first_step = 0;
  if (resume_from) {
    const checkpoint::Reader root = resume_from->root();
    first_step = root.at("job").integer("next_step");
    sim.restore(root.at("simulation"));
    for (std::size_t m = 0; m < np; ++m)
      jobs[m].output->restore(np == 1 ? root.at("output")
                                      : root.at("outputs").at(std::to_string(m)));
    if (options.progress)
      std::fprintf(stderr, "resuming at t = %g s (step %ld of %ld)\n", first_step * shared.dt,
                   first_step, nsteps);
  } else {
    for (auto& pj : jobs) {
      pj.output->record(0);
      pj.output->record_probes(0);
    }
  }
  resume_from.reset();

  // A checkpoint holds the simulation, where each output stands and where the loop stands; each
  // result file's rows up to it are kept on resuming.
  auto save_checkpoint = [&](long next_step) {
    std::vector<double> rows, probe_rows, point_index;
    for (std::size_t m = 0; m < np; ++m) {
      jobs[m].file->flush();
      rows.push_back(double(jobs[m].file->rows_on_disk()));
      if (probe_clock)
        probe_rows.push_back(double(jobs[m].file->rows_on_disk(1)));
      point_index.push_back(double(points[m].point));
    }
    checkpoint::write_file(checkpoint_path, case_text, [&](const checkpoint::Writer& out) {
      out.at("job").put("next_step", double(next_step));
      out.at("job").put("rows", rows);
      if (probe_clock)
        out.at("job").put("probe_rows", probe_rows);
      out.at("job").put("points", point_index);
      sim.save(out.at("simulation"));
      for (std::size_t m = 0; m < np; ++m)
        jobs[m].output->save(np == 1 ? out.at("output") : out.at("outputs").at(std::to_string(m)));
    });
  };
  const long crash_after = io::crash_after_samples_for_tests();
  auto last_checkpoint = Clock::now();
  const int nruns = int(sim.runs().size());
  std::string bar_label = "run";
  if (np > 1)
    bar_label = "batch (" + std::to_string(np) + " points, " + std::to_string(nruns) + " ships)";
  else if (nruns > 1)
    bar_label = "run (" + std::to_string(nruns) + " ships)";
  io::Progress bar(bar_label, shared.end_time);
  const coupling::CoupledSimulation::ProbeSampler sample_probes = [&](double t) {
    for (auto& pj : jobs)
      pj.output->record_probes(t);
  };
  for (long n = first_step; n < nsteps; ++n) {
    sim.step(n, probe_clock ? sample_probes : coupling::CoupledSimulation::ProbeSampler{});
    const double t1 = (n + 1) * shared.dt;
    bool recorded = false;
    for (std::size_t m = 0; m < np; ++m)
      if ((n + 1) % jobs[m].sample_every == 0) {
        jobs[m].output->record(t1);
        recorded = true;
      }
    if (recorded) {
      if (crash_after >= 0 && (n + 1) / jobs.front().sample_every >= crash_after)
        std::_Exit(9);
      const int stop_signal = io::stop_requested();
      const bool checkpoint_due =
          checkpoint_interval > 0 && seconds_since(last_checkpoint) >= checkpoint_interval;
      if (n + 1 < nsteps && (checkpoint_due || stop_signal != 0)) {
        save_checkpoint(n + 1);
        last_checkpoint = Clock::now();
        if (stop_signal != 0) {
          std::ostringstream what;
          what << "stopped by " << io::signal_name(stop_signal) << " at t = " << t1 << " s (step "
               << n + 1 << " of " << nsteps << "): " << checkpoint_path << " and "
               << (np == 1 ? jobs.front().file->partial_path() : "the points' results.h5.partial")
               << " hold the run";
          throw io::RunInterrupted(stop_signal, what.str());
        }
      }
    }
    if (options.progress)
      bar.update(t1, n + 1);
  }
  if (options.progress)
    bar.finish(shared.end_time, nsteps);

  return finish_points(sim, jobs, checkpoint_path, job_start);
}

} // namespace shipslosh::jobs
