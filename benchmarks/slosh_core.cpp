// Sloshing-core benchmark: cell updates per second on standard tanks and the triad memory
// bandwidth measured in the same run.
//   bench_slosh_core [--quick] [--tanks | --only NAME | --peer [--interfoam DIR]...
//   [--interfoam-air DIR_A DIR_B]...] [out.json]
// --tanks runs only the three standard tanks (with the triad bandwidth); --only NAME only the
// tank cases whose name contains NAME ("64^3/mg", "400x200");
// --peer runs only the interFoam comparison (e.g. with OMP_NUM_THREADS=1, as interFoam runs),
// measuring each interFoam run DIR of benchmarks/peer/interfoam_sway.sh against the same
// converged solution; --interfoam-air: two runs differing only in the air density, extrapolated
// to none.
#include "harness/bench_harness.hpp"

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  bool quick = false, peer_only = false, tanks_only = false;
  const char* json = nullptr;
  std::string only;
  std::vector<std::string> interfoam_runs;
  std::vector<std::pair<std::string, std::string>> air_pairs;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else if (std::strcmp(argv[i], "--tanks") == 0)
      tanks_only = true;
    else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc)
      only = argv[++i];
    else if (std::strcmp(argv[i], "--peer") == 0)
      peer_only = true;
    else if (std::strcmp(argv[i], "--interfoam") == 0 && i + 1 < argc)
      interfoam_runs.push_back(argv[++i]);
    else if (std::strcmp(argv[i], "--interfoam-air") == 0 && i + 2 < argc) {
      air_pairs.emplace_back(argv[i + 1], argv[i + 2]);
      i += 2;
    } else
      json = argv[i];
  }
  shipslosh::bench::BenchReport report;
  try {
    if (peer_only) {
      report.threads = Kokkos::DefaultExecutionSpace().concurrency();
      report.peer = shipslosh::bench::compare_with_peer(interfoam_runs, air_pairs);
    } else {
      report = shipslosh::bench::run_slosh_benchmarks(quick, tanks_only, only);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_slosh_core: %s\n", e.what());
    return 1;
  }
  std::printf("%s", shipslosh::bench::to_table(report).c_str());
  if (json)
    std::ofstream(json) << shipslosh::bench::to_json(report);
  return 0;
}
