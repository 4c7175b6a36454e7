#include "harness/bench_harness.hpp"

#include "host/analysis/linear_sloshing.hpp"
#include "host/hydro/panel_device.hpp"
#include "host/hydro/rankine_solver.hpp"
#include "host/io/run_info.hpp"
#include "host/mesh/panel_mesh.hpp"
#include "kernels/common/stream.hpp"
#include "kernels/panel/rankine_api.hpp"
#include "kernels/slosh/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <stdexcept>

#include <Eigen/Dense>
#include <sstream>

namespace shipslosh::bench {

namespace {

// Time per kernel label from the Kokkos tools launch callbacks. On the host backends a launch
// returns when its work is done, so begin to end is the kernel's own time; launches do not nest.
namespace kernel_clock {
std::vector<std::pair<std::string, std::chrono::steady_clock::time_point>> open_launches;
std::map<std::string, std::pair<double, long>> totals; // seconds, calls
void begin(const char* label, std::uint32_t, std::uint64_t* id) {
  *id = open_launches.size();
  open_launches.emplace_back(label, std::chrono::steady_clock::now());
}
void end(std::uint64_t) {
  const auto& [label, start] = open_launches.back();
  auto& total = totals[label];
  total.first += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++total.second;
  open_launches.pop_back();
}
void install(bool on) {
  namespace T = Kokkos::Tools::Experimental;
  T::set_begin_parallel_for_callback(on ? begin : nullptr);
  T::set_end_parallel_for_callback(on ? end : nullptr);
  T::set_begin_parallel_reduce_callback(on ? begin : nullptr);
  T::set_end_parallel_reduce_callback(on ? end : nullptr);
  T::set_begin_parallel_scan_callback(on ? begin : nullptr);
  T::set_end_parallel_scan_callback(on ? end : nullptr);
}
} // namespace kernel_clock

// Memory model of a step, kernel by kernel: the doubles (flags count 1/8) each moves per cell of
// the tank, every array a kernel touches counted once (neighbours come from cache; red-black
// half-sweeps read whole cache lines, so each counts as a full pass); `axes` is the number of
// axes of more than one cell, one predictor, projection, extension and VOF launch per axis.
// A Poisson operator application moves 4 + axes doubles (x, b, the diagonal, a link array per
// axis, the result). Multigrid-PCG per iteration: 8 half-sweeps on each level, the restriction
// of the residual it computes (the operator without a result) and the prolongation (x twice),
// the levels together 1 / (1 - 2^-axes) of the fine one; then
// the operator, the CG vectors (12: x, r, p, z, Ap) and the deflation's surface weights w in the
// r.z pass. Jacobi-PCG per iteration: the operator, the CG vectors, w and the diagonal. Both start
// with a residual (the operator) and its deflation (x, r, w, z, p: 7). The cells' classification
// and the time-step limit with the health check are done by the transport's sweeps (no pass of
// their own after the first step).
//
// With liquid_share = 1 every array is counted over the whole tank (the figure of sessions
// before 22). Several kernels touch less above each column's highest wet cell or face (the gas,
// where their work is known): the predictor only copies its component there, the assembly only
// writes its 7 gas values, the projection writes u, valid and p, the loads read f to find the
// top, and the PCG only zeroes r, z and p there in its first pass (its iterations and V-cycle
// run between the columns' liquid spans). liquid_share < 1 (the measured share of liquid cells)
// counts each kernel's liquid part over that share and its gas part over the rest: the bytes the
// kernels ask for. What the hardware fetches lies between the two (its prefetchers run on into
// the next column's lines, which follow in memory).
std::map<std::string, double> modelled_doubles_by_kernel(const slosh::GridShape& g, bool multigrid,
                                                         double iterations, double rebuilds,
                                                         double liquid_share = 1) {
  const double flag = 1.0 / 8;
  const int axes = (g.nx > 1) + (g.ny > 1) + (g.nz > 1);
  const double stencil = 4 + axes;
  const double r = std::pow(2.0, -axes);
  const double per_iteration =
      multigrid ? (9 * stencil + 1) / (1 - r) + stencil + 13 : stencil + 14;
  auto split = [&](double liquid, double gas) {
    return liquid_share * liquid + (1 - liquid_share) * gas;
  };
  std::map<std::string, double> m = {
      // u, v, w, open, liquid -> u*; above the wet faces u -> u*, the liquid flags
      {"slosh::momentum::predict", axes * split(4 + 2 * flag, 2 + flag)},
      // liquid, 3 open, u*, v*, w*, 3 p -> 3 links, diag, w, rhs, phi (the neumann_compatibility
      // pass after it reads nothing in a tank with a free surface); in gas the flag and 7 writes
      {"slosh::pressure::assemble", split(16 + 4 * flag, 7 + flag)},
      {multigrid ? "slosh::pressure::pcg_one_kernel" : "slosh::pressure::pcg",
       split(per_iteration * iterations + stencil + 7 + flag, 3 + flag)},
      // open, liquid, phi, u* -> u, valid; p; above the wet faces open, liquid -> u, valid; p
      {"slosh::pressure::project", axes * split(3 + 3 * flag, 1 + 3 * flag) + 1},
      {"slosh::loads", split(1 + 4 * flag, 1)},         // f, liquid, 3 open; f
      {"slosh::free_surface::extend", axes * 2 * flag}, // valid, two passes
      {"slosh::vof::sweep",
       axes * (3 + flag) + flag}, // f, velocity, liquid -> f; the last -> liquid
  };
  // Galerkin coarsening, `rebuilds` times per step (MultigridSettings::rebuild_every): each
  // level reads its operator and flags, writes the next (2^-axes as large).
  if (multigrid)
    m["slosh::multigrid::coarsen"] = rebuilds * (4 + flag) * (1 + r) / (1 - r);
  return m;
}

double modelled_doubles_per_cell(const slosh::GridShape& g, bool multigrid, double iterations,
                                 double rebuilds, double liquid_share = 1) {
  double sum = 0;
  for (const auto& [label, doubles] :
       modelled_doubles_by_kernel(g, multigrid, iterations, rebuilds, liquid_share))
    sum += doubles;
  return sum;
}

BenchResult run_case(const std::string& name, slosh::GridShape g, double amplitude_g, long steps,
                     slosh::Preconditioner preconditioner, bool per_kernel = false) {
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
    for (auto& k : out)
      k.apparent_gravity[1] = -amplitude_g * 9.81 * std::sin(omega * t);
  };
  // Warm up (first touch, first pressure solves), then time a fixed number of steps.
  double t = 0;
  for (int n = 0; n < 5; ++n) {
    solver.advance(t, 2e-3, at);
    t += 2e-3;
  }
  const long iterations0 = solver.total_pressure_iterations();
  const long rebuilds0 = solver.preconditioner_rebuilds();
  const long steps0 = solver.total_steps();
  Kokkos::fence();
  if (per_kernel) {
    kernel_clock::totals.clear();
    kernel_clock::install(true);
  }
  const auto start = std::chrono::steady_clock::now();
  while (solver.total_steps() - steps0 < steps) {
    solver.advance(t, 2e-3, at);
    t += 2e-3;
  }
  Kokkos::fence();
  if (per_kernel)
    kernel_clock::install(false);
  BenchResult r;
  r.name = name;
  r.nb = g.nb;
  r.nx = g.nx;
  r.ny = g.ny;
  r.nz = g.nz;
  r.steps = solver.total_steps() - steps0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.cell_updates_per_second = double(g.nb) * g.cells_per_tank() * r.steps / r.seconds;
  r.pressure_iterations_per_step =
      double(solver.total_pressure_iterations() - iterations0) / r.steps;
  r.preconditioner_rebuilds_per_step =
      double(solver.preconditioner_rebuilds() - rebuilds0) / r.steps;
  // The share of liquid cells at the end (the ghost layers are never liquid).
  const auto liquid =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), solver.fields().surface.liquid);
  const long liquid_cells = std::count_if(liquid.data(), liquid.data() + liquid.span(),
                                          [](unsigned char flag) { return flag != 0; });
  r.liquid_share = double(liquid_cells) / (double(g.nb) * g.cells_per_tank());
  return r;
}

} // namespace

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
    for (int b = 0; b < nb; ++b)
      level[b] = 0.15 + 0.2 * b / std::max(1, tanks - 1); // a filling sweep
    solver.fill(level, kin);
    Kokkos::fence();
    const auto start = std::chrono::steady_clock::now();
    for (long n = 0; n < steps; ++n) {
      for (int b = 0; b < nb; ++b)
        kin[b].apparent_gravity[1] = 0.1 * std::sin(4.0 * n * 2e-3);
      solver.upload_kinematics(kin);
      solver.step(2e-3);
    }
    Kokkos::fence();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  c.batched_seconds = run(tanks);
  for (int b = 0; b < tanks; ++b)
    c.separate_seconds += run(1);
  return c;
}

namespace {

// The forced sway of docs/references.md §1 (l = 1 m, h = 0.3 m, a = 5 mm, 0.95 omega_1) on a
// 1 x ny x nz grid, probed at grid column 2 and its mirror (1.5 cells from the walls).
class SwayCase {
public:
  static constexpr double l = 1.0, h = 0.3, g = 9.81, a = 0.005, dt_out = 0.01;
  static double sway_frequency() { return 0.95 * analysis::natural_frequency(1, l, h, g); }
  const double sigma = sway_frequency();

  // The solver is advanced, and the probes read, every `stride` output intervals.
  SwayCase(int ny, int nz, double max_dt, int stride = 1)
      : interval_(stride * dt_out), grid_{1, 1, ny, nz, 0.1, l, 0.6},
        solver_(grid_, {1000, 0}, slosh::PressureSolverSettings{}, steps(max_dt)) {
    std::vector<slosh::TankKinematics> kin0;
    kinematics(0, kin0);
    solver_.fill({h}, kin0);
    solver_.set_probes({{0, 1, 2, 1}, {0, 1, grid_.ny - 1, 1}}, {});
  }
  double three_periods() const { return 3 * 2 * M_PI / sigma; }
  // Advances interval n (to t = n stride dt_out).
  void advance(int n) {
    solver_.advance(
        (n - 1) * interval_, interval_,
        [this](double t, std::vector<slosh::TankKinematics>& out) { kinematics(t, out); });
  }
  // The antisymmetric wall elevation now, and the linear solution there at time t.
  std::pair<double, double> elevation(double t) {
    solver_.read_probes(wave_, pressure_);
    return {0.5 * (wave_[0] - wave_[1]),
            analysis::forced_sway_elevation(grid_.yc(2), t, a, sigma, l, h, g)};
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
  double interval_;
  slosh::GridShape grid_;
  slosh::SloshSolver<ExecSpace> solver_;
  std::vector<double> wave_, pressure_;
};

// The departure of the antisymmetric wall elevation from linear theory, zeta - zeta_linear, at
// the output times of the first 3 periods (1.5 cells from the wall: the departure is flat there
// to O(k^2 dy^2)). With `run`, the whole 10 s is simulated and timed.
std::vector<double> sway_departure(int ny, int nz, double max_dt, SwayRun* run = nullptr,
                                   int stride = 1) {
  SwayCase sway(ny, nz, max_dt, stride);
  std::vector<double> departure;
  const double interval = stride * SwayCase::dt_out;
  const double duration = run ? 10.0 : sway.three_periods();
  const int outputs = int(duration / interval + 1e-9);
  Kokkos::fence();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  for (int n = 1; n <= outputs; ++n) {
    sway.advance(n);
    if (n * interval <= sway.three_periods()) {
      const auto [elevation, linear] = sway.elevation(n * interval);
      departure.push_back(elevation - linear);
    }
  }
  Kokkos::fence();
  if (run) {
    run->solver = "shipslosh";
    run->ny = ny;
    run->nz = nz;
    run->wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run->cpu_seconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    run->steps = sway.steps_taken();
    run->max_dt = max_dt;
    run->output_stride = stride;
  }
  return departure;
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v)
    s += x * x;
  return std::sqrt(s / double(v.size()));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot be read (run benchmarks/peer/interfoam_sway.sh)");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// An interFoam run of benchmarks/peer/interfoam_sway.sh: its cost, and its departure from linear
// theory at 0.01 m from the wall, interpolated linearly to the output times (its steps are about
// 8 ms; the interpolation error, (sigma dt)^2 / 8, is 2e-4 of the elevation).
std::vector<double> interfoam_departure(const std::string& dir, std::size_t outputs, SwayRun& run) {
  run.air_density = std::stod(read_text(dir + "/air_density"));
  run.max_dt = std::stod(read_text(dir + "/max_delta_t"));
  std::string courant = read_text(dir + "/max_co");
  courant.erase(courant.find_last_not_of(" \n") + 1);
  run.solver = "interFoam Co " + courant;
  std::istringstream(read_text(dir + "/grid")) >> run.ny >> run.nz;
  run.cpu_seconds = std::stod(read_text(dir + "/cpu_seconds"));
  run.steps = std::stol(read_text(dir + "/steps"));
  std::istringstream csv(read_text(dir + "/elevation.csv"));
  std::string line;
  std::getline(csv, line); // header: t,left,right
  std::vector<double> t, anti;
  while (std::getline(csv, line)) {
    double time, left, right;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &time, &left, &right) != 3)
      throw std::runtime_error(dir + "/elevation.csv: malformed line '" + line + "'");
    t.push_back(time);
    anti.push_back(0.5 * (left - right));
  }
  std::vector<double> departure;
  std::size_t k = 0;
  for (std::size_t n = 1; n <= outputs; ++n) {
    const double tn = double(n) * SwayCase::dt_out;
    while (k + 1 < t.size() && t[k + 1] < tn)
      ++k;
    if (k + 1 >= t.size() || t[k] > tn)
      throw std::runtime_error(dir + "/elevation.csv: does not cover t = " + std::to_string(tn) +
                               " s");
    const double w = (tn - t[k]) / (t[k + 1] - t[k]);
    const double elevation = (1 - w) * anti[k] + w * anti[k + 1];
    departure.push_back(elevation -
                        analysis::forced_sway_elevation(-0.5 * SwayCase::l + 0.01, tn, SwayCase::a,
                                                        SwayCase::sway_frequency(), SwayCase::l,
                                                        SwayCase::h, SwayCase::g));
  }
  return departure;
}

} // namespace

PeerComparison
compare_with_peer(const std::vector<std::string>& interfoam_runs,
                  const std::vector<std::pair<std::string, std::string>>& air_pairs) {
  PeerComparison c;
  // Timed: the interFoam grid, then coarser ones (cost against accuracy): with max_dt 10 ms as
  // cases/tank/sway_2d.yaml (and interFoam's maxDeltaT), and with 20 ms, sampled every 20 ms
  // (the leapfrog is second order in time; the coarse grids' CFL limit is above 10 ms).
  struct Timed {
    int ny, nz;
    double max_dt;
    int stride;
  };
  const std::vector<Timed> timed = {{100, 60, 0.01, 1}, {80, 48, 0.01, 1}, {64, 38, 0.01, 1},
                                    {50, 30, 0.01, 1},  {40, 24, 0.01, 1}, {64, 38, 0.02, 2},
                                    {50, 30, 0.02, 2},  {40, 24, 0.02, 2}};
  std::vector<std::vector<double>> departures;
  for (const auto& t : timed) {
    SwayRun run;
    departures.push_back(sway_departure(t.ny, t.nz, t.max_dt, &run, t.stride));
    c.runs.push_back(run);
  }
  // The converged solution: the departure on 100x60 and two finer grids, extrapolated with the
  // observed order.
  const auto& d1 = departures.front();
  const auto d2 = sway_departure(200, 120, 0.005);
  const auto d3 = sway_departure(400, 240, 0.0025);
  const std::size_t outputs = std::min({d1.size(), d2.size(), d3.size()});
  std::vector<double> d12(outputs), d23(outputs), converged(outputs), linear(outputs);
  for (std::size_t n = 0; n < outputs; ++n) {
    d12[n] = d1[n] - d2[n];
    d23[n] = d2[n] - d3[n];
  }
  c.observed_order = std::log2(rms(d12) / rms(d23));
  const double factor = 1 / (std::pow(2.0, c.observed_order) - 1);
  for (std::size_t n = 0; n < outputs; ++n) {
    converged[n] = d3[n] - factor * d23[n];
    // The linear solution's RMS, the scale of every error, at the wall probe of 100x60.
    linear[n] = analysis::forced_sway_elevation(
        -0.5 * SwayCase::l + 0.015, double(n + 1) * SwayCase::dt_out, SwayCase::a,
        SwayCase::sway_frequency(), SwayCase::l, SwayCase::h, SwayCase::g);
  }
  c.converged_departure = rms(converged) / rms(linear);
  for (const auto& dir : interfoam_runs) {
    SwayRun run;
    departures.push_back(interfoam_departure(dir, outputs, run));
    c.runs.push_back(run);
  }
  // interFoam solves for the air too, which shifts the first mode (a heavier upper layer lowers
  // it): two runs differing only in the air density, extrapolated linearly to none.
  for (const auto& [dir_a, dir_b] : air_pairs) {
    SwayRun a, b;
    const auto da = interfoam_departure(dir_a, outputs, a),
               db = interfoam_departure(dir_b, outputs, b);
    if (a.ny != b.ny || a.nz != b.nz || a.air_density == b.air_density)
      throw std::runtime_error("--interfoam-air " + dir_a + " " + dir_b +
                               ": the two runs must share the grid and differ in the air density");
    std::vector<double> extrapolated(outputs);
    for (std::size_t n = 0; n < outputs; ++n)
      extrapolated[n] = da[n] - a.air_density * (db[n] - da[n]) / (b.air_density - a.air_density);
    a.solver = "interFoam* Co " + a.solver.substr(a.solver.rfind(' ') + 1);
    a.air_density = 0;
    a.cpu_seconds = std::min(a.cpu_seconds, b.cpu_seconds);
    a.steps = std::min(a.steps, b.steps);
    departures.push_back(extrapolated);
    c.runs.push_back(a);
  }
  // Each run against the converged solution at its own output times (every stride-th one).
  for (std::size_t r = 0; r < c.runs.size(); ++r) {
    const std::size_t stride = std::size_t(c.runs[r].output_stride);
    std::vector<double> error, own, scale;
    for (std::size_t m = 0; m < departures[r].size() && (m + 1) * stride <= outputs; ++m) {
      const std::size_t n = (m + 1) * stride - 1;
      error.push_back(departures[r][m] - converged[n]);
      own.push_back(departures[r][m]);
      scale.push_back(linear[n]);
    }
    c.runs[r].linear_error = rms(own) / rms(scale);
    c.runs[r].converged_error = rms(error) / rms(scale);
  }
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
  static bool table_built = false; // the first hemisphere pays for the table
  b.table_seconds = table_built ? 0.0 : timed([&] { hydro::wave_green_table(); });
  table_built = true;
  const panel::WaveTable<MemSpace> direct = hydro::direct_wave_rule();
  panel::ComplexMatrices<MemSpace> m{panel::DenseMatrix<MemSpace>("bench::sr", n, n),
                                     panel::DenseMatrix<MemSpace>("bench::si", n, n),
                                     panel::DenseMatrix<MemSpace>("bench::dr", n, n),
                                     panel::DenseMatrix<MemSpace>("bench::di", n, n)};
  panel::DenseMatrix<MemSpace> Sri("bench::S_rankine_image", n, n),
      Dri("bench::D_rankine_image", n, n);
  panel::assemble_rankine_image_matrices(panels, Sri, Dri);
  b.free_surface_seconds = timed([&] {
    panel::assemble_free_surface_matrices(panels, 1.0, panel::FiniteDepth{},
                                          hydro::wave_green_table(), Sri, Dri, m, n, n);
  });
  if (components) {
    b.direct_wave_seconds = timed([&] {
      panel::assemble_free_surface_matrices(panels, 1.0, panel::FiniteDepth{}, direct, Sri, Dri, m,
                                            n, n);
    });
    const Eigen::MatrixXcd A =
        Eigen::MatrixXcd::Random(n, n) + double(n) * Eigen::MatrixXcd::Identity(n, n);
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
  b.frequency_symmetric_gmres_seconds =
      timed([&] { symmetric_iterative.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
  const hydro::FrequencySolver finite_depth(hull, false, true, 3.0);
  b.frequency_depth_seconds =
      timed([&] { finite_depth.solve(std::sqrt(9.81), {0.0}, 1025, 9.81); });
  return b;
}

BenchReport run_slosh_benchmarks(bool quick, bool tanks_only, const std::string& only) {
  BenchReport report;
  report.threads = ExecSpace().concurrency();
  // Arrays well beyond the last-level cache (480 MB on the CI machine) for the DRAM figure.
  const long triad_doubles = quick ? 10'000'000 : 60'000'000;
  const int triad_repeats = quick ? 3 : 10;
  report.triad_gb_per_s = measure_triad_bandwidth(triad_doubles, triad_repeats);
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
      if (!only.empty() && (name + (mg ? "/mg" : "/jacobi")).find(only) == std::string::npos)
        continue;
      // This machine's memory bandwidth drifts by a quarter from one minute to the next: each
      // case is measured against the triad taken just before and just after it, the larger.
      const double triad_before = measure_triad_bandwidth(triad_doubles, triad_repeats);
      BenchResult r = run_case(name + (mg ? "/mg" : "/jacobi"), g, 0.01, steps, pc);
      r.triad_gb_per_s =
          std::max(triad_before, measure_triad_bandwidth(triad_doubles, triad_repeats));
      const double doubles_per_cell = modelled_doubles_per_cell(
          g, mg, r.pressure_iterations_per_step, r.preconditioner_rebuilds_per_step);
      const double bytes =
          sizeof(double) * double(g.nb) * g.cells_per_tank() * doubles_per_cell * r.steps;
      r.bandwidth_fraction = bytes / r.seconds / (r.triad_gb_per_s * 1e9);
      r.touched_bandwidth_fraction =
          r.bandwidth_fraction *
          modelled_doubles_per_cell(g, mg, r.pressure_iterations_per_step,
                                    r.preconditioner_rebuilds_per_step, r.liquid_share) /
          doubles_per_cell;
      // The fields of the step (about 20 doubles per cell with the ghost layers), as 3 arrays.
      const long field_doubles = 20L * g.nb * (g.nx + 2) * (g.ny + 2) * (g.nz + 2);
      r.working_set_triad_gb_per_s = measure_triad_bandwidth(
          field_doubles / 3, int(std::min(2000L, 400'000'000L / field_doubles)));
      r.working_set_bandwidth_fraction = bytes / r.seconds / (r.working_set_triad_gb_per_s * 1e9);
      // Where the multigrid step's time goes, from a second run timed launch by launch (the
      // callbacks cost a little; the figures above are from the run without them). Host only:
      // device launches return before their work is done.
      if (mg &&
          Kokkos::SpaceAccessibility<Kokkos::HostSpace, ExecSpace::memory_space>::accessible) {
        const BenchResult profiled = run_case(r.name, g, 0.01, steps, pc, true);
        const auto model = modelled_doubles_by_kernel(g, mg, profiled.pressure_iterations_per_step,
                                                      profiled.preconditioner_rebuilds_per_step);
        const auto touched = modelled_doubles_by_kernel(
            g, mg, profiled.pressure_iterations_per_step, profiled.preconditioner_rebuilds_per_step,
            profiled.liquid_share);
        const double cells = double(g.nb) * g.cells_per_tank();
        for (const auto& [label, total] : kernel_clock::totals) {
          KernelShare k;
          k.label = label;
          k.calls_per_step = double(total.second) / profiled.steps;
          k.seconds_per_step = total.first / profiled.steps;
          const auto doubles = model.find(label);
          if (doubles != model.end() && k.seconds_per_step > 0) {
            k.modelled_gb_per_s =
                sizeof(double) * cells * doubles->second / k.seconds_per_step / 1e9;
            k.bandwidth_fraction = k.modelled_gb_per_s / r.triad_gb_per_s;
            k.touched_bandwidth_fraction =
                k.bandwidth_fraction * touched.at(label) / doubles->second;
          }
          r.kernels.push_back(k);
        }
        std::sort(r.kernels.begin(), r.kernels.end(),
                  [](const KernelShare& a, const KernelShare& b) {
                    return a.seconds_per_step > b.seconds_per_step;
                  });
      }
      report.results.push_back(r);
    }
  }
  if (tanks_only || !only.empty())
    return report;
  report.batch = compare_batch(64, 80, 40, quick ? 5 : 100);
  if (!quick)
    report.peer = compare_with_peer();
  for (int divisions : quick ? std::vector<int>{10} : std::vector<int>{14, 26}) // 588, 2028 panels
    report.panel.push_back(benchmark_panels(divisions));
  return report;
}

std::string to_table(const BenchReport& r) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "backend %s, %d threads", io::default_backend().c_str(),
                r.threads);
  s << line;
  if (r.triad_gb_per_s > 0) {
    std::snprintf(line, sizeof line, ", triad bandwidth %.2f GB/s", r.triad_gb_per_s);
    s << line;
  }
  s << "\n";
  if (!r.results.empty())
    s << "case                        cells    steps  seconds  Mcell-updates/s  PCG it/step  triad "
         "GB/s  bw-fraction"
         "  touched (liquid)  (of the triad at the working set, GB/s)\n";
  for (const auto& b : r.results) {
    std::snprintf(
        line, sizeof line,
        "%-27s %-8ld %-6ld %-8.3f %-16.3f %-12.1f %-11.1f %-12.3f %.3f (%.3f)    %.3f (%.1f)\n",
        b.name.c_str(), long(b.nb) * b.nx * b.ny * b.nz, b.steps, b.seconds,
        b.cell_updates_per_second / 1e6, b.pressure_iterations_per_step, b.triad_gb_per_s,
        b.bandwidth_fraction, b.touched_bandwidth_fraction, b.liquid_share,
        b.working_set_bandwidth_fraction, b.working_set_triad_gb_per_s);
    s << line;
  }
  for (const auto& b : r.results) {
    if (b.kernels.empty())
      continue;
    double total = 0;
    for (const auto& k : b.kernels)
      total += k.seconds_per_step;
    std::snprintf(
        line, sizeof line,
        "%s kernel by kernel (a second run, timed per launch): %.1f us per step in kernels\n",
        b.name.c_str(), 1e6 * total);
    s << line;
    s << "  kernel                                   calls/step  us/step    share   model GB/s  of "
         "triad"
         "  touched\n";
    for (const auto& k : b.kernels) {
      char fraction[16] = "-", touched[16] = "-";
      if (k.modelled_gb_per_s > 0) {
        std::snprintf(fraction, sizeof fraction, "%.3f", k.bandwidth_fraction);
        std::snprintf(touched, sizeof touched, "%.3f", k.touched_bandwidth_fraction);
      }
      std::snprintf(line, sizeof line, "  %-40s %-11.2f %-10.1f %-7.3f %-11.1f %-9s %s\n",
                    k.label.c_str(), k.calls_per_step, 1e6 * k.seconds_per_step,
                    k.seconds_per_step / total, k.modelled_gb_per_s, fraction, touched);
      s << line;
    }
  }
  const auto& b = r.batch;
  std::snprintf(line, sizeof line,
                "batch: %d tanks of %dx%d, %ld steps: batched %.3f s, one by one %.3f s (%.1fx)\n",
                b.tanks, b.ny, b.nz, b.steps, b.batched_seconds, b.separate_seconds,
                b.batched_seconds > 0 ? b.separate_seconds / b.batched_seconds : 0.0);
  if (b.steps > 0)
    s << line;
  if (!r.peer.runs.empty()) {
    const auto& p = r.peer;
    std::snprintf(
        line, sizeof line,
        "peer (sway of docs/references.md §1, 10 s simulated): the converged solution departs from "
        "linear theory by %.2f %% (order %.2f from 100x60-400x240); errors over the first 3 "
        "periods; "
        "interFoam 100x60 in docs/references.md: %.1f s CPU, %.1f %% vs linear\n"
        "solver            grid      max dt  air kg/m3  steps   CPU s    vs linear %%  vs "
        "converged %%  %.1f s / CPU\n",
        100 * p.converged_departure, p.observed_order, p.reference_cpu_seconds,
        100 * p.reference_linear_error, p.reference_cpu_seconds);
    s << line;
    for (const auto& run : p.runs) {
      std::snprintf(line, sizeof line,
                    "%-17s %4dx%-4d %-7.3g %-10.3g %-7ld %-8.2f %-12.2f %-15.2f %.1fx\n",
                    run.solver.c_str(), run.ny, run.nz, run.max_dt, run.air_density, run.steps,
                    run.cpu_seconds, 100 * run.linear_error, 100 * run.converged_error,
                    p.reference_cpu_seconds / run.cpu_seconds);
      s << line;
    }
    for (const auto& run : p.runs)
      if (run.solver.rfind("interFoam*", 0) == 0) {
        s << "interFoam*: two interFoam runs differing only in the air density, extrapolated to "
             "none "
             "(the cost is the cheaper run's)\n";
        break;
      }
  }
  for (const auto& p : r.panel) {
    const double pairs = double(p.panels) * p.panels;
    std::snprintf(line, sizeof line,
                  "panels %d: Rankine assembly %.3f s (%.3g pairs/s), free-surface assembly %.3f s "
                  "(%.3g pairs/s; "
                  "direct wave part %.3f s, %.3g pairs/s), LU %.3f s, one frequency %.3f s by "
                  "symmetry, %.3f s whole, %.3f s whole by GMRES (%d iterations), "
                  "%.3f s by symmetry and GMRES, %.3f s by symmetry in depth 3 R%s\n",
                  p.panels, p.rankine_seconds, pairs / p.rankine_seconds, p.free_surface_seconds,
                  pairs / p.free_surface_seconds, p.direct_wave_seconds,
                  p.direct_wave_seconds > 0 ? pairs / p.direct_wave_seconds : 0.0, p.lu_seconds,
                  p.frequency_seconds, p.frequency_whole_seconds, p.frequency_gmres_seconds,
                  p.gmres_iterations, p.frequency_symmetric_gmres_seconds,
                  p.frequency_depth_seconds,
                  p.table_seconds > 0
                      ? (" (wave table built in " + std::to_string(p.table_seconds) + " s)").c_str()
                      : "");
    s << line;
  }
  return s.str();
}

std::string to_json(const BenchReport& r) {
  std::ostringstream s;
  s.precision(6);
  s << "{\n  \"backend\": \"" << io::default_backend() << "\",\n  \"threads\": " << r.threads
    << ",\n  \"triad_gb_per_s\": " << r.triad_gb_per_s << ",\n  \"results\": [\n";
  for (std::size_t n = 0; n < r.results.size(); ++n) {
    const auto& b = r.results[n];
    s << "    {\"name\": \"" << b.name << "\", \"nb\": " << b.nb << ", \"nx\": " << b.nx
      << ", \"ny\": " << b.ny << ", \"nz\": " << b.nz << ", \"steps\": " << b.steps
      << ", \"seconds\": " << b.seconds
      << ", \"cell_updates_per_second\": " << b.cell_updates_per_second
      << ", \"pressure_iterations_per_step\": " << b.pressure_iterations_per_step
      << ", \"preconditioner_rebuilds_per_step\": " << b.preconditioner_rebuilds_per_step
      << ", \"triad_gb_per_s\": " << b.triad_gb_per_s
      << ", \"bandwidth_fraction\": " << b.bandwidth_fraction
      << ", \"liquid_share\": " << b.liquid_share
      << ", \"touched_bandwidth_fraction\": " << b.touched_bandwidth_fraction
      << ", \"working_set_triad_gb_per_s\": " << b.working_set_triad_gb_per_s
      << ", \"working_set_bandwidth_fraction\": " << b.working_set_bandwidth_fraction
      << ", \"kernels\": [";
    for (std::size_t m = 0; m < b.kernels.size(); ++m) {
      const auto& k = b.kernels[m];
      s << (m ? ", " : "") << "{\"label\": \"" << k.label
        << "\", \"calls_per_step\": " << k.calls_per_step
        << ", \"seconds_per_step\": " << k.seconds_per_step
        << ", \"modelled_gb_per_s\": " << k.modelled_gb_per_s
        << ", \"bandwidth_fraction\": " << k.bandwidth_fraction
        << ", \"touched_bandwidth_fraction\": " << k.touched_bandwidth_fraction << "}";
    }
    s << "]}" << (n + 1 < r.results.size() ? "," : "") << "\n";
  }
  s << "  ],\n  \"batch\": {\"tanks\": " << r.batch.tanks << ", \"ny\": " << r.batch.ny
    << ", \"nz\": " << r.batch.nz << ", \"steps\": " << r.batch.steps
    << ", \"batched_seconds\": " << r.batch.batched_seconds
    << ", \"separate_seconds\": " << r.batch.separate_seconds << "},\n";
  s << "  \"peer\": {\"converged_departure\": " << r.peer.converged_departure
    << ", \"observed_order\": " << r.peer.observed_order << ", \"runs\": [";
  for (std::size_t k = 0; k < r.peer.runs.size(); ++k) {
    const auto& run = r.peer.runs[k];
    s << (k ? ", " : "") << "{\"solver\": \"" << run.solver << "\", \"ny\": " << run.ny
      << ", \"nz\": " << run.nz << ", \"max_dt\": " << run.max_dt
      << ", \"output_stride\": " << run.output_stride << ", \"air_density\": " << run.air_density
      << ", \"steps\": " << run.steps << ", \"cpu_seconds\": " << run.cpu_seconds
      << ", \"wall_seconds\": " << run.wall_seconds << ", \"linear_error\": " << run.linear_error
      << ", \"converged_error\": " << run.converged_error << "}";
  }
  s << "]},\n  \"panel\": [";
  for (std::size_t k = 0; k < r.panel.size(); ++k) {
    const auto& p = r.panel[k];
    s << (k ? ", " : "") << "{\"panels\": " << p.panels
      << ", \"rankine_seconds\": " << p.rankine_seconds
      << ", \"free_surface_seconds\": " << p.free_surface_seconds
      << ", \"direct_wave_seconds\": " << p.direct_wave_seconds
      << ", \"table_seconds\": " << p.table_seconds << ", \"lu_seconds\": " << p.lu_seconds
      << ", \"frequency_seconds\": " << p.frequency_seconds
      << ", \"frequency_whole_seconds\": " << p.frequency_whole_seconds
      << ", \"frequency_gmres_seconds\": " << p.frequency_gmres_seconds
      << ", \"gmres_iterations\": " << p.gmres_iterations
      << ", \"frequency_symmetric_gmres_seconds\": " << p.frequency_symmetric_gmres_seconds
      << ", \"frequency_depth_seconds\": " << p.frequency_depth_seconds << "}";
  }
  s << "]\n}\n";
  return s.str();
}

} // namespace shipslosh::bench
