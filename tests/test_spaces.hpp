// The execution spaces a kernel test runs on: every backend this Kokkos has enabled, for
// TEMPLATE_TEST_CASE(name, tags, SHIPSLOSH_TEST_SPACES). Catch2 names each instance after its
// space ("... - Kokkos::Serial"), so one backend's tests can be picked by name.
#pragma once

#include <Kokkos_Core.hpp>

#if defined(KOKKOS_ENABLE_SERIAL)
#define SHIPSLOSH_HAS_SERIAL 1
#else
#define SHIPSLOSH_HAS_SERIAL 0
#endif
#if defined(KOKKOS_ENABLE_OPENMP)
#define SHIPSLOSH_HAS_OPENMP 1
#else
#define SHIPSLOSH_HAS_OPENMP 0
#endif
#if defined(KOKKOS_ENABLE_CUDA)
#define SHIPSLOSH_HAS_CUDA 1
#else
#define SHIPSLOSH_HAS_CUDA 0
#endif

#if SHIPSLOSH_HAS_SERIAL && SHIPSLOSH_HAS_OPENMP && SHIPSLOSH_HAS_CUDA
#define SHIPSLOSH_TEST_SPACES Kokkos::Serial, Kokkos::OpenMP, Kokkos::Cuda
#elif SHIPSLOSH_HAS_SERIAL && SHIPSLOSH_HAS_OPENMP
#define SHIPSLOSH_TEST_SPACES Kokkos::Serial, Kokkos::OpenMP
#elif SHIPSLOSH_HAS_SERIAL && SHIPSLOSH_HAS_CUDA
#define SHIPSLOSH_TEST_SPACES Kokkos::Serial, Kokkos::Cuda
#elif SHIPSLOSH_HAS_OPENMP && SHIPSLOSH_HAS_CUDA
#define SHIPSLOSH_TEST_SPACES Kokkos::OpenMP, Kokkos::Cuda
#elif SHIPSLOSH_HAS_SERIAL
#define SHIPSLOSH_TEST_SPACES Kokkos::Serial
#elif SHIPSLOSH_HAS_OPENMP
#define SHIPSLOSH_TEST_SPACES Kokkos::OpenMP
#elif SHIPSLOSH_HAS_CUDA
#define SHIPSLOSH_TEST_SPACES Kokkos::Cuda
#else
#define SHIPSLOSH_TEST_SPACES Kokkos::DefaultExecutionSpace
#endif
