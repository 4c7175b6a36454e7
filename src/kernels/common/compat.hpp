// The one place where Kokkos 3.4 and 4.x differ for shipslosh: the code is written in
// their common subset. Every version test lives here; code elsewhere uses only these names.
#pragma once

#include <Kokkos_Core.hpp>

#include <cstdio>
#include <limits>

namespace shipslosh {

namespace kmath {
#if KOKKOS_VERSION >= 30700
using Kokkos::atan2;
using Kokkos::cos;
using Kokkos::exp;
using Kokkos::isfinite;
using Kokkos::log;
using Kokkos::sin;
using Kokkos::sqrt;
using Kokkos::tanh;
#else
using Kokkos::Experimental::atan2;
using Kokkos::Experimental::cos;
using Kokkos::Experimental::exp;
using Kokkos::Experimental::isfinite;
using Kokkos::Experimental::log;
using Kokkos::Experimental::sin;
using Kokkos::Experimental::sqrt;
using Kokkos::Experimental::tanh;
#endif
// |x| for reals, identical on every version and device.
template <class T> KOKKOS_INLINE_FUNCTION T abs(T x) { return x < T(0) ? -x : x; }
} // namespace kmath

template <class T> KOKKOS_INLINE_FUNCTION T kmin(T a, T b) { return a < b ? a : b; }
template <class T> KOKKOS_INLINE_FUNCTION T kmax(T a, T b) { return a < b ? b : a; }
template <class T> KOKKOS_INLINE_FUNCTION T kclamp(T v, T lo, T hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

constexpr double pi = 3.14159265358979323846;
// A constant, so kernels on every backend can use it.
constexpr double infinity = std::numeric_limits<double>::infinity();

// Nested profiling regions, visible in Kokkos tools.
class ProfilingRegion {
public:
  explicit ProfilingRegion(const char* name) { Kokkos::Profiling::pushRegion(name); }
  ~ProfilingRegion() { Kokkos::Profiling::popRegion(); }
  ProfilingRegion(const ProfilingRegion&) = delete;
  ProfilingRegion& operator=(const ProfilingRegion&) = delete;
};

} // namespace shipslosh

#if KOKKOS_VERSION >= 40200
#define SHIPSLOSH_DEVICE_PRINTF(...) Kokkos::printf(__VA_ARGS__)
#else
#define SHIPSLOSH_DEVICE_PRINTF(...) printf(__VA_ARGS__)
#endif

// Device-side fatal error: print where, then abort through Kokkos (works on host and device).
#define SHIPSLOSH_DEVICE_REQUIRE(cond, msg)                                                        \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      SHIPSLOSH_DEVICE_PRINTF("shipslosh: %s (%s:%d)\n", msg, __FILE__, __LINE__);                 \
      Kokkos::abort(msg);                                                                          \
    }                                                                                              \
  } while (0)
