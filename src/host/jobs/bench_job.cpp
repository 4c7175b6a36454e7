#include "host/jobs/bench_job.hpp"

#include "host/analysis/linear_sloshing.hpp"
#include "host/hydro/radiation.hpp"
#include "host/hydro/rankine_solver.hpp"
#include "host/mesh/panel_mesh.hpp"
#include "kernels/panel/rankine_api.hpp"
#include "host/jobs/run_info.hpp"
#include "kernels/common/stream.hpp"
#include "kernels/slosh/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include <Eigen/Dense>
#include <sstream>

namespace shipslosh::jobs {

namespace {

BenchResult run_case(const std::string& name, slosh::GridShape g, double amplitude_g, long steps,
                     slosh::Preconditioner preconditioner) {
  slosh::FluidParameters fluid{1000, 0};
  slosh::PressureSolverSettings pressure;
  pressure.tolerance = 1e-10;
  pressure.preconditioner = preconditioner;
  slosh::TimeStepSettings stepping;
  stepping.max_dt = 2e-3;
  slosh::SloshSolver<ExecSpace> solver(g, fluid, pressure, stepping);
  std::vector<slosh::TankKinematics> kin(g.nb);
  solver.fill(std::vector<double>(g.nb, 0.5 * g.lz), kin);
  // Lateral forcing near the first natural frequency so the surface moves as in a real run.
  const double k1 = M_PI / g.ly, omega = std::sqrt(9.81 * k1 * std::tanh(k1 * 0.5 * g.lz));
  auto at = [&](double t, std::vector<slosh::TankKinematics>& out) {
    out.assign(g.nb, slosh::TankKinematics{});
    for (auto& k : out) k.apparent_gravity[1] = -amplitude_g * 9.81 * std::sin(omega * t);
  };
  // Warm up (first touch, first pressure solves), then time a fixed number of steps.
  double t = 0;
  for (int n = 0; n < 5; ++n) {
    solver.advance(t, 2e-3, at);
    t += 2e-3;
  }
  const long iterations0 = solver.total_pressure_iterations();
  const long steps0 = solver.total_steps();
  Kokkos::fence();
  const auto start = std::chrono::steady_clock::now();
  while (solver.total_steps() - steps0 < steps) {
    solver.advance(t, 2e-3, at);
    t += 2e-3;
  }
  Kokkos::fence();
  BenchResult r;
  r.name = name;
  r.nb = g.nb;
  r.nx = g.nx;
  r.ny = g.ny;
  r.nz = g.nz;
  r.steps = solver.total_steps() - steps0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cell_updates_per_second = double(g.nb) * g.cells_per_tank() * r.steps / r.seconds;
  r.pressure_iterations_per_step = double(solver.total_pressure_iterations() - iterations0) / r.steps;
  return r;
}

// Memory model of a step: doubles each cell's fields move through memory, counting every array a
// kernel touches once (red-black half-sweeps read whole cache lines, so each counts as a full
// pass). With a = the axes of more than one cell, an operator application moves 4 + a doubles
// (x, b, the diagonal, a link array per axis, the result). A multigrid-PCG iteration: 8 half-
// sweeps and a residual on each level, restriction and prolongation (3), the levels together
// 1 / (1 - 2^-a) of the fine one; then the operator and the CG vectors (12: x, r, p, z, Ap).
// A Jacobi-PCG iteration: the operator, the CG vectors and the diagonal. The rest of the step
// (predictor, assembly, projection, velocity extension, a VOF sweep per axis): about 20 per axis.
double modelled_doubles_per_cell(const slosh::GridShape& g, bool multigrid, double iterations) {
  const int axes = (g.nx > 1) + (g.ny > 1) + (g.nz > 1);
  const double stencil = 4 + axes;
  const double levels = 1 / (1 - std::pow(2.0, -axes));
  const double per_iteration =
      multigrid ? (9 * stencil + 3) * levels + stencil + 12 : stencil + 13;
  return per_iteration * iterations + 20.0 * axes;
}

}  // namespace

BatchComparison compare_batch(int tanks, int ny, int nz, long steps) {
  BatchComparison c;
  c.tanks = tanks;
  c.ny = ny;
  c.nz = nz;
  c.steps = steps;
  slosh::PressureSolverSettings pressure;
  slosh::TimeStepSettings stepping;
  auto run = [&](int nb) {
    const slosh::GridShape g{nb, 1, ny, nz, 0.1, 1.0, 0.5};
    slosh::SloshSolver<ExecSpace> solver(g, {1000, 0}, pressure, stepping);
    std::vector<slosh::TankKinematics> kin(nb);
    std::vector<double> level(nb);
    for (int b = 0; b < nb; ++b) level[b] = 0.15 + 0.2 * b / std::max(1, tanks - 1);  // a filling sweep
    solver.fill(level, kin);
    Kokkos::fence();
    const auto start = std::chrono::steady_clock::now();
    for (long n = 0; n < steps; ++n) {
      for (int b = 0; b < nb; ++b) kin[b].apparent_gravity[1] = 0.1 * std::sin(4.0 * n * 2e-3);
      solver.upload_kinematics(kin);
      solver.step(2e-3);
    }
    Kokkos::fence();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  c.batched_seconds = run(tanks);
  for (int b = 0; b < tanks; ++b) c.separate_seconds += run(1);
  return c;
}

namespace {

// The forced sway of REFERENCES.md section 1 (l = 1 m, h = 0.3 m, a = 5 mm, 0.95 omega_1) on a
// 1 x ny x nz grid, probed at grid column 2 and its mirror (1.5 cells from the walls).
class SwayCase {
 public:
  static constexpr double l = 1.0, h = 0.3, g = 9.81, a = 0.005, dt_out = 0.01;
  const double sigma = 0.95 * analysis::natural_frequency(1, l, h, g);

  SwayCase(int ny, int nz, double max_dt)
      : grid_{1, 1, ny, nz, 0.1, l, 0.6}, solver_(grid_, {1000, 0}, slosh::PressureSolverSettings{}, steps(max_dt)) {
    std::vector<slosh::TankKinematics> kin0;
    kinematics(0, kin0);
    solver_.fill({h}, kin0);
    solver_.set_probes({{0, 1, 2, 1}, {0, 1, grid_.ny - 1, 1}}, {});
  }
  double three_periods() const { return 3 * 2 * M_PI / sigma; }
  // Advances output interval n (to t = n dt_out).
  void advance(int n) {
    solver_.advance((n - 1) * dt_out, dt_out, [this](double t, std::vector<slosh::TankKinematics>& out) {
      kinematics(t, out);
    });
  }
  // The antisymmetric wall elevation now, and the linear solution there at time t.
  std::pair<double, double> elevation(double t) {
    solver_.read_probes(wave_, pressure_);
    return {0.5 * (wave_[0] - wave_[1]), analysis::forced_sway_elevation(grid_.yc(2), t, a, sigma, l, h, g)};
  }
  long steps_taken() const { return solver_.total_steps(); }

 private:
  static slosh::TimeStepSettings steps(double max_dt) {
    slosh::TimeStepSettings s;
    s.max_dt = max_dt;
    return s;
  }
  void kinematics(double t, std::vector<slosh::TankKinematics>& out) const {
    out.assign(1, slosh::TankKinematics{});
    out[0].apparent_gravity[1] = a * sigma * sigma * std::sin(sigma * t);
  }
  slosh::GridShape grid_;
  slosh::SloshSolver<ExecSpace> solver_;
  std::vector<double> wave_, pressure_;
};

// The departure of the antisymmetric wall elevation from linear theory, zeta - zeta_linear, at
// the output times of the first 3 periods (1.5 cells from the wall: the departure is flat there
// to O(k^2 dy^2)).
std::vector<double> sway_departure(int ny, int nz, double max_dt) {
  SwayCase sway(ny, nz, max_dt);
  std::vector<double> departure;
  for (int n = 1; n * SwayCase::dt_out <= sway.three_periods(); ++n) {
    sway.advance(n);
    const auto [elevation, linear] = sway.elevation(n * SwayCase::dt_out);
    departure.push_back(elevation - linear);
  }
  return departure;
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / double(v.size()));
}

}  // namespace

PeerComparison compare_with_peer() {
  PeerComparison c;
  SwayCase sway(100, 60, 0.01);  // max_dt as cases/tank/sway_2d.yaml
  double err2 = 0, ref2 = 0;
  std::vector<double> d1, linear;
  Kokkos::fence();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  for (int n = 1; n <= 1000; ++n) {  // 10 s
    sway.advance(n);
    const double t = n * SwayCase::dt_out;
    if (t <= sway.three_periods()) {
      const auto [anti, ref] = sway.elevation(t);
      err2 += (anti - ref) * (anti - ref);
      ref2 += ref * ref;
      d1.push_back(anti - ref);
      linear.push_back(ref);
    }
  }
  Kokkos::fence();
  c.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.cpu_seconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  c.steps = sway.steps_taken();
  c.linear_error = std::sqrt(err2 / ref2);

  // The converged solution: the departure on this grid and two finer ones (the step refined with
  // the cells), extrapolated with the observed order.
  const auto d2 = sway_departure(200, 120, 0.005);
  const auto d3 = sway_departure(400, 240, 0.0025);
  std::vector<double> d12(d1.size()), d23(d1.size()), converged(d1.size()), error(d1.size());
  for (std::size_t n = 0; n < d1.size(); ++n) {
    d12[n] = d1[n] - d2[n];
    d23[n] = d2[n] - d3[n];
  }
  c.observed_order = std::log2(rms(d12) / rms(d23));
  const double factor = 1 / (std::pow(2.0, c.observed_order) - 1);
  for (std::size_t n = 0; n < d1.size(); ++n) {
    converged[n] = d3[n] - factor * d23[n];
    error[n] = d1[n] - converged[n];
  }
  c.converged_departure = rms(converged) / rms(linear);
  c.converged_error = rms(error) / rms(linear);
  return c;
}

PanelBenchmark benchmark_panels(int divisions, bool components) {
  PanelBenchmark b;
  const mesh::PanelMesh hull = mesh::cubed_hemisphere(1.0, divisions);
  b.panels = int(hull.size());
  const auto panels = hydro::make_panel_set(hull);
  const int n = panels.count();
  auto timed = [](auto&& f) {
    Kokkos::fence();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    Kokkos::fence();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  panel::DenseMatrix<MemSpace> S("bench::S", n, n), D("bench::D", n, n);
  b.rankine_seconds = timed([&] { panel::assemble_infinite_frequency_matrices(panels, S, D); });
  static bool table_built = false;  // the first hemisphere pays for the table
  b.table_seconds = table_built ? 0.0 : timed([&] { hydro::wave_green_table(); });
  table_built = true;
  const panel::WaveTable<MemSpace> direct = hydro::direct_wave_rule();
  panel::ComplexMatrices<MemSpace> m{panel::DenseMatrix<MemSpace>("bench::sr", n, n), panel::DenseMatrix<MemSpace>("bench::si", n, n),
                                     panel::DenseMatrix<MemSpace>("bench::dr", n, n), panel::DenseMatrix<MemSpace>("bench::di", n, n)};
  panel::DenseMatrix<MemSpace> Sri("bench::S_rankine_image", n, n), Dri("bench::D_rankine_image", n, n);
  panel::assemble_rankine_image_matrices(panels, Sri, Dri);
  b.free_surface_seconds =
      timed([&] { panel::assemble_free_surface_matrices(panels, 1.0, panel::FiniteDepth{}, hydro::wave_green_table(), Sri, Dri, m, n, n); });
  if (components) {
    b.direct_wave_seconds =
        timed([&] { panel::assemble_free_surface_matrices(panels, 1.0, panel::FiniteDepth{}, direct, Sri, Dri, m, n, n); });
    const Eigen::MatrixXcd A = Eigen::MatrixXcd::Random(n, n) + double(n) * Eigen::MatrixXcd::Identity(n, n);
    b.lu_seconds = timed([&] {
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(A);
      volatile double sink = std::abs(lu.matrixLU()(0, 0));
      (void)sink;
    });
  }
  // Per frequency, once the mesh's Rankine-image part is assembled (as the hydro job runs).
  const hydro::FrequencySolver solver(hull), whole(hull, false, false);
  b.frequency_seconds = timed([&] { solver.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
  b.frequency_whole_seconds = timed([&] { whole.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
  hydro::FrequencySolver iterative(hull, false, false);
  iterative.use_gmres(1e-10);
  b.frequency_gmres_seconds = timed([&] { iterative.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
  b.gmres_iterations = iterative.last_gmres_iterations();
  hydro::FrequencySolver symmetric_iterative(hull);
  symmetric_iterative.use_gmres(1e-10);
  b.frequency_symmetric_gmres_seconds = timed([&] { symmetric_iterative.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
  const hydro::FrequencySolver finite_depth(hull, false, true, 3.0);
  b.frequency_depth_seconds = timed([&] { finite_depth.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
  return b;
}

BenchReport run_slosh_benchmarks(bool quick) {
  BenchReport report;
  report.threads = ExecSpace().concurrency();
  // Arrays well beyond the last-level cache (480 MB on the CI machine) for the DRAM figure.
  report.triad_gb_per_s = measure_triad_bandwidth(quick ? 10'000'000 : 60'000'000, quick ? 3 : 10);
  struct Case {
    std::string name;
    slosh::GridShape shape;
    long steps;
  };
  std::vector<Case> cases = {
      {"2d_tank_100x60", {1, 1, 100, 60, 0.1, 1.0, 0.6}, quick ? 20 : 400},
      {"2d_tank_400x200", {1, 1, 400, 200, 0.1, 1.0, 0.6}, quick ? 5 : 100},
      {"3d_tank_64^3", {1, 64, 64, 64, 1.0, 1.0, 1.0}, quick ? 3 : 50},
  };
  for (auto& [name, g, steps] : cases) {
    for (auto pc : {slosh::Preconditioner::multigrid, slosh::Preconditioner::jacobi}) {
      const bool mg = pc == slosh::Preconditioner::multigrid;
      BenchResult r = run_case(name + (mg ? "/mg" : "/jacobi"), g, 0.01, steps, pc);
      const double bytes = sizeof(double) * double(g.nb) * g.cells_per_tank() *
                           modelled_doubles_per_cell(g, mg, r.pressure_iterations_per_step) * r.steps;
      r.bandwidth_fraction = bytes / r.seconds / (report.triad_gb_per_s * 1e9);
      // The fields of the step (about 20 doubles per cell with the ghost layers), as 3 arrays.
      const long field_doubles = 20L * g.nb * (g.nx + 2) * (g.ny + 2) * (g.nz + 2);
      r.working_set_triad_gb_per_s =
          measure_triad_bandwidth(field_doubles / 3, int(std::min(2000L, 400'000'000L / field_doubles)));
      r.working_set_bandwidth_fraction = bytes / r.seconds / (r.working_set_triad_gb_per_s * 1e9);
      report.results.push_back(r);
    }
  }
  report.batch = compare_batch(64, 80, 40, quick ? 5 : 100);
  if (!quick) report.peer = compare_with_peer();
  for (int divisions : quick ? std::vector<int>{10} : std::vector<int>{14, 26})  // 588, 2028 panels
    report.panel.push_back(benchmark_panels(divisions));
  return report;
}

std::string to_table(const BenchReport& r) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "backend %s, %d threads", default_backend().c_str(), r.threads);
  s << line;
  if (r.triad_gb_per_s > 0) {
    std::snprintf(line, sizeof line, ", triad bandwidth %.2f GB/s", r.triad_gb_per_s);
    s << line;
  }
  s << "\n";
  if (!r.results.empty())
    s << "case                        cells    steps  seconds  Mcell-updates/s  PCG it/step  bw-fraction"
         "  (of the triad at the working set, GB/s)\n";
  for (const auto& b : r.results) {
    std::snprintf(line, sizeof line, "%-27s %-8ld %-6ld %-8.3f %-16.3f %-12.1f %-12.3f %.3f (%.1f)\n",
                  b.name.c_str(), long(b.nb) * b.nx * b.ny * b.nz, b.steps, b.seconds,
                  b.cell_updates_per_second / 1e6, b.pressure_iterations_per_step,
                  b.bandwidth_fraction, b.working_set_bandwidth_fraction, b.working_set_triad_gb_per_s);
    s << line;
  }
  const auto& b = r.batch;
  std::snprintf(line, sizeof line,
                "batch: %d tanks of %dx%d, %ld steps: batched %.3f s, one by one %.3f s (%.1fx)\n",
                b.tanks, b.ny, b.nz, b.steps, b.batched_seconds, b.separate_seconds,
                b.batched_seconds > 0 ? b.separate_seconds / b.batched_seconds : 0.0);
  if (b.steps > 0) s << line;
  if (r.peer.steps > 0) {
    const auto& p = r.peer;
    std::snprintf(line, sizeof line,
                  "peer (sway 100x60, 10 s): %ld steps, %.2f s wall, %.2f s CPU; interFoam %.1f s CPU "
                  "-> %.1fx (CPU), %.1fx (wall); linear-part error %.2f %% (interFoam %.1f %%)\n",
                  p.steps, p.wall_seconds, p.cpu_seconds, p.peer_cpu_seconds,
                  p.peer_cpu_seconds / p.cpu_seconds, p.peer_cpu_seconds / p.wall_seconds,
                  100 * p.linear_error, 100 * p.peer_linear_error);
    s << line;
    std::snprintf(line, sizeof line,
                  "peer accuracy: the converged solution departs from linear theory by %.2f %% (order %.2f "
                  "from 100x60-400x240); this run is %.2f %% from it; interFoam at least %.2f %% (100x60) "
                  "and %.2f %% (200x120, %.1f s CPU: %.0fx)\n",
                  100 * p.converged_departure, p.observed_order, 100 * p.converged_error,
                  100 * std::abs(p.peer_linear_error - p.converged_departure),
                  100 * std::abs(p.peer_fine_linear_error - p.converged_departure), p.peer_fine_cpu_seconds,
                  p.peer_fine_cpu_seconds / p.cpu_seconds);
    s << line;
  }
  for (const auto& p : r.panel) {
    const double pairs = double(p.panels) * p.panels;
    std::snprintf(line, sizeof line,
                  "panels %d: Rankine assembly %.3f s (%.3g pairs/s), free-surface assembly %.3f s (%.3g pairs/s; "
                  "direct wave part %.3f s, %.3g pairs/s), LU %.3f s, one frequency %.3f s by symmetry, %.3f s whole, %.3f s whole by GMRES (%d iterations), "
                  "%.3f s by symmetry and GMRES, %.3f s by symmetry in depth 3 R%s\n",
                  p.panels, p.rankine_seconds, pairs / p.rankine_seconds, p.free_surface_seconds,
                  pairs / p.free_surface_seconds, p.direct_wave_seconds,
                  p.direct_wave_seconds > 0 ? pairs / p.direct_wave_seconds : 0.0, p.lu_seconds, p.frequency_seconds,
                  p.frequency_whole_seconds, p.frequency_gmres_seconds, p.gmres_iterations,
                  p.frequency_symmetric_gmres_seconds, p.frequency_depth_seconds, p.table_seconds > 0 ? (" (wave table built in " + std::to_string(p.table_seconds) + " s)").c_str() : "");
    s << line;
  }
  return s.str();
}

std::string to_json(const BenchReport& r) {
  std::ostringstream s;
  s.precision(6);
  s << "{\n  \"backend\": \"" << default_backend() << "\",\n  \"threads\": " << r.threads
    << ",\n  \"triad_gb_per_s\": " << r.triad_gb_per_s << ",\n  \"results\": [\n";
  for (std::size_t n = 0; n < r.results.size(); ++n) {
    const auto& b = r.results[n];
    s << "    {\"name\": \"" << b.name << "\", \"nb\": " << b.nb << ", \"nx\": " << b.nx
      << ", \"ny\": " << b.ny << ", \"nz\": " << b.nz << ", \"steps\": " << b.steps
      << ", \"seconds\": " << b.seconds << ", \"cell_updates_per_second\": "
      << b.cell_updates_per_second << ", \"pressure_iterations_per_step\": "
      << b.pressure_iterations_per_step << ", \"bandwidth_fraction\": " << b.bandwidth_fraction
      << ", \"working_set_triad_gb_per_s\": " << b.working_set_triad_gb_per_s
      << ", \"working_set_bandwidth_fraction\": " << b.working_set_bandwidth_fraction << "}" << (n + 1 < r.results.size() ? "," : "") << "\n";
  }
  s << "  ],\n  \"batch\": {\"tanks\": " << r.batch.tanks << ", \"ny\": " << r.batch.ny
    << ", \"nz\": " << r.batch.nz << ", \"steps\": " << r.batch.steps
    << ", \"batched_seconds\": " << r.batch.batched_seconds
    << ", \"separate_seconds\": " << r.batch.separate_seconds << "},\n";
  s << "  \"peer\": {\"steps\": " << r.peer.steps << ", \"wall_seconds\": " << r.peer.wall_seconds
    << ", \"cpu_seconds\": " << r.peer.cpu_seconds << ", \"linear_error\": " << r.peer.linear_error
    << ", \"interfoam_cpu_seconds\": " << r.peer.peer_cpu_seconds << ", \"converged_departure\": "
    << r.peer.converged_departure << ", \"observed_order\": " << r.peer.observed_order
    << ", \"converged_error\": " << r.peer.converged_error << "},\n  \"panel\": [";
  for (std::size_t k = 0; k < r.panel.size(); ++k) {
    const auto& p = r.panel[k];
    s << (k ? ", " : "") << "{\"panels\": " << p.panels << ", \"rankine_seconds\": " << p.rankine_seconds
      << ", \"free_surface_seconds\": " << p.free_surface_seconds << ", \"direct_wave_seconds\": " << p.direct_wave_seconds
      << ", \"table_seconds\": " << p.table_seconds << ", \"lu_seconds\": " << p.lu_seconds
      << ", \"frequency_seconds\": " << p.frequency_seconds
      << ", \"frequency_whole_seconds\": " << p.frequency_whole_seconds
      << ", \"frequency_gmres_seconds\": " << p.frequency_gmres_seconds << ", \"gmres_iterations\": " << p.gmres_iterations
      << ", \"frequency_symmetric_gmres_seconds\": " << p.frequency_symmetric_gmres_seconds
      << ", \"frequency_depth_seconds\": " << p.frequency_depth_seconds << "}";
  }
  s << "]\n}\n";
  return s.str();
}

}  // namespace shipslosh::jobs
