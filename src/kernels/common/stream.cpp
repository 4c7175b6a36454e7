#include "kernels/common/stream.hpp"

#include "kernels/common/types.hpp"

#include <algorithm>
#include <chrono>

namespace shipslosh {

double measure_triad_bandwidth(long n, int repeats) {
  Kokkos::View<Real*, MemSpace> a("stream::a", n), b("stream::b", n), c("stream::c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  const Real s = 0.5;
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    Kokkos::fence();
    const auto t0 = std::chrono::steady_clock::now();
    Kokkos::parallel_for(
        "stream::triad", Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<long>>(0, n),
        KOKKOS_LAMBDA(const long i) { a(i) = b(i) + s * c(i); });
    Kokkos::fence();
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return 3.0 * sizeof(Real) * double(n) / best / 1e9;
}

} // namespace shipslosh
