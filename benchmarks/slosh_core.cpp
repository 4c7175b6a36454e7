// Sloshing-core benchmark: cell updates per second on standard tanks and the triad memory
// bandwidth measured in the same run. `bench_slosh_core [--quick] [out.json]`.
#include "host/jobs/bench_job.hpp"

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <cstring>
#include <fstream>

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  bool quick = false;
  const char* json = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else json = argv[i];
  }
  const auto report = shipslosh::jobs::run_slosh_benchmarks(quick);
  std::printf("%s", shipslosh::jobs::to_table(report).c_str());
  if (json) std::ofstream(json) << shipslosh::jobs::to_json(report);
  return 0;
}
