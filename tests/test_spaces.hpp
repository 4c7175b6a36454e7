// The execution spaces a kernel test runs on: every enabled backend.
#pragma once

#include <Kokkos_Core.hpp>

#if defined(KOKKOS_ENABLE_SERIAL) && defined(KOKKOS_ENABLE_OPENMP)
#define SHIPSLOSH_TEST_SPACES Kokkos::Serial, Kokkos::OpenMP
#elif defined(KOKKOS_ENABLE_OPENMP)
#define SHIPSLOSH_TEST_SPACES Kokkos::OpenMP
#elif defined(KOKKOS_ENABLE_CUDA) && defined(KOKKOS_ENABLE_SERIAL)
#define SHIPSLOSH_TEST_SPACES Kokkos::Serial, Kokkos::Cuda
#else
#define SHIPSLOSH_TEST_SPACES Kokkos::DefaultExecutionSpace
#endif
