// Panel-method benchmark (issue 4's figures of merit): on floating hemispheres of 588, 2028 and
// 3888 panels at ka = 1, the Rankine and wave parts' pair rates, the LU, and one whole frequency
// (six modes, one heading) solved by symmetry (LU or GMRES), as one system (LU or GMRES), and by
// symmetry in water three radii deep. The direct wave part
// and the random-matrix LU are skipped at 3888 panels (minutes). `bench_panel_method [out.json]`.
#include "host/jobs/bench_job.hpp"
#include "kernels/common/types.hpp"

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  shipslosh::jobs::BenchReport report;
  report.threads = shipslosh::ExecSpace().concurrency();
  for (int divisions : {14, 26, 36}) report.panel.push_back(shipslosh::jobs::benchmark_panels(divisions, divisions < 36));
  std::printf("%s", shipslosh::jobs::to_table(report).c_str());
  if (argc > 1) std::ofstream(argv[1]) << shipslosh::jobs::to_json(report);
  return 0;
}
