// The sloshing step's kernels one at a time, each repeated on one frozen, developed state: the
// loop of tuning a kernel (bench_slosh_core's whole-step figures move by a quarter from one
// minute to the next on a shared machine; a kernel timed many times in a row, the fastest and
// the median, does not).
//   bench_slosh_kernels [nx ny nz [repeats]]     (default 64 64 64, 40)
// With each kernel it prints the cores' clock, timed just after it on chains of dependent
// integer adds (one per cycle) on every thread at once: on a shared machine the cycles a core
// gets change from one minute to the next. Run under
// `valgrind --tool=callgrind --instr-atstart=no` it times nothing and counts the instructions of
// one call of each kernel instead, a callgrind dump per kernel named after it:
// benchmarks/kernel_ipc.py turns the two runs into instructions per cycle.
// Every kernel here is idempotent on the state it is given (it writes only what it does not
// read), so repeating it measures it without changing what it works on. They run in an order
// that keeps the state the solver's: the projection first (from the step's own predicted
// velocity and potential: it recomputes the same velocity), the predictor and the assembly
// last (they overwrite the predicted velocity and the potential's start), then the pressure solve
// from the start the assembly writes, and the V-cycle on the residual it leaves.
#include "kernels/slosh/free_surface.hpp"
#include "kernels/slosh/loads.hpp"
#include "kernels/slosh/momentum.hpp"
#include "kernels/slosh/pressure.hpp"
#include "kernels/slosh/solver.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define SHIPSLOSH_CALLGRIND 1
#else
#define SHIPSLOSH_CALLGRIND 0
#endif

namespace {

using namespace shipslosh;
using namespace shipslosh::slosh;

struct Timing {
  double fastest = 0, median = 0; // seconds per call
};

Timing time_repeated(int repeats, const std::function<void()>& kernel) {
  kernel(); // first touch of whatever it writes
  Kokkos::fence();
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    kernel();
    Kokkos::fence();
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return {seconds.front(), seconds[seconds.size() / 2]};
}

// The cores' clock in GHz: each thread runs chains of dependent adds, which retire one per
// cycle on any out-of-order core (the empty asm keeps the compiler from folding a chain), all
// threads at once as the kernels run. Each thread's fastest of its windows, like the fastest
// repeat of a kernel (a shared machine's cores lose cycles now and then); the slowest thread's.
double core_clock_ghz(int threads) {
  constexpr long adds = 5'000'000;
  constexpr int windows = 20;
  std::vector<double> fastest(threads, 1e30);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&fastest, t] {
      for (int w = 0; w < windows; ++w) {
        unsigned long chain = 0;
        const auto start = std::chrono::steady_clock::now();
        for (long n = 0; n < adds; ++n) {
          chain += 1;
          asm volatile("" : "+r"(chain));
        }
        const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
        fastest[t] = std::min(fastest[t], seconds.count());
      }
    });
  }
  for (auto& thread : pool)
    thread.join();
  return 1e-9 * adds / *std::max_element(fastest.begin(), fastest.end());
}

#if SHIPSLOSH_CALLGRIND
// One call of the kernel, after a first one, counted by callgrind and dumped under its name.
void count_instructions(const std::string& name, const std::function<void()>& kernel) {
  kernel();
  Kokkos::fence();
  CALLGRIND_START_INSTRUMENTATION;
  CALLGRIND_ZERO_STATS;
  kernel();
  Kokkos::fence();
  CALLGRIND_DUMP_STATS_AT(name.c_str());
  CALLGRIND_STOP_INSTRUMENTATION;
}
#endif

} // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  const int nx = argc > 3 ? std::atoi(argv[1]) : 64, ny = argc > 3 ? std::atoi(argv[2]) : 64;
  const int nz = argc > 3 ? std::atoi(argv[3]) : 64;
  const int repeats = argc > 4 ? std::atoi(argv[4]) : 40;
  if (nx < 1 || ny < 1 || nz < 2 || repeats < 1) {
    std::fprintf(stderr, "usage: bench_slosh_kernels [nx ny nz [repeats]]\n");
    return 1;
  }
  // The state of bench_slosh_core's tanks: half full, a lateral forcing near the first mode.
  GridShape g{1, nx, ny, nz, nx > 1 ? 1.0 : 0.1, 1.0, nx > 1 ? 1.0 : 0.6};
  FluidParameters fluid{1000, 0};
  PressureSolverSettings pressure;
  pressure.tolerance = 1e-10;
  TimeStepSettings stepping;
  stepping.max_dt = 2e-3;
  SloshSolver<ExecSpace> solver(g, fluid, pressure, stepping);
  std::vector<TankKinematics> kin(g.nb);
  solver.fill(std::vector<Real>(g.nb, 0.5 * g.lz), kin);
  const double k1 = M_PI / g.ly, omega = std::sqrt(9.81 * k1 * std::tanh(k1 * 0.5 * g.lz));
  auto at = [&](double t, std::vector<TankKinematics>& out) {
    out.assign(g.nb, TankKinematics{});
    for (auto& k : out)
      k.apparent_gravity[1] = -0.01 * 9.81 * std::sin(omega * t);
  };
  // Half a second of forcing: a moving surface, past the start from rest.
  const double dt = 2e-3;
  for (int n = 0; n < 250; ++n)
    solver.advance(n * dt, dt, at);
  Kokkos::fence();

  const SloshFields<ExecSpace::memory_space>& s = solver.fields();
  BatchArray<ExecSpace::memory_space> loads("bench::loads", g.nb, load::count);
  struct Row {
    std::string name;
    std::function<void()> kernel;
  };
  // Each kernel reads the tank's sub-step (its dt and pressure start) beside its kinematics, as
  // the last step of the forcing left them. The pressure solve from the same start every time:
  // the assembly writes the start (from the last pressures) and the system; its own time is the row
  // above it. Each solve rebuilds the coarse levels, as one in rebuild_every of the step's solves
  // does (comparable with the rows of sessions before 19, which rebuilt them for every solve).
  MultigridPreconditioner<ExecSpace> multigrid(g, pressure.multigrid);
  int solve_iterations = 0;
  auto solve = [&] {
    multigrid.invalidate();
    assemble_poisson<ExecSpace>(g, s.flow, s.surface, s.pressure_solve, s.geometry, s.batch,
                                s.pressure_solve.poisson_scalars);
    solve_iterations =
        solve_poisson_pcg<ExecSpace>(g, s.surface, s.pressure_solve, s.batch,
                                     s.pressure_solve.poisson_scalars, pressure, &multigrid)
            .iterations;
  };
  const std::vector<Row> rows = {
      {"stable_dt (the sweeps' rates)", [&] { solver.stable_dt(); }},
      {"classify", [&] { classify_cells<ExecSpace>(g, s.surface); }},
      {"project + extend",
       [&] {
         project_velocity<ExecSpace>(g, s.flow, s.surface, s.pressure_solve, s.geometry, s.batch);
         extend_velocity<ExecSpace>(g, s.flow, s.surface, s.batch, stepping.extension_passes);
       }},
      {"vof sweep x",
       [&] {
         advect_fraction_sweep<ExecSpace>(g, s.flow, s.surface, s.geometry, s.batch, 0,
                                          s.surface.fraction, s.surface.fraction_start);
       }},
      {"vof sweep y",
       [&] {
         advect_fraction_sweep<ExecSpace>(g, s.flow, s.surface, s.geometry, s.batch, 1,
                                          s.surface.fraction, s.surface.fraction_start);
       }},
      {"vof sweep z",
       [&] {
         advect_fraction_sweep<ExecSpace>(g, s.flow, s.surface, s.geometry, s.batch, 2,
                                          s.surface.fraction, s.surface.fraction_start);
       }},
      {"loads",
       [&] {
         compute_loads<ExecSpace>(g, s.flow, s.surface, s.pressure_solve, s.geometry, s.batch,
                                  fluid, loads);
       }},
      {"predict (all components)",
       [&] { predict_velocity<ExecSpace>(g, s.flow, s.surface, s.geometry, s.batch, fluid); }},
      {"predict, first-order upwind",
       [&] {
         predict_velocity<ExecSpace>(g, s.flow, s.surface, s.geometry, s.batch, fluid,
                                     Advection::upwind);
       }},
      {"assemble (links, cells, counts)",
       [&] {
         assemble_poisson<ExecSpace>(g, s.flow, s.surface, s.pressure_solve, s.geometry, s.batch,
                                     s.pressure_solve.poisson_scalars);
       }},
      {"assemble + multigrid-PCG solve", solve},
      {"multigrid V-cycle (launched)",
       [&] { multigrid.apply(s.pressure_solve.res, s.pressure_solve.zvec); }},
  };
  const auto skipped = [&](const Row& row) {
    return (row.name == "vof sweep x" && nx == 1) || (row.name == "vof sweep y" && ny == 1);
  };
#if SHIPSLOSH_CALLGRIND
  if (RUNNING_ON_VALGRIND) {
    std::printf("%d x %d x %d cells, %d threads; one call of each kernel counted by callgrind\n",
                nx, ny, nz, ExecSpace().concurrency());
    for (const Row& row : rows) {
      if (!skipped(row))
        count_instructions(row.name, row.kernel);
    }
    return 0;
  }
#endif
  const int threads = ExecSpace().concurrency();
  std::printf("%d x %d x %d cells, %d threads, %d repeats; microseconds per call\n", nx, ny, nz,
              threads, repeats);
  std::printf("  %-34s %10s %10s %10s\n", "kernel", "fastest", "median", "clock GHz");
  for (const Row& row : rows) {
    if (skipped(row))
      continue;
    const Timing t = time_repeated(repeats, row.kernel);
    std::printf("  %-34s %10.1f %10.1f %10.3f\n", row.name.c_str(), 1e6 * t.fastest, 1e6 * t.median,
                core_clock_ghz(threads));
  }
  std::printf("  (the solve: %d PCG iterations from the last pressure)\n", solve_iterations);
  return 0;
}
