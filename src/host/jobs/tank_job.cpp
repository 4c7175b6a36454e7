#include "host/jobs/tank_job.hpp"

#include "host/io/files.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/progress.hpp"
#include "host/io/recorder.hpp"
#include "host/io/sealed_file.hpp"
#include "host/io/stop_signal.hpp"
#include "host/io/xdmf.hpp"
#include "host/jobs/motion.hpp"
#include "host/jobs/run_info.hpp"
#include "host/version.hpp"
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

using Solver = slosh::TankBatch;

int cell_index(double x, double length, int n) {
  const int i = int(std::floor((x + 0.5 * length) / (length / n))) + 1;
  return std::clamp(i, 1, n);
}

// What a checkpoint holds besides the solver state: where the job loop stands.
struct Checkpoint {
  slosh::SloshState state;
  long next_sample = 0;     // the loop continues with this sample interval
  long rows = 0;            // rows of every time series that belong to the checkpoint
  std::vector<double> snapshot_times;
  double next_snapshot = 0, volume0 = 0, volume_drift = 0;
  std::string case_yaml;
};

void write_vector(hid_t file, const std::string& path, const std::vector<double>& v) {
  const double none = 0;
  io::write_dataset(file, path, {hsize_t(v.size())}, v.empty() ? &none : v.data(), "-");
}

std::vector<double> read_vector(hid_t file, const std::string& path) {
  std::vector<hsize_t> shape;
  return io::read_dataset(file, path, shape);
}

// Written whole and sealed (io::write_sealed_file): a kill or a failed write during it leaves the
// previous checkpoint.
void write_checkpoint(const std::string& path, const Checkpoint& c) {
  io::write_sealed_file(path, [&](hid_t file) {
    io::H5Group root = io::require_group(file, "/");
    io::write_string_attribute(root.get(), "case", c.case_yaml);
    io::write_string_attribute(root.get(), "shipslosh_version", project_version);
    const std::pair<const char*, double> scalars[] = {
        {"next_sample", double(c.next_sample)}, {"rows", double(c.rows)},
        {"next_snapshot", c.next_snapshot}, {"volume0", c.volume0}, {"volume_drift", c.volume_drift},
        {"dt_step", c.state.dt_step}, {"dt_prev", c.state.dt_prev}, {"time", c.state.time},
        {"total_steps", double(c.state.total_steps)},
        {"total_iterations", double(c.state.total_iterations)},
        {"sweep_parity", double(c.state.sweep_parity)}, {"snapshots", double(c.snapshot_times.size())}};
    for (const auto& [name, value] : scalars) io::write_real_attribute(root.get(), name, value);
    write_vector(file, "/state/u", c.state.u);
    write_vector(file, "/state/v", c.state.v);
    write_vector(file, "/state/w", c.state.w);
    write_vector(file, "/state/fraction", c.state.fraction);
    write_vector(file, "/state/pressure", c.state.pressure);
    write_vector(file, "/state/pressure_prev", c.state.pressure_prev);
    write_vector(file, "/state/pressure_prev2", c.state.pressure_prev2);
    write_vector(file, "/state/dt_prev2", {c.state.dt_prev2});
    write_vector(file, "/state/kinematics", c.state.kinematics);
    write_vector(file, "/state/load_step", c.state.load_step);
    write_vector(file, "/state/load_prev", c.state.load_prev);
    write_vector(file, "/state/preconditioner", c.state.preconditioner);
    write_vector(file, "/job/snapshot_times", c.snapshot_times);
  });
}

Checkpoint read_checkpoint(const std::string& path) {
  Checkpoint c;
  io::H5File f = io::open_file_read(path);
  io::H5Group root = io::require_group(f.get(), "/");
  c.case_yaml = io::read_string_attribute(root.get(), "case");
  auto real = [&](const char* name) { return io::read_real_attribute(root.get(), name); };
  c.next_sample = std::lround(real("next_sample"));
  c.rows = std::lround(real("rows"));
  c.next_snapshot = real("next_snapshot");
  c.volume0 = real("volume0");
  c.volume_drift = real("volume_drift");
  c.state.dt_step = real("dt_step");
  c.state.dt_prev = real("dt_prev");
  c.state.time = real("time");
  c.state.total_steps = std::lround(real("total_steps"));
  c.state.total_iterations = std::lround(real("total_iterations"));
  c.state.sweep_parity = int(std::lround(real("sweep_parity")));
  c.state.u = read_vector(f.get(), "/state/u");
  c.state.v = read_vector(f.get(), "/state/v");
  c.state.w = read_vector(f.get(), "/state/w");
  c.state.fraction = read_vector(f.get(), "/state/fraction");
  c.state.pressure = read_vector(f.get(), "/state/pressure");
  c.state.pressure_prev = read_vector(f.get(), "/state/pressure_prev");
  c.state.pressure_prev2 = read_vector(f.get(), "/state/pressure_prev2");
  c.state.dt_prev2 = read_vector(f.get(), "/state/dt_prev2").at(0);
  c.state.kinematics = read_vector(f.get(), "/state/kinematics");
  c.state.load_step = read_vector(f.get(), "/state/load_step");
  c.state.load_prev = read_vector(f.get(), "/state/load_prev");
  c.state.preconditioner = read_vector(f.get(), "/state/preconditioner");
  c.snapshot_times = read_vector(f.get(), "/job/snapshot_times");
  c.snapshot_times.resize(std::size_t(std::lround(real("snapshots"))));
  return c;
}

}  // namespace

void require_checkpoint(const std::string& checkpoint_path, const std::string& result_file) {
  if (!std::filesystem::exists(checkpoint_path))
    throw config::InputError(checkpoint_path, "",
                             std::filesystem::exists(result_file) ? "no checkpoint: the run in this directory is complete"
                                                                  : "no checkpoint to resume from; run without --resume");
  const std::string problem = io::seal_problem(checkpoint_path);
  if (!problem.empty())
    throw config::InputError(checkpoint_path, "",
                             "cannot resume from this checkpoint: " + problem + "; run without --resume to start over");
}

void require_resumable(const std::string& checkpoint_path, const std::string& result_file,
                       const std::string& checkpoint_case, const std::string& case_yaml) {
  if (checkpoint_case != case_yaml)
    throw config::InputError(checkpoint_path, "",
                             "the case differs from the one this checkpoint was written for "
                             "(see case.effective.yaml); run without --resume to start over");
  if (!std::filesystem::exists(result_file + ".partial"))
    throw config::InputError(result_file + ".partial", "", "the partial results to continue are missing");
  const std::string problem = io::structure_problem(result_file + ".partial");
  if (!problem.empty())
    throw config::InputError(result_file + ".partial", "",
                             "the partial results are damaged (" + problem +
                                 "), as a write that failed part-way (a full disk) leaves them; the checkpoint "
                                 "cannot be continued without them: run without --resume to start over");
}

void write_snapshot(io::ResultFile& file, const slosh::TankBatch& solver, int b, const std::string& base,
                    int index, double time) {
  const auto& g = solver.shape();
  std::vector<double> fv, pv;
  solver.interior_fields(b, fv, pv);
  file.require_room((fv.size() + pv.size()) * sizeof(double));
  const std::string at = base + "/snapshots/" + std::to_string(index);
  const std::vector<hsize_t> shape{hsize_t(g.nx), hsize_t(g.ny), hsize_t(g.nz)};
  io::write_dataset(file.id(), at + "/fraction", shape, fv.data(), "1");
  io::write_dataset(file.id(), at + "/pressure", shape, pv.data(), "Pa");
  io::H5Group group = io::require_group(file.id(), at);
  io::write_real_attribute(group.get(), "time", time);
}

std::vector<slosh::FacePatch> member_patches(const config::TankSpec& t, int tank_index) {
  const std::array<double, 3> lower{-0.5 * t.length, -0.5 * t.breadth, 0};
  const std::array<double, 3> size{t.length, t.breadth, t.height};
  std::vector<slosh::FacePatch> out;
  auto patch = [&](const config::MemberSpec& m, const config::PlateRegion& r, bool open) {
    slosh::FacePatch p;
    p.tank = tank_index;
    p.axis = m.normal;
    const double h = size[m.normal] / t.cells[m.normal];
    p.face = int(std::lround((m.at - lower[m.normal]) / h));
    for (int a = 0; a < 3; ++a) {
      if (a == m.normal) continue;
      // Cells whose centres lie inside the interval.
      const double ha = size[a] / t.cells[a];
      p.lo[a] = int(std::ceil((r.extent[a][0] - lower[a]) / ha - 0.5)) + 1;
      p.hi[a] = int(std::floor((r.extent[a][1] - lower[a]) / ha - 0.5)) + 1;
      p.lo[a] = std::max(p.lo[a], 1);
      p.hi[a] = std::min(p.hi[a], t.cells[a]);
    }
    p.open = open;
    out.push_back(p);
  };
  for (const auto& m : t.members) {
    patch(m, m.region, false);
    for (const auto& o : m.openings) patch(m, o, true);
  }
  return out;
}

TankRunSummary run_tank_job(const config::TankCase& c, const JobOptions& options) {
  const auto& t = c.tank;
  const std::string case_yaml = to_yaml(c);
  const std::string checkpoint_path = options.out_dir + "/checkpoint.h5";
  TankRunSummary summary;
  summary.result_file = options.out_dir + "/results.h5";
  Checkpoint resume_from;
  if (options.resume) {
    // Everything about resuming is checked before any file is touched.
    require_checkpoint(checkpoint_path, summary.result_file);
    resume_from = read_checkpoint(checkpoint_path);
    require_resumable(checkpoint_path, summary.result_file, resume_from.case_yaml, case_yaml);
  }
  std::filesystem::create_directories(options.out_dir);
  io::write_text_file(options.out_dir + "/case.effective.yaml", case_yaml + "\n");

  slosh::GridShape shape;
  shape.nb = 1;
  shape.nx = t.cells[0];
  shape.ny = t.cells[1];
  shape.nz = t.cells[2];
  shape.lx = t.length;
  shape.ly = t.breadth;
  shape.lz = t.height;
  slosh::FluidParameters fluid{c.fluid.density, c.fluid.viscosity};
  slosh::PressureSolverSettings pressure;
  pressure.tolerance = c.solver.pressure_tolerance;
  pressure.max_iterations = c.solver.pressure_max_iterations;
  pressure.preconditioner = c.solver.pressure_preconditioner == "jacobi"
                                ? slosh::Preconditioner::jacobi
                                : slosh::Preconditioner::multigrid;
  slosh::TimeStepSettings stepping;
  stepping.cfl = c.solver.cfl;
  stepping.gravity_cfl = c.solver.gravity_cfl;
  stepping.max_dt = c.solver.max_dt;
  stepping.min_dt = c.solver.min_dt;
  stepping.advection = c.solver.momentum_advection == "upwind" ? slosh::Advection::upwind : slosh::Advection::tvd;
  Solver solver(shape, fluid, pressure, stepping);

  const PrescribedMotion motion(c.motion);
  auto kinematics_at = [&](double time, std::vector<slosh::TankKinematics>& out) {
    out.assign(1, tank_kinematics(motion.at(time), c.motion.center, t.position, c.fluid.gravity));
  };
  std::vector<slosh::TankKinematics> kin0;
  kinematics_at(0, kin0);
  const double still_level = t.filling * t.height;
  solver.fill({still_level}, kin0);
  solver.set_face_patches(member_patches(t, 0));
  if (options.resume) solver.restore_state(resume_from.state);

  std::vector<slosh::ProbeCell> wave_cells, pressure_cells;
  for (const auto& p : t.wave_probes)
    wave_cells.push_back({0, cell_index(p.x, t.length, shape.nx), cell_index(p.y, t.breadth, shape.ny), 1});
  for (const auto& p : t.pressure_probes)
    pressure_cells.push_back({0, cell_index(p.position[0], t.length, shape.nx),
                              cell_index(p.position[1], t.breadth, shape.ny),
                              std::clamp(int(std::floor(p.position[2] / shape.dz())) + 1, 1, shape.nz)});
  solver.set_probes(wave_cells, pressure_cells);

  std::unique_ptr<io::ResultFile> result =
      options.resume ? io::ResultFile::resume(summary.result_file, resume_from.rows)
                     : std::make_unique<io::ResultFile>(summary.result_file);
  io::ResultFile& file = *result;
  const std::string base = "/tanks/" + t.name;
  if (!options.resume) {
    write_run_attributes(file.id(), "tank", case_yaml, c.source);
    io::H5Group g = io::require_group(file.id(), base);
    io::write_string_attribute(g.get(), "frame", "tank axes (parallel to ship axes), origin at the centre of the tank bottom");
    io::write_real_attribute(g.get(), "still_level", still_level);
    io::write_real_attribute(g.get(), "density", c.fluid.density);
  } else {
    // Snapshots written after the checkpoint are computed again.
    for (std::size_t k = resume_from.snapshot_times.size();; ++k) {
      const std::string path = base + "/snapshots/" + std::to_string(k);
      if (!io::exists(file.id(), path)) break;
      io::check(H5Ldelete(file.id(), path.c_str(), H5P_DEFAULT), "delete " + path);
    }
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
    const MotionSample m = motion.at(time);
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
    write_snapshot(file, solver, 0, "/tanks/" + t.name, int(snaps.times.size()), time);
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
      Checkpoint ck;
      ck.state = solver.save_state();
      ck.next_sample = n + 1;
      ck.rows = file.rows_on_disk();
      ck.snapshot_times = snaps.times;
      ck.next_snapshot = next_snapshot;
      ck.volume0 = volume0;
      ck.volume_drift = summary.volume_drift;
      ck.case_yaml = case_yaml;
      write_checkpoint(checkpoint_path, ck);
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
