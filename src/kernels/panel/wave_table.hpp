// The wave part's integral F(X, Y) (green_wave.hpp) tabulated once per process and interpolated,
// instead of 48 exponential integrals per panel pair. What is tabulated is smooth: the two
// remainders the direct rule integrates,
//   regular   = F + ln((|Y| + r)/2),     regular_x = dF/dX + (1 - |Y|/r)/X,   r = sqrt(X^2 + Y^2),
// the closed-form singular parts being added back exactly (as wave_integral does), and dF/dY = F +
// 1/r. Two grids: near the origin, where the remainders go as rho ln rho, a log-polar one (s = ln
// r, a = atan2(X, -Y)) on which they are smooth; elsewhere a Cartesian one. 4 x 4-point Lagrange
// interpolation on both (error ~ 0.023 h^4 f''''); outside both (r below the polar grid, X or -Y
// beyond the Cartesian one) the direct rule. F is even in X, so regular is even and regular_x odd:
// the grids' ghost nodes at X < 0 come from that.
#pragma once

#include "kernels/common/compat.hpp"
#include "kernels/common/types.hpp"
#include "kernels/panel/green_wave.hpp"

namespace shipslosh::panel {

template <class MemorySpace> struct WaveTable {
  Kokkos::View<Real*, MemorySpace> nodes, weights; // the direct rule (build and fallback)
  // (row, column, {regular, regular_x}); Cartesian rows in Y, columns in X; polar rows in s,
  // columns in a.
  Kokkos::View<Real***, Kokkos::LayoutRight, MemorySpace> cartesian, polar;
  // Cartesian: X = x_first + c h_x, Y = y_min + r h_y; polar: s = s_min + r h_s, a = a_first + c
  // h_a.
  Real x_first = 0, x_step = 0, y_min = 0, y_step = 0;
  int x_count = 0, y_count = 0;
  Real s_min = 0, s_step = 0, a_first = 0, a_step = 0;
  int s_count = 0, a_count = 0;
  Real polar_radius = 0; // r below this (and above e^s_min): the polar grid
  KOKKOS_INLINE_FUNCTION bool tabulated() const { return x_count > 0; }
};

namespace detail {

// Weights of the 4-point Lagrange rule through nodes first .. first + 3 at position p (in node
// units), first chosen to centre p and kept inside [0, count - 4].
KOKKOS_INLINE_FUNCTION int lagrange4(Real p, int count, Real* w) {
  int below = int(p); // floor(p), for either sign
  if (Real(below) > p)
    --below;
  int first = below - 1;
  if (first < 0)
    first = 0;
  if (first > count - 4)
    first = count - 4;
  const Real t = p - Real(first + 1);
  w[0] = -t * (t - 1) * (t - 2) / 6;
  w[1] = (t + 1) * (t - 1) * (t - 2) / 2;
  w[2] = -(t + 1) * t * (t - 2) / 2;
  w[3] = (t + 1) * t * (t - 1) / 6;
  return first;
}

template <class Grid>
KOKKOS_INLINE_FUNCTION void interpolate(const Grid& g, int rows, int cols, Real pr, Real pc,
                                        Real& v0, Real& v1) {
  Real wr[4], wc[4];
  const int r0 = lagrange4(pr, rows, wr), c0 = lagrange4(pc, cols, wc);
  v0 = v1 = 0;
  for (int a = 0; a < 4; ++a) {
    Real s0 = 0, s1 = 0;
    for (int b = 0; b < 4; ++b) {
      s0 += wc[b] * g(r0 + a, c0 + b, 0);
      s1 += wc[b] * g(r0 + a, c0 + b, 1);
    }
    v0 += wr[a] * s0;
    v1 += wr[a] * s1;
  }
}

} // namespace detail

// The two remainders at (X, Y) by the direct rule, X of either sign (parity), X = 0 exact.
KOKKOS_INLINE_FUNCTION void wave_remainders(Real X, Real Y, const Real* nodes, const Real* weights,
                                            int nq, Real& regular, Real& regular_x) {
  const Real ax = kmath::abs(X);
  const WaveIntegral w = wave_integral(ax, Y, nodes, weights, nq);
  const Real r = kmath::sqrt(X * X + Y * Y);
  regular = w.F + kmath::log(Real(0.5) * (kmath::abs(Y) + r));
  // On X = 0 the odd remainder vanishes; the rule's theta nodes would see z on the E1 cut there.
  regular_x = ax > Real(0) ? (w.dF_dX + (1 - kmath::abs(Y) / r) / ax) * (X < 0 ? -1 : 1) : Real(0);
}

template <class MemorySpace>
KOKKOS_INLINE_FUNCTION WaveIntegral wave_integral_tabulated(const WaveTable<MemorySpace>& t, Real X,
                                                            Real Y) {
  const Real r = kmath::sqrt(X * X + Y * Y);
  const bool polar = r < t.polar_radius && r > kmath::exp(t.s_min);
  const bool cartesian =
      !polar && r >= t.polar_radius && X <= t.x_first + (t.x_count - 3) * t.x_step && Y >= t.y_min;
  if (!t.tabulated() || (!polar && !cartesian))
    return wave_integral(X, Y, t.nodes.data(), t.weights.data(), int(t.nodes.extent(0)));
  Real regular, regular_x;
  if (polar) {
    const Real s = kmath::log(r), a = kmath::atan2(X, -Y);
    detail::interpolate(t.polar, t.s_count, t.a_count, (s - t.s_min) / t.s_step,
                        (a - t.a_first) / t.a_step, regular, regular_x);
  } else {
    detail::interpolate(t.cartesian, t.y_count, t.x_count, (Y - t.y_min) / t.y_step,
                        (X - t.x_first) / t.x_step, regular, regular_x);
  }
  WaveIntegral w;
  w.F = regular - kmath::log(Real(0.5) * (kmath::abs(Y) + r));
  w.dF_dY = w.F + 1 / r;
  w.dF_dX = X > Real(0) ? regular_x - (1 - kmath::abs(Y) / r) / X : Real(0);
  return w;
}

// Fills both grids of `t` (its rule and sizes set) by the direct rule, on the device.
template <class Space> void build_wave_table(WaveTable<typename Space::memory_space>& t) {
  using Grid = Kokkos::View<Real***, Kokkos::LayoutRight, typename Space::memory_space>;
  t.cartesian = Grid("panel::wave_table_cartesian", t.y_count, t.x_count, 2);
  t.polar = Grid("panel::wave_table_polar", t.s_count, t.a_count, 2);
  const auto nodes = t.nodes, weights = t.weights;
  const int nq = int(nodes.extent(0));
  {
    const auto grid = t.cartesian;
    const Real x0 = t.x_first, hx = t.x_step, y0 = t.y_min, hy = t.y_step;
    const int ny = t.y_count;
    Kokkos::parallel_for(
        "panel::wave_table::cartesian",
        Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>>({0, 0}, {t.y_count, t.x_count}),
        KOKKOS_LAMBDA(int row, int col) {
          // The top row is Y = 0 exactly (the lid); its origin node is never interpolated (the
          // polar grid covers r < 2) and is left at zero.
          const Real Y = row == ny - 1 ? Real(0) : y0 + row * hy, X = x0 + col * hx;
          if (X * X + Y * Y == Real(0)) {
            grid(row, col, 0) = grid(row, col, 1) = 0;
            return;
          }
          wave_remainders(X, Y, nodes.data(), weights.data(), nq, grid(row, col, 0),
                          grid(row, col, 1));
        });
  }
  {
    const auto grid = t.polar;
    const Real s0 = t.s_min, hs = t.s_step, a0 = t.a_first, ha = t.a_step;
    Kokkos::parallel_for(
        "panel::wave_table::polar",
        Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>>({0, 0}, {t.s_count, t.a_count}),
        KOKKOS_LAMBDA(int row, int col) {
          const Real r = kmath::exp(s0 + row * hs), a = a0 + col * ha;
          // Columns past a = pi/2 would be Y > 0: the stencils there are one-sided instead.
          const Real X = r * kmath::sin(a), Y = -r * kmath::cos(a);
          wave_remainders(X, Y < Real(0) ? Y : Real(0), nodes.data(), weights.data(), nq,
                          grid(row, col, 0), grid(row, col, 1));
        });
  }
  Kokkos::fence();
}

} // namespace shipslosh::panel
