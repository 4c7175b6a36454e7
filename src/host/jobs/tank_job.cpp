#include "host/jobs/tank_job.hpp"

#include "host/checkpoint/checkpoint.hpp"
#include "host/io/files.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/progress.hpp"
#include "host/io/recorder.hpp"
#include "host/io/stop_signal.hpp"
#include "host/io/xdmf.hpp"
#include "host/tank/motion.hpp"
#include "host/tank/setup.hpp"
#include "host/tank/snapshots.hpp"
#include "host/io/run_info.hpp"
#include "kernels/common/runtime.hpp"
#include "kernels/slosh/api.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace shipslosh::jobs {

namespace {

// Where the job loop stands besides the solver state.
struct LoopState {
  long next_sample = 0;  // the loop continues with this sample interval
  long rows = 0;         // rows of every time series that belong to the checkpoint
  std::vector<double> snapshot_times;
  double next_snapshot = 0, volume0 = 0, volume_drift = 0;
};

void save(const checkpoint::Writer& out, const LoopState& s) {
  out.put("next_sample", double(s.next_sample));
  out.put("rows", double(s.rows));
  out.put("snapshot_times", s.snapshot_times);
  out.put("next_snapshot", s.next_snapshot);
  out.put("volume0", s.volume0);
  out.put("volume_drift", s.volume_drift);
}

void load(const checkpoint::Reader& in, LoopState& s) {
  s.next_sample = in.integer("next_sample");
  s.rows = in.integer("rows");
  s.snapshot_times = in.list("snapshot_times");
  s.next_snapshot = in.scalar("next_snapshot");
  s.volume0 = in.scalar("volume0");
  s.volume_drift = in.scalar("volume_drift");
}

}  // namespace

TankRunSummary run_tank_job(const config::TankCase& c, const JobOptions& options) {
  const auto& t = c.tank;
  const std::string case_yaml = to_yaml(c);
  const std::string checkpoint_path = options.out_dir + "/checkpoint.h5";
  TankRunSummary summary;
  summary.result_file = options.out_dir + "/results.h5";
  LoopState resume_from;
  slosh::SloshState resume_state;
  if (options.resume) {
    // Everything about resuming is checked before any file is touched.
    checkpoint::require_checkpoint(checkpoint_path, summary.result_file);
    const checkpoint::File file(checkpoint_path);
    checkpoint::require_resumable(checkpoint_path, summary.result_file, file.case_yaml(), case_yaml);
    load(file.root().at("job"), resume_from);
    checkpoint::load(file.root().at("state"), resume_state);
  }
  std::filesystem::create_directories(options.out_dir);
  io::write_text_file(options.out_dir + "/case.effective.yaml", case_yaml + "\n");

  const tank::PrescribedMotion motion(c.motion);
  auto kinematics_at = [&](double time, std::vector<slosh::TankKinematics>& out) {
    out.assign(1, tank::tank_kinematics(motion.at(time), c.motion.center, t.position, c.fluid.gravity));
  };
  std::vector<slosh::TankKinematics> kin0;
  kinematics_at(0, kin0);
  const double still_level = t.filling * t.height;
  const std::unique_ptr<slosh::TankBatch> batch = tank::make_tank_batch({&t}, c.fluid, c.solver, kin0);
  slosh::TankBatch& solver = *batch;
  const slosh::GridShape& shape = solver.shape();
  if (options.resume) solver.restore_state(resume_state);

  std::unique_ptr<io::ResultFile> result =
      options.resume ? io::ResultFile::resume(summary.result_file, resume_from.rows)
                     : std::make_unique<io::ResultFile>(summary.result_file);
  io::ResultFile& file = *result;
  const std::string base = "/tanks/" + t.name;
  if (!options.resume) {
    io::write_run_attributes(file.id(), "tank", case_yaml, c.source);
    io::H5Group g = io::require_group(file.id(), base);
    io::write_string_attribute(g.get(), "frame", "tank axes (parallel to ship axes), origin at the centre of the tank bottom");
    io::write_real_attribute(g.get(), "still_level", still_level);
    io::write_real_attribute(g.get(), "density", c.fluid.density);
  } else {
    // Snapshots written after the checkpoint are computed again.
    tank::remove_snapshots_from(file, base, long(resume_from.snapshot_times.size()));
  }
  const int s_time = file.add_series("/time", 1, "s");
  const int s_motion = file.add_series(base + "/motion", 6, "m, m, m, rad, rad, rad");
  const int s_force = file.add_series(base + "/force", 3, "N");
  const int s_moment = file.add_series(base + "/moment", 3, "N m");
  const int s_volume = file.add_series(base + "/volume", 1, "m^3");
  const int s_centroid = file.add_series(base + "/centroid", 3, "m");
  const int s_dt = file.add_series(base + "/solver/dt", 1, "s");
  const int s_sub = file.add_series(base + "/solver/substeps", 1, "1");
  const int s_iter = file.add_series(base + "/solver/pressure_iterations", 1, "1");
  std::vector<int> s_wave, s_pressure;
  for (const auto& p : t.wave_probes) s_wave.push_back(file.add_series(base + "/probes/" + p.name, 1, "m"));
  for (const auto& p : t.pressure_probes)
    s_pressure.push_back(file.add_series(base + "/probes/" + p.name, 1, "Pa"));

  std::vector<double> wave, press;
  double volume0 = options.resume ? resume_from.volume0 : -1;
  if (options.resume) {
    summary.volume_drift = resume_from.volume_drift;
    summary.samples = resume_from.rows;
  }
  auto record = [&](double time) {
    const auto loads = solver.loads()[0];
    const tank::MotionSample m = motion.at(time);
    solver.read_probes(wave, press);
    if (volume0 < 0) volume0 = loads.volume;
    summary.volume_drift = std::max(summary.volume_drift, std::abs(loads.volume - volume0) / volume0);
    file.append(s_time, time);
    file.append(s_motion, m.position.data());
    file.append(s_force, loads.force.data());
    file.append(s_moment, loads.moment.data());
    file.append(s_volume, loads.volume);
    file.append(s_centroid, loads.centroid.data());
    file.append(s_dt, solver.last_step().dt);
    file.append(s_sub, double(solver.last_substeps()));
    file.append(s_iter, double(solver.last_step().pressure_iterations));
    for (std::size_t n = 0; n < s_wave.size(); ++n) file.append(s_wave[n], wave[n] - still_level);
    for (std::size_t n = 0; n < s_pressure.size(); ++n) file.append(s_pressure[n], press[n]);
    file.end_row();
    ++summary.samples;
    io::count_sample_for_tests();
  };

  io::SnapshotGrid snaps;
  snaps.tank = t.name;
  snaps.cells = t.cells;
  snaps.origin = {-0.5 * t.length, -0.5 * t.breadth, 0};
  snaps.spacing = {shape.dx(), shape.dy(), shape.dz()};
  snaps.fields = {"fraction", "pressure"};
  auto snapshot = [&](double time) {
    tank::write_snapshot(file, solver, 0, base, int(snaps.times.size()), time);
    snaps.times.push_back(time);
  };

  const long nsamples = c.output.samples;
  const double sample_dt = c.solver.end_time / nsamples;
  double next_snapshot = c.output.snapshot_interval;
  long first = 0;
  if (options.resume) {
    snaps.times = resume_from.snapshot_times;
    next_snapshot = resume_from.next_snapshot;
    first = resume_from.next_sample;
    std::fprintf(stderr, "resuming at t = %g s (sample %ld of %ld, %ld steps done)\n",
                 first * sample_dt, first, nsamples, solver.total_steps());
  } else {
    record(0);
    if (c.output.snapshot_interval > 0) snapshot(0);
  }
  // Test hook: SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES=n ends the process abruptly after sample n, as
  // a kill would (no flush, no cleanup), so the resume path can be tested deterministically.
  const char* crash_env = std::getenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES");
  const long crash_after = crash_env ? std::atol(crash_env) : -1;
  io::Progress progress("tank " + t.name, c.solver.end_time);
  auto last_checkpoint = std::chrono::steady_clock::now();
  const auto start = last_checkpoint;
  const long steps_before = solver.total_steps();
  for (long n = first; n < nsamples; ++n) {
    const double t0 = n * sample_dt;
    try {
      solver.advance(t0, sample_dt, kinematics_at);
    } catch (const slosh::SolverDiverged& e) {
      // Keep everything recorded so far readable under the partial name, and say so.
      std::ostringstream what;
      what << e.what() << "; the samples up to t = " << t0 << " s and " << snaps.times.size()
           << " snapshots are in " << file.partial_path();
      const std::string message = what.str();
      io::H5Group root = io::require_group(file.id(), "/");
      io::write_string_attribute(root.get(), "failed", message);
      file.flush();
      if (!snaps.times.empty())
        io::write_xdmf(options.out_dir + "/results.xdmf", "results.h5.partial", snaps);
      throw slosh::SolverDiverged(message);
    }
    const double t1 = (n + 1) * sample_dt;
    record(t1);
    if (c.output.snapshot_interval > 0 && t1 >= next_snapshot - 1e-9 * sample_dt) {
      snapshot(t1);
      next_snapshot += c.output.snapshot_interval;
    }
    const int stop_signal = io::stop_requested();
    const auto now = std::chrono::steady_clock::now();
    const bool checkpoint_due =
        c.output.checkpoint_interval > 0 &&
        std::chrono::duration<double>(now - last_checkpoint).count() >= c.output.checkpoint_interval;
    if (n + 1 < nsamples && (checkpoint_due || stop_signal != 0)) {
      file.flush();
      LoopState loop;
      loop.next_sample = n + 1;
      loop.rows = file.rows_on_disk();
      loop.snapshot_times = snaps.times;
      loop.next_snapshot = next_snapshot;
      loop.volume0 = volume0;
      loop.volume_drift = summary.volume_drift;
      checkpoint::write_file(checkpoint_path, case_yaml, [&](const checkpoint::Writer& out) {
        save(out.at("job"), loop);
        checkpoint::save(out.at("state"), solver.save_state());
      });
      last_checkpoint = std::chrono::steady_clock::now();
      if (stop_signal != 0) {
        if (!snaps.times.empty())
          io::write_xdmf(options.out_dir + "/results.xdmf", "results.h5.partial", snaps);
        std::ostringstream what;
        what << "stopped by " << io::signal_name(stop_signal) << " at t = " << t1 << " s (sample " << n + 1
             << " of " << nsamples << "): " << checkpoint_path << " and " << file.partial_path() << " hold the run";
        throw io::RunInterrupted(stop_signal, what.str());
      }
    }
    if (crash_after >= 0 && n + 1 >= crash_after) std::_Exit(9);
    if (options.progress) progress.update(t1, solver.total_steps());
  }
  shipslosh::fence();
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress) progress.finish(c.solver.end_time, solver.total_steps());
  summary.steps = solver.total_steps();
  summary.pressure_iterations = solver.total_pressure_iterations();
  summary.snapshots = int(snaps.times.size());
  summary.cell_updates_per_second =
      summary.wall_seconds > 0
          ? double(shape.cells_per_tank()) * (summary.steps - steps_before) / summary.wall_seconds
          : 0;
  {
    io::H5Group g = io::require_group(file.id(), "/");
    io::write_real_attribute(g.get(), "wall_seconds", summary.wall_seconds);
    io::write_real_attribute(g.get(), "steps", double(summary.steps));
  }
  file.commit();
  if (!snaps.times.empty()) io::write_xdmf(options.out_dir + "/results.xdmf", "results.h5", snaps);
  std::filesystem::remove(checkpoint_path);
  return summary;
}

}  // namespace shipslosh::jobs
