#include "host/jobs/tank_job.hpp"

#include "host/io/hdf5.hpp"
#include "host/io/progress.hpp"
#include "host/io/recorder.hpp"
#include "host/io/xdmf.hpp"
#include "host/jobs/motion.hpp"
#include "host/jobs/run_info.hpp"
#include "kernels/slosh/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shipslosh::jobs {

namespace {

using Solver = slosh::SloshSolver<ExecSpace>;

int cell_index(double x, double length, int n) {
  const int i = int(std::floor((x + 0.5 * length) / (length / n))) + 1;
  return std::clamp(i, 1, n);
}

// The volume fraction and pressure of tank b, interior cells, as (nx, ny, nz) arrays.
void write_snapshot(io::ResultFile& file, const Solver& solver, const std::string& tank, int index,
                    double time) {
  const auto& g = solver.shape();
  const auto& s = solver.fields();
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), s.fraction);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), s.pressure);
  std::vector<double> fv, pv;
  fv.reserve(g.cells_per_tank());
  pv.reserve(g.cells_per_tank());
  for (int i = 1; i <= g.nx; ++i)
    for (int j = 1; j <= g.ny; ++j)
      for (int k = 1; k <= g.nz; ++k) {
        fv.push_back(f(0, i, j, k));
        pv.push_back(p(0, i, j, k));
      }
  const std::string base = "/tanks/" + tank + "/snapshots/" + std::to_string(index);
  const std::vector<hsize_t> shape{hsize_t(g.nx), hsize_t(g.ny), hsize_t(g.nz)};
  io::write_dataset(file.id(), base + "/fraction", shape, fv.data(), "1");
  io::write_dataset(file.id(), base + "/pressure", shape, pv.data(), "Pa");
  io::H5Group group = io::require_group(file.id(), base);
  io::write_real_attribute(group.get(), "time", time);
}

}  // namespace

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
  std::filesystem::create_directories(options.out_dir);
  TankRunSummary summary;
  summary.result_file = options.out_dir + "/results.h5";
  {
    std::ofstream effective(options.out_dir + "/case.effective.yaml");
    effective << to_yaml(c) << "\n";
  }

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

  std::vector<slosh::ProbeCell> wave_cells, pressure_cells;
  for (const auto& p : t.wave_probes)
    wave_cells.push_back({0, cell_index(p.x, t.length, shape.nx), cell_index(p.y, t.breadth, shape.ny), 1});
  for (const auto& p : t.pressure_probes)
    pressure_cells.push_back({0, cell_index(p.position[0], t.length, shape.nx),
                              cell_index(p.position[1], t.breadth, shape.ny),
                              std::clamp(int(std::floor(p.position[2] / shape.dz())) + 1, 1, shape.nz)});
  solver.set_probes(wave_cells, pressure_cells);

  io::ResultFile file(summary.result_file);
  write_run_attributes(file.id(), "tank", to_yaml(c), c.source);
  const std::string base = "/tanks/" + t.name;
  {
    io::H5Group g = io::require_group(file.id(), base);
    io::write_string_attribute(g.get(), "frame", "tank axes (parallel to ship axes), origin at the centre of the tank bottom");
    io::write_real_attribute(g.get(), "still_level", still_level);
    io::write_real_attribute(g.get(), "density", c.fluid.density);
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
  double volume0 = -1;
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
  };

  io::SnapshotGrid snaps;
  snaps.tank = t.name;
  snaps.cells = t.cells;
  snaps.origin = {-0.5 * t.length, -0.5 * t.breadth, 0};
  snaps.spacing = {shape.dx(), shape.dy(), shape.dz()};
  snaps.fields = {"fraction", "pressure"};
  auto snapshot = [&](double time) {
    write_snapshot(file, solver, t.name, int(snaps.times.size()), time);
    snaps.times.push_back(time);
  };

  record(0);
  if (c.output.snapshot_interval > 0) snapshot(0);
  io::Progress progress("tank " + t.name, c.solver.end_time);
  const long nsamples = std::lround(c.solver.end_time / c.output.interval);
  const double sample_dt = c.solver.end_time / nsamples;
  double next_snapshot = c.output.snapshot_interval;
  const auto start = std::chrono::steady_clock::now();
  for (long n = 0; n < nsamples; ++n) {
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
    if (options.progress) progress.update(t1, solver.total_steps());
  }
  Kokkos::fence();
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress) progress.finish(c.solver.end_time, solver.total_steps());
  summary.steps = solver.total_steps();
  summary.pressure_iterations = solver.total_pressure_iterations();
  summary.snapshots = int(snaps.times.size());
  summary.cell_updates_per_second =
      summary.wall_seconds > 0 ? double(shape.cells_per_tank()) * summary.steps / summary.wall_seconds : 0;
  {
    io::H5Group g = io::require_group(file.id(), "/");
    io::write_real_attribute(g.get(), "wall_seconds", summary.wall_seconds);
    io::write_real_attribute(g.get(), "steps", double(summary.steps));
  }
  file.commit();
  if (!snaps.times.empty()) io::write_xdmf(options.out_dir + "/results.xdmf", "results.h5", snaps);
  return summary;
}

}  // namespace shipslosh::jobs
