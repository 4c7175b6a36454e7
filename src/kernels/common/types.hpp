// Basic types shared by every kernel: the real type, the execution and memory spaces, and the
// rank-named View aliases with their layouts spelled out.
#pragma once

#include <Kokkos_Core.hpp>

namespace shipslosh {

using Real = double;
// The space every job runs on: Kokkos' default, or Serial when configured with
// SHIPSLOSH_SERIAL=ON (the `serial` preset) for reference runs and debugging.
#if defined(SHIPSLOSH_USE_SERIAL)
using ExecSpace = Kokkos::Serial;
#else
using ExecSpace = Kokkos::DefaultExecutionSpace;
#endif
using MemSpace = ExecSpace::memory_space;
using HostSpace = Kokkos::HostSpace;

// Grid fields: (batch, i, j, k) with one ghost layer on each side of i, j, k.
template <class Space = MemSpace>
using GridField = Kokkos::View<Real****, Kokkos::LayoutRight, Space>;
template <class Space = MemSpace>
using GridFlags = Kokkos::View<unsigned char****, Kokkos::LayoutRight, Space>;
// Small per-batch arrays (batch, component).
template <class Space = MemSpace>
using BatchArray = Kokkos::View<Real**, Kokkos::LayoutRight, Space>;
template <class Space = MemSpace> using Vector = Kokkos::View<Real*, Space>;

struct Vec3 {
  Real x = 0, y = 0, z = 0;
};

KOKKOS_INLINE_FUNCTION Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
KOKKOS_INLINE_FUNCTION Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
KOKKOS_INLINE_FUNCTION Vec3 operator*(Real s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
KOKKOS_INLINE_FUNCTION Real dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
KOKKOS_INLINE_FUNCTION Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// Component `axis` (0, 1, 2) of v, and the vector s e_axis.
KOKKOS_INLINE_FUNCTION Real component(Vec3 v, int axis) {
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}
KOKKOS_INLINE_FUNCTION Vec3 along_axis(int axis, Real s) {
  return {axis == 0 ? s : Real(0), axis == 1 ? s : Real(0), axis == 2 ? s : Real(0)};
}

} // namespace shipslosh
