// Multigrid preconditioner for the pressure Poisson operator (matrix-free, batched over tanks).
//
// Coarse operators are Galerkin products A_c = P^T A P with piecewise-constant prolongation P
// (each coarse cell aggregates up to 2 fine cells per coarsened axis), so they stay 7-point,
// symmetric and positive definite, and inherit the free-surface (ghost-fluid Dirichlet) and
// wall (Neumann) conditions of the fine operator without re-discretisation. The V-cycle uses
// symmetric red-black Gauss-Seidel (red-black before the coarse correction, black-red after),
// and starts from zero, so as a preconditioner it is a fixed symmetric positive definite operator
// — what CG needs. Piecewise-constant aggregation under-corrects the smooth error by about a
// factor of two; the coarse correction is scaled by `correction_scale` (it keeps M symmetric
// positive definite for any positive scale: only the smoother must converge).
#pragma once

#include "kernels/slosh/grid.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipslosh::slosh {

template <class Mem> struct MultigridLevel {
  GridShape shape;
  bool coarsen[3] = {false, false, false}; // axis coarsened towards the next level
  GridField<Mem> diag, link_x, link_y, link_z;
  GridField<Mem> x, b;
  GridFlags<Mem> liquid;
  // The lowest and highest k of the liquid cells of each column, between which the team
  // V-cycle's loops run (level 0: recorded by the one-kernel PCG's first pass; the coarse
  // levels: by galerkin_coarsen, from their flags). The launched V-cycle does not read them.
  ColumnSpans<Mem> liquid_span;
};

namespace mg {

// Cells of the coarse grid for a fine axis of n cells.
inline int coarse_count(int n, bool coarsen) { return coarsen ? (n + 1) / 2 : n; }

// The Galerkin product on the coarse cells, with each coarse column's liquid span. A coarse
// cell sums its aggregate of up to 2x2x2 fine cells: a column of coarse cells per thread on a
// CPU (the span found along the way), a coarse cell per thread on a GPU (the span by atomic
// minimum and maximum of the liquid cells' K, which give the same whatever the order).
template <class Space>
void galerkin_coarsen(const MultigridLevel<typename Space::memory_space>& fine,
                      const MultigridLevel<typename Space::memory_space>& coarse) {
  // Raw pointers at one offset per cell, as the fine-level stencils: the four-index View
  // accesses of the 2x2x2 aggregate cost more than its arithmetic (2x the launch).
  const Real *const fd = fine.diag.data(), *const fx = fine.link_x.data(),
                    *const fy = fine.link_y.data(), *const fz = fine.link_z.data();
  const unsigned char* const fl = fine.liquid.data();
  Real *const cd = coarse.diag.data(), *const cx = coarse.link_x.data(),
              *const cy = coarse.link_y.data(), *const cz = coarse.link_z.data();
  unsigned char* const cl = coarse.liquid.data();
  Real* const coarse_x = coarse.x.data();
  const ColumnSpans<typename Space::memory_space> span = coarse.liquid_span;
  const CellOffsets fine_at = CellOffsets::of(fine.diag), coarse_at = CellOffsets::of(coarse.diag);
  const GridShape fs = fine.shape;
  const int coarse_nz = coarse.shape.nz;
  const int ax = fine.coarsen[0], ay = fine.coarsen[1], az = fine.coarsen[2];
  // Coarse cell (b, I, J, K) from its aggregate; whether any of it is liquid.
  const auto coarse_cell = KOKKOS_LAMBDA(int b, int I, int J, int K)->bool {
    const int i0 = ax ? 2 * I - 1 : I, i1 = ax ? kmin(2 * I, fs.nx) : I;
    const int j0 = ay ? 2 * J - 1 : J, j1 = ay ? kmin(2 * J, fs.ny) : J;
    const int k0 = az ? 2 * K - 1 : K, k1 = az ? kmin(2 * K, fs.nz) : K;
    Real d = 0, lx = 0, ly = 0, lz = 0;
    bool any = false;
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        const long column = fine_at(b, i, j, 0);
        for (int k = k0; k <= k1; ++k) {
          const long o = column + k;
          if (!fl[o])
            continue;
          any = true;
          d += fd[o];
          // Links inside the aggregate cancel against the diagonal (twice: A_ij and A_ji).
          if (i < i1)
            d -= 2 * fx[o];
          if (j < j1)
            d -= 2 * fy[o];
          if (k < k1)
            d -= 2 * fz[o];
          if (i == i1)
            lx += fx[o];
          if (j == j1)
            ly += fy[o];
          if (k == k1)
            lz += fz[o];
        }
      }
    const long c = coarse_at(b, I, J, K);
    cl[c] = any ? 1 : 0;
    cd[c] = any ? d : Real(1);
    cx[c] = lx;
    cy[c] = ly;
    cz[c] = lz;
    // The team V-cycle's restriction zeroes x only within the span: outside it x stays zero
    // from here, as it did when every cell was zeroed.
    if (!any)
      coarse_x[c] = 0;
    return any;
  };
  // The lambdas are defined here, outside in_loop_pattern's generic lambdas (nvcc does not
  // take an extended lambda defined inside one).
  const auto empty_span = KOKKOS_LAMBDA(int b, int I, int J) {
    span(b, I, J, 0) = coarse_nz + 1;
    span(b, I, J, 1) = 0;
  };
  const auto cell_with_span = KOKKOS_LAMBDA(int b, int I, int J, int K) {
    if (!coarse_cell(b, I, J, K))
      return;
    Kokkos::atomic_fetch_min(&span(b, I, J, 0), K);
    Kokkos::atomic_fetch_max(&span(b, I, J, 1), K);
  };
  const auto column_with_span = KOKKOS_LAMBDA(int b, int I, int J) {
    int lowest = coarse_nz + 1, highest = 0;
    for (int K = 1; K <= coarse_nz; ++K)
      if (coarse_cell(b, I, J, K)) {
        lowest = kmin(lowest, K);
        highest = K;
      }
    span(b, I, J, 0) = lowest;
    span(b, I, J, 1) = highest;
  };
  const CellRange cells = interior(coarse.shape);
  in_loop_pattern<Space>(
      [&](auto) {
        for_each_column<Space>("slosh::multigrid::coarsen_spans", cells, empty_span);
        detail::for_each_cell_by_cell<Space>("slosh::multigrid::coarsen", cells, cell_with_span);
      },
      [&](auto) { for_each_column<Space>("slosh::multigrid::coarsen", cells, column_with_span); });
}

// A level's spans from its flags, and x zero on its gas cells (galerkin_coarsen does both for
// the hierarchy it builds; this is for a hierarchy restored from a checkpoint).
template <class Space>
void find_liquid_spans(const MultigridLevel<typename Space::memory_space>& L) {
  const unsigned char* const liquid = L.liquid.data();
  Real* const x = L.x.data();
  const ColumnSpans<typename Space::memory_space> span = L.liquid_span;
  const CellOffsets at = CellOffsets::of(L.x);
  const int nz = L.shape.nz;
  for_each_column<Space>(
      "slosh::multigrid::liquid_spans", interior(L.shape), KOKKOS_LAMBDA(int b, int i, int j) {
        const long base = at(b, i, j, 0);
        int lowest = nz + 1, highest = 0;
        for (int k = 1; k <= nz; ++k) {
          if (!liquid[base + k]) {
            x[base + k] = 0;
            continue;
          }
          lowest = kmin(lowest, k);
          highest = k;
        }
        span(b, i, j, 0) = lowest;
        span(b, i, j, 1) = highest;
      });
}

// The operations of a level on one cell, shared by the parallel launches below and by the
// serial tail of the V-cycle (one thread per tank, MultigridPreconditioner::cycle).

// The 7-point operator A x = diag x - sum_m link_m x_m at one cell, by linear offsets. An axis
// with a single cell has walls on both sides (zero links) and is skipped: in a 2-D tank that
// spares reading the ghost planes on either side.
struct PoissonStencil {
  const Real *diag = nullptr, *link_x = nullptr, *link_y = nullptr, *link_z = nullptr;
  CellOffsets offsets;
  bool x_axis = true, y_axis = true;

  template <class Mem>
  KOKKOS_INLINE_FUNCTION PoissonStencil(const GridShape& g, const GridField<Mem>& d,
                                        const GridField<Mem>& lx, const GridField<Mem>& ly,
                                        const GridField<Mem>& lz)
      : diag(d.data()), link_x(lx.data()), link_y(ly.data()), link_z(lz.data()),
        offsets(CellOffsets::of(d)), x_axis(g.nx > 1), y_axis(g.ny > 1) {}

  // sum_m link_m x_m over the neighbours m of cell o.
  KOKKOS_INLINE_FUNCTION Real coupled(const Real* x, long o) const {
    Real off = link_z[o] * x[o + 1] + link_z[o - 1] * x[o - 1];
    if (y_axis)
      off += link_y[o] * x[o + offsets.j] + link_y[o - offsets.j] * x[o - offsets.j];
    if (x_axis)
      off += link_x[o] * x[o + offsets.i] + link_x[o - offsets.i] * x[o - offsets.i];
    return off;
  }
  KOKKOS_INLINE_FUNCTION Real apply(const Real* x, long o) const {
    return diag[o] * x[o] - coupled(x, o);
  }
};

template <class Mem>
KOKKOS_INLINE_FUNCTION PoissonStencil stencil_of(const MultigridLevel<Mem>& L) {
  return PoissonStencil(L.shape, L.diag, L.link_x, L.link_y, L.link_z);
}

// The level's operations on cells k0..k1 of column (b, i, j), with the stencil and the pointers
// in locals set once per column (read through the level's struct, the compiler loaded them
// again after each store). The team V-cycle runs them between the column's liquid span's ends
// (every cell outside is gas, where they do nothing); the launches and the serial tail over the
// whole column, or one cell.

// The Gauss-Seidel update of x at liquid cell o.
KOKKOS_FORCEINLINE_FUNCTION Real gauss_seidel_at(const PoissonStencil& A, const Real* rhs,
                                                 const Real* x, long o) {
  return (rhs[o] + A.coupled(x, o)) / A.diag[o];
}

// Gauss-Seidel on the cells of one colour ((i + j + k) % 2 == colour).
template <class Mem>
KOKKOS_INLINE_FUNCTION void smooth_run(const MultigridLevel<Mem>& L, int b, int i, int j,
                                       int colour, int k0, int k1) {
  const PoissonStencil A = stencil_of(L);
  const long base = A.offsets(b, i, j, 0);
  const Real* const rhs = L.b.data();
  const unsigned char* const liquid = L.liquid.data();
  Real* const x = L.x.data();
  for (int k = ((i + j + k0) & 1) == colour ? k0 : k0 + 1; k <= k1; k += 2) {
    const long o = base + k;
    if (liquid[o])
      x[o] = gauss_seidel_at(A, rhs, x, o);
  }
}

// Coarse cells K0..K1 of coarse column (I, J): b = P^T (b - A x)_fine, the fine residual summed
// over each aggregate (computed here, not stored: a pass over the fine level less), x = 0.
template <class Mem>
KOKKOS_INLINE_FUNCTION void restrict_run(const MultigridLevel<Mem>& fine,
                                         const MultigridLevel<Mem>& coarse, int b, int I, int J,
                                         int K0, int K1) {
  const GridShape& fs = fine.shape;
  const int i0 = fine.coarsen[0] ? 2 * I - 1 : I, i1 = fine.coarsen[0] ? kmin(2 * I, fs.nx) : I;
  const int j0 = fine.coarsen[1] ? 2 * J - 1 : J, j1 = fine.coarsen[1] ? kmin(2 * J, fs.ny) : J;
  const bool coarsen_k = fine.coarsen[2];
  const int fine_nz = fs.nz;
  const PoissonStencil A = stencil_of(fine);
  const Real *const x = fine.x.data(), *const rhs = fine.b.data();
  const unsigned char* const liquid = fine.liquid.data();
  const long coarse_base = CellOffsets::of(coarse.b)(b, I, J, 0);
  Real *const coarse_b = coarse.b.data(), *const coarse_x = coarse.x.data();
  for (int K = K0; K <= K1; ++K) {
    const int k0 = coarsen_k ? 2 * K - 1 : K, k1 = coarsen_k ? kmin(2 * K, fine_nz) : K;
    Real sum = 0;
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        const long column = A.offsets(b, i, j, 0);
        for (int k = k0; k <= k1; ++k) {
          const long o = column + k;
          if (liquid[o])
            sum += rhs[o] - A.apply(x, o);
        }
      }
    coarse_b[coarse_base + K] = sum;
    coarse_x[coarse_base + K] = 0;
  }
}

// Fine cells k0..k1 of column (i, j): x += scale * (P x_coarse).
template <class Mem>
KOKKOS_INLINE_FUNCTION void prolong_run(const MultigridLevel<Mem>& fine,
                                        const MultigridLevel<Mem>& coarse, Real scale, int b, int i,
                                        int j, int k0, int k1) {
  const long base = CellOffsets::of(fine.x)(b, i, j, 0);
  const int I = fine.coarsen[0] ? (i + 1) / 2 : i, J = fine.coarsen[1] ? (j + 1) / 2 : j;
  const bool coarsen_k = fine.coarsen[2];
  const Real* const coarse_x = coarse.x.data() + CellOffsets::of(coarse.x)(b, I, J, 0);
  const unsigned char* const liquid = fine.liquid.data();
  Real* const x = fine.x.data();
  for (int k = k0; k <= k1; ++k)
    if (liquid[base + k])
      x[base + k] += scale * coarse_x[coarsen_k ? (k + 1) / 2 : k];
}

template <class Mem>
KOKKOS_INLINE_FUNCTION void smooth_span(const MultigridLevel<Mem>& L, int b, int i, int j,
                                        int colour) {
  smooth_run(L, b, i, j, colour, L.liquid_span(b, i, j, 0), L.liquid_span(b, i, j, 1));
}

template <class Mem>
KOKKOS_INLINE_FUNCTION void restrict_span(const MultigridLevel<Mem>& fine,
                                          const MultigridLevel<Mem>& coarse, int b, int I, int J) {
  restrict_run(fine, coarse, b, I, J, coarse.liquid_span(b, I, J, 0),
               coarse.liquid_span(b, I, J, 1));
}

template <class Mem>
KOKKOS_INLINE_FUNCTION void prolong_span(const MultigridLevel<Mem>& fine,
                                         const MultigridLevel<Mem>& coarse, Real scale, int b,
                                         int i, int j) {
  prolong_run(fine, coarse, scale, b, i, j, fine.liquid_span(b, i, j, 0),
              fine.liquid_span(b, i, j, 1));
}

// One Gauss-Seidel half-sweep over the cells of one colour ((i + j + k) % 2 == colour). The
// cells of one colour are independent: a cell per thread on a GPU (the other colour's threads
// return at once), a column's every second k per thread on a CPU.
template <class Space>
void smooth_colour_by_cell(const MultigridLevel<typename Space::memory_space>& level, int colour) {
  detail::for_each_cell_by_cell<Space>(
      "slosh::multigrid::smooth", interior(level.shape), KOKKOS_LAMBDA(int b, int i, int j, int k) {
        if (((i + j + k) & 1) == colour)
          smooth_run(level, b, i, j, colour, k, k);
      });
}

template <class Space>
void smooth_colour_by_column(const MultigridLevel<typename Space::memory_space>& level,
                             int colour) {
  const int nz = level.shape.nz;
  for_each_column<Space>(
      "slosh::multigrid::smooth", interior(level.shape),
      KOKKOS_LAMBDA(int b, int i, int j) { smooth_run(level, b, i, j, colour, 1, nz); });
}

template <class Space>
void smooth_colour(const MultigridLevel<typename Space::memory_space>& L, int colour) {
  in_loop_pattern<Space>([&](auto) { smooth_colour_by_cell<Space>(L, colour); },
                         [&](auto) { smooth_colour_by_column<Space>(L, colour); });
}

template <class Space>
void restrict_residual(const MultigridLevel<typename Space::memory_space>& fine,
                       const MultigridLevel<typename Space::memory_space>& coarse) {
  const MultigridLevel<typename Space::memory_space> f = fine, c = coarse;
  for_each_cell<Space>(
      "slosh::multigrid::restrict", coarse.shape,
      KOKKOS_LAMBDA(int b, int I, int J, int K) { restrict_run(f, c, b, I, J, K, K); });
}

template <class Space>
void prolong_add(const MultigridLevel<typename Space::memory_space>& fine,
                 const MultigridLevel<typename Space::memory_space>& coarse, Real scale) {
  const MultigridLevel<typename Space::memory_space> f = fine, c = coarse;
  for_each_cell<Space>(
      "slosh::multigrid::prolong", fine.shape,
      KOKKOS_LAMBDA(int b, int i, int j, int k) { prolong_run(f, c, scale, b, i, j, k, k); });
}

// The same operations over a whole tank in one thread.
template <class Mem>
KOKKOS_INLINE_FUNCTION void smooth_tank(const MultigridLevel<Mem>& L, int b, int colour) {
  for (int i = 1; i <= L.shape.nx; ++i)
    for (int j = 1; j <= L.shape.ny; ++j)
      smooth_run(L, b, i, j, colour, 1, L.shape.nz);
}

// A V-cycle's levels as the kernels take them (a fixed array: no std containers on the device).
template <class Mem> struct LevelArray {
  static constexpr int capacity = 16;
  int count = 0;
  MultigridLevel<Mem> level[capacity];
};

// The V-cycle from levels[0] down (its b set, its x zero) by one thread for tank b: every
// smoothing, residual, restriction and prolongation in turn. The cells of a colour are
// independent and the other operations pointwise, so it computes exactly what the separate
// launches do.
template <class Mem>
KOKKOS_INLINE_FUNCTION void serial_cycle(const MultigridLevel<Mem>* levels, int count, int b,
                                         int sweeps, int coarsest_sweeps, Real scale) {
  const int last = count - 1;
  for (int l = 0; l < last; ++l) {
    const auto& L = levels[l];
    for (int s = 0; s < sweeps; ++s) {
      smooth_tank(L, b, 0);
      smooth_tank(L, b, 1);
    }
    const auto& C = levels[l + 1];
    for (int i = 1; i <= C.shape.nx; ++i)
      for (int j = 1; j <= C.shape.ny; ++j)
        restrict_run(L, C, b, i, j, 1, C.shape.nz);
  }
  for (int s = 0; s < coarsest_sweeps; ++s) {
    smooth_tank(levels[last], b, 0);
    smooth_tank(levels[last], b, 1);
  }
  for (int s = 0; s < coarsest_sweeps; ++s) {
    smooth_tank(levels[last], b, 1);
    smooth_tank(levels[last], b, 0);
  }
  for (int l = last - 1; l >= 0; --l) {
    const auto& L = levels[l];
    const auto& C = levels[l + 1];
    for (int i = 1; i <= L.shape.nx; ++i)
      for (int j = 1; j <= L.shape.ny; ++j)
        prolong_run(L, C, scale, b, i, j, 1, L.shape.nz);
    for (int s = 0; s < sweeps; ++s) {
      smooth_tank(L, b, 1);
      smooth_tank(L, b, 0);
    }
  }
}

// The small end of the V-cycle (tail.level[0] and below) in one launch, a thread per tank; it
// saves the launches, which cost more than these levels' work.
template <class Space>
void tail_cycle(const LevelArray<typename Space::memory_space>& tail, int sweeps,
                int coarsest_sweeps, Real scale) {
  const LevelArray<typename Space::memory_space> t = tail;
  Kokkos::parallel_for(
      "slosh::multigrid::tail_cycle", Kokkos::RangePolicy<Space>(0, tail.level[0].shape.nb),
      KOKKOS_LAMBDA(const int b) {
        serial_cycle(t.level, t.count, b, sweeps, coarsest_sweeps, scale);
      });
}

// The first red half-sweep from x = 0 at a red cell o: the neighbours' sum is +0 (the links are
// not negative), and b + 0 is what the sweep divides (not b: -0 + 0 is +0).
KOKKOS_INLINE_FUNCTION Real first_red_from_zero(const PoissonStencil& A, const Real* rhs, long o) {
  return (rhs[o] + Real(0)) / A.diag[o];
}

// The whole V-cycle by the threads of one team, for tank b: the levels above `serial_from` as
// team-parallel sweeps over the (i, j) columns with a barrier after each, the rest by one thread
// (serial_cycle). Same arithmetic as the launches: it only replaces launches by barriers.
// `fine_reds_by_caller` (for serial_from > 0): the caller does level 0's first and last
// half-sweeps, both of the red cells, in passes of its own over the cells: the first from x = 0,
// where the neighbours' sum is +0, so x = (b + 0) / diag (first_red_from_zero); the last with a
// pass that follows it (gauss_seidel_at).
template <class Member, class Mem>
KOKKOS_INLINE_FUNCTION void team_cycle(const Member& team, const LevelArray<Mem>& H,
                                       int serial_from, int b, int sweeps, int coarsest_sweeps,
                                       Real scale, bool fine_reds_by_caller = false) {
  auto each_column = [&](const GridShape& g, const auto& f) {
    Kokkos::parallel_for(Kokkos::TeamThreadRange(team, g.nx * g.ny),
                         [&](const int c) { f(c / g.ny + 1, c % g.ny + 1); });
    team.team_barrier();
  };
  auto smooth = [&](const MultigridLevel<Mem>& L, int colour) {
    each_column(L.shape, [&](int i, int j) { smooth_span(L, b, i, j, colour); });
  };
  for (int l = 0; l < serial_from; ++l) {
    const auto& L = H.level[l];
    for (int s = 0; s < sweeps; ++s) {
      if (!(fine_reds_by_caller && l == 0 && s == 0))
        smooth(L, 0);
      smooth(L, 1);
    }
    const auto& C = H.level[l + 1];
    each_column(C.shape, [&](int i, int j) { restrict_span(L, C, b, i, j); });
  }
  Kokkos::single(Kokkos::PerTeam(team), [&]() {
    serial_cycle(H.level + serial_from, H.count - serial_from, b, sweeps, coarsest_sweeps, scale);
  });
  team.team_barrier();
  for (int l = serial_from - 1; l >= 0; --l) {
    const auto& L = H.level[l];
    const auto& C = H.level[l + 1];
    each_column(L.shape, [&](int i, int j) { prolong_span(L, C, scale, b, i, j); });
    for (int s = 0; s < sweeps; ++s) {
      smooth(L, 1);
      if (!(fine_reds_by_caller && l == 0 && s == sweeps - 1))
        smooth(L, 0);
    }
  }
}

template <class Space>
void zero(const GridField<typename Space::memory_space>& v, const GridShape& g) {
  for_each_cell<Space>(
      "slosh::multigrid::zero", g,
      KOKKOS_LAMBDA(int b, int i, int j, int k) { v(b, i, j, k) = 0; });
}

} // namespace mg

// The hierarchy for one grid shape; level 0 aliases the fine operator's fields.
template <class Space> class MultigridPreconditioner {
public:
  using Mem = typename Space::memory_space;

  MultigridPreconditioner() = default;
  MultigridPreconditioner(const GridShape& fine, const MultigridSettings& settings)
      : settings_(settings) {
    GridShape g = fine;
    levels_.emplace_back();
    levels_[0].shape = g;
    const int max_levels = std::min(settings.max_levels, mg::LevelArray<Mem>::capacity);
    for (int l = 1; l < max_levels; ++l) {
      MultigridLevel<Mem>& f = levels_.back();
      const int n[3] = {g.nx, g.ny, g.nz};
      bool any = false;
      for (int a = 0; a < 3; ++a) {
        f.coarsen[a] = n[a] > 2;
        any = any || f.coarsen[a];
      }
      if (!any || g.cells_per_tank() <= settings.coarsest_cells)
        break;
      GridShape c = g;
      c.nx = mg::coarse_count(g.nx, f.coarsen[0]);
      c.ny = mg::coarse_count(g.ny, f.coarsen[1]);
      c.nz = mg::coarse_count(g.nz, f.coarsen[2]);
      MultigridLevel<Mem> L;
      L.shape = c;
      const std::string tag = "slosh::multigrid::L" + std::to_string(l) + "::";
      auto field = [&](const char* name) {
        return GridField<Mem>(tag + name, c.nb, c.nx + 2, c.ny + 2, c.nz + 2);
      };
      L.diag = field("diag");
      L.link_x = field("link_x");
      L.link_y = field("link_y");
      L.link_z = field("link_z");
      L.x = field("x");
      L.b = field("b");
      L.liquid = GridFlags<Mem>(tag + "liquid", c.nb, c.nx + 2, c.ny + 2, c.nz + 2);
      L.liquid_span = ColumnSpans<Mem>(tag + "liquid_span", c.nb, c.nx + 2, c.ny + 2, 2);
      levels_.push_back(L);
      g = c;
    }
    levels_.back().coarsen[0] = levels_.back().coarsen[1] = levels_.back().coarsen[2] = false;
    // The first level of at most tail_cells cells per tank (the level count if none is).
    first_serial_ = int(levels_.size());
    while (first_serial_ > 0 &&
           levels_[std::size_t(first_serial_ - 1)].shape.cells_per_tank() <= settings.tail_cells)
      --first_serial_;
  }

  int levels() const { return int(levels_.size()); }
  const MultigridLevel<Mem>& level(int l) const { return levels_.at(l); }

  // Level 0 takes the fine operator; the coarse levels are rebuilt from it when due
  // (rebuild_every). Between rebuilds they are the Galerkin products of an earlier fine operator,
  // on its liquid cells, while the smoothing, the restriction and the prolongation use the
  // current one. The V-cycle stays a fixed symmetric positive definite operator, which is all
  // CG needs: its coarse correction P B P^T has P restricted to the current liquid cells and B
  // the (symmetric positive definite) V-cycle of the older coarse operator; a coarse cell whose
  // fine cells are all gas now receives no residual and passes none back.
  void setup(const GridField<Mem>& diag, const GridField<Mem>& lx, const GridField<Mem>& ly,
             const GridField<Mem>& lz, const GridFlags<Mem>& liquid,
             const ColumnSpans<Mem>& liquid_span) {
    // The stencils address every field of a level by one offset (CellOffsets).
    for (const auto* v : {&lx, &ly, &lz})
      for (int r = 0; r < 4; ++r)
        if (v->extent(r) != diag.extent(r) || liquid.extent(r) != diag.extent(r))
          throw std::logic_error("multigrid: the operator's fields differ in shape");
    MultigridLevel<Mem>& f = levels_[0];
    f.diag = diag;
    f.link_x = lx;
    f.link_y = ly;
    f.link_z = lz;
    f.liquid = liquid;
    f.liquid_span = liquid_span;
    if (!rebuild_due())
      return;
    // A tank that sits the launch out was not assembled: its operator is that of its last
    // step, its liquid flags those the transport set since, and a hierarchy built from the two
    // together need not be positive definite (measured: a CG that stopped converging). The
    // rebuild waits for a launch of every tank (each outer step's first); a hierarchy that must
    // exist now is built, and rebuilt at the next solve.
    if (!every_tank_assembled_ && cycle_.built)
      return;
    for (std::size_t l = 1; l < levels_.size(); ++l)
      mg::galerkin_coarsen<Space>(levels_[l - 1], levels_[l]);
    cycle_ = RebuildCycle{};
    cycle_.built = true;
    cycle_.stale = !every_tank_assembled_;
    ++rebuilds_;
  }

  // Whether the coming solve's operator was assembled for every tank (see setup).
  void set_every_tank_assembled(bool every) { every_tank_assembled_ = every; }

  // Coarse hierarchies built since construction (the benchmark's memory model counts them).
  long rebuilds() const { return rebuilds_; }

  // The iteration count of the solve just done with this hierarchy.
  void record_solve(int iterations) {
    if (cycle_.solves == 0)
      cycle_.first_iterations = iterations;
    else if (iterations > cycle_.first_iterations)
      cycle_.stale = true;
    ++cycle_.solves;
  }

  // A new liquid state or new members (fill, restore without a saved hierarchy): rebuilt at the
  // next solve.
  void invalidate() { cycle_ = RebuildCycle{}; }

  bool rebuild_due() const {
    return !cycle_.built || cycle_.stale || cycle_.solves >= std::max(1, settings_.rebuild_every);
  }

  // The coarse levels and where they are in their rebuild cycle, for a checkpoint: a run
  // resumed from it preconditions with the same operators as the run that wrote it, and so
  // continues bit for bit. Per level below the fine one: diagonal, three links, liquid flags.
  std::vector<Real> save() const {
    std::vector<Real> out = {Real(cycle_.built), Real(cycle_.stale), Real(cycle_.solves),
                             Real(cycle_.first_iterations)};
    if (!cycle_.built)
      return out;
    for (std::size_t l = 1; l < levels_.size(); ++l) {
      const MultigridLevel<Mem>& L = levels_[l];
      for (const auto* field : {&L.diag, &L.link_x, &L.link_y, &L.link_z}) {
        const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), *field);
        out.insert(out.end(), host.data(), host.data() + host.size());
      }
      const auto flags = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), L.liquid);
      for (std::size_t n = 0; n < flags.size(); ++n)
        out.push_back(Real(flags.data()[n]));
    }
    return out;
  }

  // Restores what save() wrote for a hierarchy of the same shape; an empty vector leaves the
  // hierarchy to be rebuilt at the next solve.
  void restore(const std::vector<Real>& saved) {
    invalidate();
    if (saved.empty())
      return;
    // Four counters, then (if built) five arrays per coarse level.
    const bool built = saved[0] != 0;
    std::size_t expected = 4;
    if (built)
      for (std::size_t l = 1; l < levels_.size(); ++l)
        expected += 5 * levels_[l].diag.size();
    if (saved.size() != expected)
      throw std::invalid_argument("multigrid: the saved hierarchy has " +
                                  std::to_string(saved.size()) + " values, this grid's has " +
                                  std::to_string(expected));
    if (!built)
      return;
    std::size_t at = 4;
    for (std::size_t l = 1; l < levels_.size(); ++l) {
      const MultigridLevel<Mem>& L = levels_[l];
      for (const auto* field : {&L.diag, &L.link_x, &L.link_y, &L.link_z}) {
        const auto host = Kokkos::create_mirror_view(*field);
        std::copy(saved.begin() + long(at), saved.begin() + long(at + host.size()), host.data());
        Kokkos::deep_copy(*field, host);
        at += host.size();
      }
      const auto flags = Kokkos::create_mirror_view(L.liquid);
      for (std::size_t n = 0; n < flags.size(); ++n)
        flags.data()[n] = saved[at + n] != 0 ? 1 : 0;
      Kokkos::deep_copy(L.liquid, flags);
      at += flags.size();
      mg::find_liquid_spans<Space>(L);
    }
    cycle_.built = true;
    cycle_.stale = saved[1] != 0;
    cycle_.solves = long(saved[2]);
    cycle_.first_iterations = int(saved[3]);
  }

  // The hierarchy for the one-kernel solve, its level 0 solving into z from r.
  mg::LevelArray<Mem> levels_for(const GridField<Mem>& r, const GridField<Mem>& z) {
    levels_[0].b = r;
    levels_[0].x = z;
    return levels_from(0);
  }

  // The first level whose part of the V-cycle runs on one thread per tank: the first of at most
  // tail_cells cells per tank (levels shrink), or the level count if none is that small.
  int first_serial_level() const { return first_serial_; }

  const MultigridSettings& settings() const { return settings_; }

  // z = M^-1 r.
  void apply(const GridField<Mem>& r, const GridField<Mem>& z) {
    levels_[0].b = r;
    levels_[0].x = z;
    mg::zero<Space>(z, levels_[0].shape);
    cycle(0);
  }

private:
  void cycle(int l) {
    // From the first level small enough, the rest of the V-cycle in one launch.
    if (l >= first_serial_level()) {
      mg::tail_cycle<Space>(levels_from(l), settings_.smoothing_sweeps, settings_.coarsest_sweeps,
                            settings_.correction_scale);
      return;
    }
    const MultigridLevel<Mem>& L = levels_[l];
    const bool coarsest = l + 1 == int(levels_.size());
    const int sweeps = coarsest ? settings_.coarsest_sweeps : settings_.smoothing_sweeps;
    for (int s = 0; s < sweeps; ++s) {
      mg::smooth_colour<Space>(L, 0);
      mg::smooth_colour<Space>(L, 1);
    }
    if (!coarsest) {
      mg::restrict_residual<Space>(L, levels_[l + 1]);
      cycle(l + 1);
      mg::prolong_add<Space>(L, levels_[l + 1], settings_.correction_scale);
    }
    for (int s = 0; s < sweeps; ++s) {
      mg::smooth_colour<Space>(L, 1);
      mg::smooth_colour<Space>(L, 0);
    }
  }

  mg::LevelArray<Mem> levels_from(int l) const {
    mg::LevelArray<Mem> a;
    a.count = int(levels_.size()) - l;
    for (int m = 0; m < a.count; ++m)
      a.level[m] = levels_[std::size_t(l + m)];
    return a;
  }

  // Where the coarse levels are in their rebuild cycle (setup, record_solve).
  struct RebuildCycle {
    bool built = false;       // the coarse levels hold a Galerkin hierarchy
    bool stale = false;       // a solve needed more iterations than the first after the build
    long solves = 0;          // solves since the build
    int first_iterations = 0; // iterations of the first of them
  };

  MultigridSettings settings_;
  std::vector<MultigridLevel<Mem>> levels_;
  int first_serial_ = 0;
  RebuildCycle cycle_;
  long rebuilds_ = 0;
  bool every_tank_assembled_ = true;
};

} // namespace shipslosh::slosh
