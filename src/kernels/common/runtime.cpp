#include "kernels/common/runtime.hpp"

#include "kernels/common/types.hpp"

#include <sstream>

#if defined(KOKKOS_ENABLE_CUDA)
#include <cuda_runtime_api.h>
#endif

namespace shipslosh {

KokkosSession::KokkosSession() { Kokkos::initialize(); }
KokkosSession::KokkosSession(int& argc, char** argv) { Kokkos::initialize(argc, argv); }
KokkosSession::~KokkosSession() { Kokkos::finalize(); }

std::string backend_name() { return ExecSpace::name(); }
int backend_concurrency() { return ExecSpace().concurrency(); }
void fence() { Kokkos::fence(); }

int device_count() {
#if defined(KOKKOS_ENABLE_CUDA)
  int count = 0;
  return cudaGetDeviceCount(&count) == cudaSuccess ? count : 0;
#else
  return 0;
#endif
}

std::string kokkos_version() {
  const int v = KOKKOS_VERSION;
  std::ostringstream s;
  s << v / 10000 << "." << (v / 100) % 100 << "." << v % 100;
  return s.str();
}

std::string enabled_backends() {
  std::string out;
#if defined(KOKKOS_ENABLE_CUDA)
  out += "Cuda ";
#endif
#if defined(KOKKOS_ENABLE_OPENMP)
  out += "OpenMP ";
#endif
#if defined(KOKKOS_ENABLE_THREADS)
  out += "Threads ";
#endif
#if defined(KOKKOS_ENABLE_SERIAL)
  out += "Serial ";
#endif
  if (!out.empty())
    out.pop_back();
  return out;
}

} // namespace shipslosh
