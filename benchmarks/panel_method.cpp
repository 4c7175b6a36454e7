// Panel-method benchmark (the figures of merit of docs/benchmarks.md): on floating hemispheres of
// 588, 2028 and 3888 panels at ka = 1, the Rankine and wave parts' pair rates, the LU, and one
// whole frequency (six modes, one heading) solved by symmetry (LU or GMRES), as one system (LU or
// GMRES), and by symmetry in water three radii deep. The direct wave part and the random-matrix LU
// are skipped at 3888 panels (minutes). `bench_panel_method [out.json]`.
#include "harness/bench_harness.hpp"
#include "kernels/common/types.hpp"

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  shipslosh::bench::BenchReport report;
  report.threads = shipslosh::ExecSpace().concurrency();
  for (int divisions : {14, 26, 36})
    report.panel.push_back(shipslosh::bench::benchmark_panels(divisions, divisions < 36));
  std::printf("%s", shipslosh::bench::to_table(report).c_str());
  if (argc > 1)
    std::ofstream(argv[1]) << shipslosh::bench::to_json(report);
  return 0;
}
