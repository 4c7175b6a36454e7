// The sloshing-core benchmark: cell updates per second on standard tanks, against the memory
// bandwidth measured in the same run. Used by `shipslosh bench` and benchmarks/.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace shipslosh::bench {

// One kernel's share of a step: its time (Kokkos tools launch callbacks, host backends) and the
// bytes its memory model moves (bench_harness.cpp), over the triad bandwidth.
struct KernelShare {
  std::string label;
  double calls_per_step = 0;
  double seconds_per_step = 0;
  double modelled_gb_per_s = 0;          // 0: no model (small or per-tank kernels)
  double bandwidth_fraction = 0;         // of the DRAM triad
  double touched_bandwidth_fraction = 0; // the same, the bytes it touches (liquid_share)
};

struct BenchResult {
  std::string name;
  int nb = 1, nx = 1, ny = 1, nz = 1;
  long steps = 0;
  double seconds = 0;
  double cell_updates_per_second = 0;
  double pressure_iterations_per_step = 0;
  double preconditioner_rebuilds_per_step = 0; // multigrid coarse hierarchies built per step
  // Bytes the step moves by its memory model (bench_harness.cpp), divided by time, over the triad
  // bandwidth: from memory (arrays far beyond the last-level cache) and at the case's own working
  // set (arrays as large as its fields, which stay in cache for the smaller tanks).
  double bandwidth_fraction = 0;
  double triad_gb_per_s = 0; // DRAM triad around this case (the larger of before and after)
  double working_set_triad_gb_per_s = 0;
  double working_set_bandwidth_fraction = 0;
  // Liquid cells over all cells at the end of the run, and bandwidth_fraction with the bytes the
  // kernels touch: in the gas above each column's liquid several kernels do less
  // (bench_harness.cpp).
  double liquid_share = 1;
  double touched_bandwidth_fraction = 0;
  std::vector<KernelShare> kernels; // multigrid cases, from a second run timed per kernel
};

// 64 small tanks advanced as one batch against the same tanks advanced one by one.
struct BatchComparison {
  int tanks = 0, ny = 0, nz = 0;
  long steps = 0;
  double batched_seconds = 0, separate_seconds = 0;
};

// One run of the interFoam job of docs/references.md §1 (the sway case, 10 s simulated): its
// cost and the accuracy of its antisymmetric wall elevation over the first 3 periods, RMS over the
// RMS of the linear solution.
struct SwayRun {
  std::string solver; // "shipslosh", "interFoam Co C" (its maxCo), "interFoam* Co C" (extrapolated
                      // to no air)
  int ny = 0, nz = 0;
  double air_density = 0; // interFoam's upper phase [kg/m^3]; shipslosh has none
  long steps = 0;
  double cpu_seconds = 0, wall_seconds = 0;
  double max_dt = 0;          // largest step [s] (shipslosh's max_dt, interFoam's maxDeltaT)
  int output_stride = 1;      // the series is sampled every this many 10 ms intervals
  double linear_error = 0;    // against linear theory
  double converged_error = 0; // against the converged solution of the nonlinear problem
};

// shipslosh on the interFoam grid and coarser ones, and the interFoam runs given to it, all
// measured against the converged solution: Richardson extrapolation of shipslosh's departure from
// linear theory over 100x60, 200x120 and 400x240 (the step refined with the cells).
struct PeerComparison {
  std::vector<SwayRun> runs; // shipslosh, finest first, then interFoam as given
  double observed_order = 0;
  double converged_departure = 0; // of the converged solution from linear theory
  // interFoam 100x60 as docs/references.md records it (same machine): CPU time, error vs linear
  // theory.
  double reference_cpu_seconds = 36.6, reference_linear_error = 0.003;
};

// The panel method on a floating hemisphere (cubed layout) at one frequency (ka = 1).
struct PanelBenchmark {
  int panels = 0;
  double rankine_seconds = 0;      // exact Rankine + image assembly (infinite-frequency kernel)
  double free_surface_seconds = 0; // the full Green function's assembly, wave part tabulated
  double direct_wave_seconds = 0;  // the same with every wave part by the direct 48-point rule
  double table_seconds = 0;        // building the wave part's table (once per process)
  double lu_seconds = 0;           // complex LU of the N x N system (Eigen, host)
  double frequency_seconds = 0;    // one frequency: assembly, LU, 6 modes, 1 heading, by symmetry
  double frequency_whole_seconds = 0; // the same solved as one system (symmetry not used)
  double frequency_gmres_seconds = 0; // one system, by GMRES on the device (residual 1e-10)
  int gmres_iterations = 0;           // the most any right-hand side needed
  double frequency_symmetric_gmres_seconds = 0; // by symmetry, each system by GMRES
  double frequency_depth_seconds = 0;           // by symmetry (LU), in water 3 radii deep
};

// The panel method on a floating hemisphere of 3 m^2 panels (cubed layout) at ka = 1; the direct
// wave part and the LU of random matrices only with `components` (they grow as N^2 and N^3).
PanelBenchmark benchmark_panels(int divisions, bool components = true);

struct BenchReport {
  double triad_gb_per_s = 0;
  int threads = 1;
  std::vector<BenchResult> results;
  BatchComparison batch;
  PeerComparison peer;
  std::vector<PanelBenchmark> panel;
};

// `quick` runs fewer steps (for tests and CI); `tanks_only` stops after the three standard tanks
// (no batch, peer or panel runs: the loop of tuning the sloshing core).
// only: run just the tank cases whose name ("3d_tank_64^3/mg", ...) contains it (implies tanks
// only); empty runs every case.
BenchReport run_slosh_benchmarks(bool quick, bool tanks_only = false, const std::string& only = "");
// The interFoam comparison (docs/references.md §1), with the converged solution. Each of
// `interfoam_runs` is a directory written by benchmarks/peer/interfoam_sway.sh; each of
// `air_pairs`, two such runs differing only in the air density, is also extrapolated to no air.
PeerComparison
compare_with_peer(const std::vector<std::string>& interfoam_runs = {},
                  const std::vector<std::pair<std::string, std::string>>& air_pairs = {});
std::string to_json(const BenchReport& r);
std::string to_table(const BenchReport& r);

} // namespace shipslosh::bench
