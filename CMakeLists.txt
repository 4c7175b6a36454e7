cmake_minimum_required(VERSION 3.20)
project(shipslosh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHIPSLOSH_WERROR "Treat warnings as errors" OFF)
option(SHIPSLOSH_BUILD_TESTS "Build the Catch2 tests" ON)
option(SHIPSLOSH_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(SHIPSLOSH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

# Any Kokkos >= 3.4 (scripts/setup.sh builds 3.4.01 into .deps/kokkos; users may bring 4.x).
if(NOT Kokkos_ROOT AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/.deps/kokkos")
  set(Kokkos_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.deps/kokkos")
endif()
find_package(Kokkos 3.4 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG QUIET)

option(SHIPSLOSH_REQUIRE_CUDA "Fail configuration unless Kokkos has the CUDA backend" OFF)
if(SHIPSLOSH_REQUIRE_CUDA)
  kokkos_check(DEVICES Cuda)
  if(Kokkos_VERSION VERSION_LESS 4.1)
    kokkos_check(OPTIONS CUDA_LAMBDA)
  endif()
endif()
message(STATUS "shipslosh: Kokkos ${Kokkos_VERSION}, devices: ${Kokkos_DEVICES}")

add_library(shipslosh_warnings INTERFACE)
target_compile_options(shipslosh_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>
  $<$<AND:$<BOOL:${SHIPSLOSH_WERROR}>,$<CXX_COMPILER_ID:GNU,Clang>>:-Werror>)
if(SHIPSLOSH_SANITIZE)
  target_compile_options(shipslosh_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(shipslosh_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
if(SHIPSLOSH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHIPSLOSH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
