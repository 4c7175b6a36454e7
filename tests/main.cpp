// The one test main: Kokkos 3.4 prints an OpenMP warning on stdout at start-up, which
// breaks catch_discover_tests' parsing of the test list, so warnings are off while listing.
#include "kernels/common/runtime.hpp"

#include <catch2/catch_session.hpp>

#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strncmp(argv[i], "--list", 6) == 0)
      setenv("KOKKOS_DISABLE_WARNINGS", "1", 1);
  if (std::getenv("OMP_PROC_BIND") == nullptr)
    setenv("OMP_PROC_BIND", "false", 1);
  shipslosh::KokkosSession kokkos(argc, argv);
  return Catch::Session().run(argc, argv);
}
