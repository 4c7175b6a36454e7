// What the kernels' host-facing headers share with host code, without Kokkos: the real type and
// the qualifier of a small function callable on the host and in kernels. Host code (src/host)
// includes only headers built on this one, so that it compiles with the host compiler alone
// even where Kokkos targets CUDA (docs/architecture.md, "Two compilers").
#pragma once

namespace shipslosh {
using Real = double;
} // namespace shipslosh

#if defined(__CUDACC__)
#define SHIPSLOSH_INLINE __host__ __device__ inline
#else
#define SHIPSLOSH_INLINE inline
#endif
