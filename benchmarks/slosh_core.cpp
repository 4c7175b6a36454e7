// Sloshing-core benchmark: cell updates per second on standard tanks and the triad memory
// bandwidth measured in the same run. `bench_slosh_core [--quick | --peer] [out.json]`; --peer
// runs only the interFoam comparison (e.g. with OMP_NUM_THREADS=1, as interFoam was timed).
#include "host/jobs/bench_job.hpp"

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  bool quick = false, peer_only = false;
  const char* json = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--peer") == 0) peer_only = true;
    else json = argv[i];
  }
  shipslosh::jobs::BenchReport report;
  if (peer_only) {
    report.threads = Kokkos::DefaultExecutionSpace().concurrency();
    report.peer = shipslosh::jobs::compare_with_peer();
  } else {
    report = shipslosh::jobs::run_slosh_benchmarks(quick);
  }
  std::printf("%s", shipslosh::jobs::to_table(report).c_str());
  if (json) std::ofstream(json) << shipslosh::jobs::to_json(report);
  return 0;
}
