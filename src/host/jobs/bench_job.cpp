#include "host/jobs/bench_job.hpp"

#include "host/jobs/run_info.hpp"
#include "kernels/common/stream.hpp"
#include "kernels/slosh/solver.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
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

}  // namespace

BenchReport run_slosh_benchmarks(bool quick) {
  BenchReport report;
  report.threads = ExecSpace().concurrency();
  // Arrays well beyond the last-level cache (480 MB on the CI machine) for the DRAM figure.
  report.triad_gb_per_s = measure_triad_bandwidth(quick ? 10'000'000 : 60'000'000, quick ? 3 : 10);
  const long steps = quick ? 20 : 400;
  std::vector<std::pair<std::string, slosh::GridShape>> cases = {
      {"2d_tank_100x60", {1, 1, 100, 60, 0.1, 1.0, 0.6}},
      {"3d_tank_48x48x32", {1, 48, 48, 32, 1.0, 1.0, 0.6}},
      {"batch16_2d_50x30", {16, 1, 50, 30, 0.1, 1.0, 0.6}},
  };
  for (auto& [name, g] : cases) {
    for (auto pc : {slosh::Preconditioner::multigrid, slosh::Preconditioner::jacobi}) {
      const bool mg = pc == slosh::Preconditioner::multigrid;
      BenchResult r = run_case(name + (mg ? "/mg" : "/jacobi"), g, 0.01, steps, pc);
      // Memory model (doubles moved per cell): a Jacobi-PCG iteration reads 7 coefficients and
      // 5 vectors and writes 4 (16); a multigrid-PCG iteration adds the V-cycle, dominated by
      // 8 red-black sweeps and a residual on the fine level, 8 doubles each (about 90 in all);
      // the rest of the step (predictor, assembly, projection, extension, 3 VOF sweeps) about 60.
      const double per_iteration = mg ? 90.0 : 16.0;
      const double bytes = sizeof(double) * double(g.nb) * g.cells_per_tank() *
                           (per_iteration * r.pressure_iterations_per_step + 60.0) * r.steps;
      r.bandwidth_fraction = bytes / r.seconds / (report.triad_gb_per_s * 1e9);
      report.results.push_back(r);
    }
  }
  return report;
}

std::string to_table(const BenchReport& r) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line, "backend %s, %d threads, triad bandwidth %.2f GB/s\n",
                default_backend().c_str(), r.threads, r.triad_gb_per_s);
  s << line;
  s << "case                        cells    steps  seconds  Mcell-updates/s  PCG it/step  bw-fraction\n";
  for (const auto& b : r.results) {
    std::snprintf(line, sizeof line, "%-27s %-8ld %-6ld %-8.3f %-16.3f %-12.1f %.3f\n",
                  b.name.c_str(), long(b.nb) * b.nx * b.ny * b.nz, b.steps, b.seconds,
                  b.cell_updates_per_second / 1e6, b.pressure_iterations_per_step,
                  b.bandwidth_fraction);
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
      << "}" << (n + 1 < r.results.size() ? "," : "") << "\n";
  }
  s << "  ]\n}\n";
  return s.str();
}

}  // namespace shipslosh::jobs
