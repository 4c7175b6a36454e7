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

#include <string>
#include <vector>

namespace shipslosh::slosh {

struct MultigridSettings {
  int smoothing_sweeps = 2;      // red-black pairs before and after the coarse correction
  int coarsest_sweeps = 16;      // red-black pairs on the coarsest level
  // Over-correction of piecewise-constant aggregation: 2 makes the PCG iteration count flat
  // under refinement (measured: 6 iterations at 50x30 and 200x120 in 2-D, 4 at 12x12x8 to
  // 48x48x32 in 3-D, tolerance 1e-10); 1 grows from 10 to 22 over the same 2-D grids.
  Real correction_scale = 2.0;
  int max_levels = 16;
  long coarsest_cells = 16;      // stop coarsening below this many cells per tank
};

template <class Mem>
struct MultigridLevel {
  GridShape shape;
  bool coarsen[3] = {false, false, false};  // axis coarsened towards the next level
  GridField<Mem> diag, link_x, link_y, link_z;
  GridField<Mem> x, b, r;
  GridFlags<Mem> liquid;
};

namespace mg {

// Cells of the coarse grid for a fine axis of n cells.
inline int coarse_count(int n, bool coarsen) { return coarsen ? (n + 1) / 2 : n; }

template <class Space>
void galerkin_coarsen(const MultigridLevel<typename Space::memory_space>& fine,
                      const MultigridLevel<typename Space::memory_space>& coarse) {
  const auto fd = fine.diag, fx = fine.link_x, fy = fine.link_y, fz = fine.link_z;
  const auto fl = fine.liquid;
  const auto cd = coarse.diag, cx = coarse.link_x, cy = coarse.link_y, cz = coarse.link_z;
  const auto cl = coarse.liquid;
  const GridShape fs = fine.shape;
  const int ax = fine.coarsen[0], ay = fine.coarsen[1], az = fine.coarsen[2];
  for_each_cell<Space>(
      "slosh::multigrid::coarsen", coarse.shape,
      KOKKOS_LAMBDA(int b, int I, int J, int K) {
        const int i0 = ax ? 2 * I - 1 : I, i1 = ax ? kmin(2 * I, fs.nx) : I;
        const int j0 = ay ? 2 * J - 1 : J, j1 = ay ? kmin(2 * J, fs.ny) : J;
        const int k0 = az ? 2 * K - 1 : K, k1 = az ? kmin(2 * K, fs.nz) : K;
        Real d = 0, lx = 0, ly = 0, lz = 0;
        bool any = false;
        for (int i = i0; i <= i1; ++i)
          for (int j = j0; j <= j1; ++j)
            for (int k = k0; k <= k1; ++k) {
              if (!fl(b, i, j, k)) continue;
              any = true;
              d += fd(b, i, j, k);
              // Links inside the aggregate cancel against the diagonal (twice: A_ij and A_ji).
              if (i < i1) d -= 2 * fx(b, i, j, k);
              if (j < j1) d -= 2 * fy(b, i, j, k);
              if (k < k1) d -= 2 * fz(b, i, j, k);
              if (i == i1) lx += fx(b, i, j, k);
              if (j == j1) ly += fy(b, i, j, k);
              if (k == k1) lz += fz(b, i, j, k);
            }
        cl(b, I, J, K) = any ? 1 : 0;
        cd(b, I, J, K) = any ? d : Real(1);
        cx(b, I, J, K) = lx;
        cy(b, I, J, K) = ly;
        cz(b, I, J, K) = lz;
      });
}

// One Gauss-Seidel half-sweep over the cells of one colour ((i + j + k) % 2 == colour).
template <class Space>
void smooth_colour(const MultigridLevel<typename Space::memory_space>& L, int colour) {
  const auto d = L.diag, lx = L.link_x, ly = L.link_y, lz = L.link_z, x = L.x, rhs = L.b;
  const auto liquid = L.liquid;
  const GridShape g = L.shape;
  const long columns = long(g.nb) * g.nx * g.ny;
  // Columns in parallel, every second k of the column (the cells of this colour).
  Kokkos::parallel_for(
      "slosh::multigrid::smooth", Kokkos::RangePolicy<Space, Kokkos::IndexType<long>>(0, columns),
      KOKKOS_LAMBDA(const long c) {
        const long per_tank = long(g.nx) * g.ny;
        const int b = int(c / per_tank);
        const long rest = c - b * per_tank;
        const int i = int(rest / g.ny) + 1, j = int(rest % g.ny) + 1;
        const int k0 = ((i + j + 1) & 1) == colour ? 1 : 2;
        for (int k = k0; k <= g.nz; k += 2) {
          if (!liquid(b, i, j, k)) continue;
          const Real off = lx(b, i, j, k) * x(b, i + 1, j, k) + lx(b, i - 1, j, k) * x(b, i - 1, j, k) +
                           ly(b, i, j, k) * x(b, i, j + 1, k) + ly(b, i, j - 1, k) * x(b, i, j - 1, k) +
                           lz(b, i, j, k) * x(b, i, j, k + 1) + lz(b, i, j, k - 1) * x(b, i, j, k - 1);
          x(b, i, j, k) = (rhs(b, i, j, k) + off) / d(b, i, j, k);
        }
      });
}

// The coarsest level's whole smoothing, `pairs` red-black pairs in the order (0, 1) and then
// `pairs` in (1, 0), in one launch with a thread per tank: the level has a few cells, and its
// 4 x pairs launches of smooth_colour cost more than their work. Cells of one colour do not
// depend on each other, so the serial order gives smooth_colour's result exactly.
template <class Space>
void smooth_coarsest(const MultigridLevel<typename Space::memory_space>& L, int pairs) {
  const auto d = L.diag, lx = L.link_x, ly = L.link_y, lz = L.link_z, x = L.x, rhs = L.b;
  const auto liquid = L.liquid;
  const GridShape g = L.shape;
  Kokkos::parallel_for(
      "slosh::multigrid::smooth_coarsest", Kokkos::RangePolicy<Space>(0, g.nb), KOKKOS_LAMBDA(const int b) {
        for (int half = 0; half < 4 * pairs; ++half) {
          // Colours 0, 1 for the first 2 pairs half-sweeps, then 1, 0.
          const int colour = half < 2 * pairs ? (half & 1) : 1 - (half & 1);
          for (int i = 1; i <= g.nx; ++i)
            for (int j = 1; j <= g.ny; ++j)
              for (int k = ((i + j + 1) & 1) == colour ? 1 : 2; k <= g.nz; k += 2) {
                if (!liquid(b, i, j, k)) continue;
                const Real off = lx(b, i, j, k) * x(b, i + 1, j, k) + lx(b, i - 1, j, k) * x(b, i - 1, j, k) +
                                 ly(b, i, j, k) * x(b, i, j + 1, k) + ly(b, i, j - 1, k) * x(b, i, j - 1, k) +
                                 lz(b, i, j, k) * x(b, i, j, k + 1) + lz(b, i, j, k - 1) * x(b, i, j, k - 1);
                x(b, i, j, k) = (rhs(b, i, j, k) + off) / d(b, i, j, k);
              }
        }
      });
}

template <class Space>
void residual(const MultigridLevel<typename Space::memory_space>& L) {
  const auto d = L.diag, lx = L.link_x, ly = L.link_y, lz = L.link_z, x = L.x, rhs = L.b, r = L.r;
  const auto liquid = L.liquid;
  for_each_cell<Space>(
      "slosh::multigrid::residual", L.shape,
      KOKKOS_LAMBDA(int b, int i, int j, int k) {
        if (!liquid(b, i, j, k)) {
          r(b, i, j, k) = 0;
          return;
        }
        const Real ax = d(b, i, j, k) * x(b, i, j, k) - lx(b, i, j, k) * x(b, i + 1, j, k) -
                        lx(b, i - 1, j, k) * x(b, i - 1, j, k) - ly(b, i, j, k) * x(b, i, j + 1, k) -
                        ly(b, i, j - 1, k) * x(b, i, j - 1, k) - lz(b, i, j, k) * x(b, i, j, k + 1) -
                        lz(b, i, j, k - 1) * x(b, i, j, k - 1);
        r(b, i, j, k) = rhs(b, i, j, k) - ax;
      });
}

// b_coarse = P^T r_fine (sum over the aggregate); x_coarse = 0.
template <class Space>
void restrict_residual(const MultigridLevel<typename Space::memory_space>& fine,
                       const MultigridLevel<typename Space::memory_space>& coarse) {
  const auto r = fine.r;
  const auto cb = coarse.b, cxv = coarse.x;
  const GridShape fs = fine.shape;
  const int ax = fine.coarsen[0], ay = fine.coarsen[1], az = fine.coarsen[2];
  for_each_cell<Space>(
      "slosh::multigrid::restrict", coarse.shape,
      KOKKOS_LAMBDA(int b, int I, int J, int K) {
        const int i0 = ax ? 2 * I - 1 : I, i1 = ax ? kmin(2 * I, fs.nx) : I;
        const int j0 = ay ? 2 * J - 1 : J, j1 = ay ? kmin(2 * J, fs.ny) : J;
        const int k0 = az ? 2 * K - 1 : K, k1 = az ? kmin(2 * K, fs.nz) : K;
        Real sum = 0;
        for (int i = i0; i <= i1; ++i)
          for (int j = j0; j <= j1; ++j)
            for (int k = k0; k <= k1; ++k) sum += r(b, i, j, k);
        cb(b, I, J, K) = sum;
        cxv(b, I, J, K) = 0;
      });
}

// x_fine += scale * P x_coarse.
template <class Space>
void prolong_add(const MultigridLevel<typename Space::memory_space>& fine,
                 const MultigridLevel<typename Space::memory_space>& coarse, Real scale) {
  const auto x = fine.x, cxv = coarse.x;
  const auto liquid = fine.liquid;
  const int ax = fine.coarsen[0], ay = fine.coarsen[1], az = fine.coarsen[2];
  for_each_cell<Space>(
      "slosh::multigrid::prolong", fine.shape,
      KOKKOS_LAMBDA(int b, int i, int j, int k) {
        if (!liquid(b, i, j, k)) return;
        const int I = ax ? (i + 1) / 2 : i, J = ay ? (j + 1) / 2 : j, K = az ? (k + 1) / 2 : k;
        x(b, i, j, k) += scale * cxv(b, I, J, K);
      });
}

template <class Space>
void zero(const GridField<typename Space::memory_space>& v, const GridShape& g) {
  for_each_cell<Space>(
      "slosh::multigrid::zero", g,
      KOKKOS_LAMBDA(int b, int i, int j, int k) { v(b, i, j, k) = 0; });
}

}  // namespace mg

// The hierarchy for one grid shape; level 0 aliases the fine operator's fields.
template <class Space>
class MultigridPreconditioner {
 public:
  using Mem = typename Space::memory_space;

  MultigridPreconditioner() = default;
  MultigridPreconditioner(const GridShape& fine, const MultigridSettings& settings)
      : settings_(settings) {
    GridShape g = fine;
    levels_.emplace_back();
    levels_[0].shape = g;
    for (int l = 1; l < settings.max_levels; ++l) {
      MultigridLevel<Mem>& f = levels_.back();
      const int n[3] = {g.nx, g.ny, g.nz};
      bool any = false;
      for (int a = 0; a < 3; ++a) {
        f.coarsen[a] = n[a] > 2;
        any = any || f.coarsen[a];
      }
      if (!any || g.cells_per_tank() <= settings.coarsest_cells) break;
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
      L.r = field("r");
      L.liquid = GridFlags<Mem>(tag + "liquid", c.nb, c.nx + 2, c.ny + 2, c.nz + 2);
      levels_.push_back(L);
      g = c;
    }
    levels_.back().coarsen[0] = levels_.back().coarsen[1] = levels_.back().coarsen[2] = false;
    levels_[0].r = GridField<Mem>("slosh::multigrid::L0::r", fine.nb, fine.nx + 2, fine.ny + 2,
                                  fine.nz + 2);
  }

  int levels() const { return int(levels_.size()); }
  const MultigridLevel<Mem>& level(int l) const { return levels_.at(l); }

  // Level 0 takes the fine operator; coarse levels are rebuilt from it (every pressure solve:
  // the liquid region moves).
  void setup(const GridField<Mem>& diag, const GridField<Mem>& lx, const GridField<Mem>& ly,
             const GridField<Mem>& lz, const GridFlags<Mem>& liquid) {
    MultigridLevel<Mem>& f = levels_[0];
    f.diag = diag;
    f.link_x = lx;
    f.link_y = ly;
    f.link_z = lz;
    f.liquid = liquid;
    for (std::size_t l = 1; l < levels_.size(); ++l)
      mg::galerkin_coarsen<Space>(levels_[l - 1], levels_[l]);
  }

  // z = M^-1 r.
  void apply(const GridField<Mem>& r, const GridField<Mem>& z) {
    levels_[0].b = r;
    levels_[0].x = z;
    mg::zero<Space>(z, levels_[0].shape);
    cycle(0);
  }

 private:
  void cycle(int l) {
    const MultigridLevel<Mem>& L = levels_[l];
    const bool coarsest = l + 1 == int(levels_.size());
    // A small coarsest level in one launch (a level that could not coarsen further but is still
    // large keeps the parallel half-sweeps).
    if (coarsest && L.shape.cells_per_tank() <= 4096) {
      mg::smooth_coarsest<Space>(L, settings_.coarsest_sweeps);
      return;
    }
    const int sweeps = coarsest ? settings_.coarsest_sweeps : settings_.smoothing_sweeps;
    for (int s = 0; s < sweeps; ++s) {
      mg::smooth_colour<Space>(L, 0);
      mg::smooth_colour<Space>(L, 1);
    }
    if (!coarsest) {
      mg::residual<Space>(L);
      mg::restrict_residual<Space>(L, levels_[l + 1]);
      cycle(l + 1);
      mg::prolong_add<Space>(L, levels_[l + 1], settings_.correction_scale);
    }
    for (int s = 0; s < sweeps; ++s) {
      mg::smooth_colour<Space>(L, 1);
      mg::smooth_colour<Space>(L, 0);
    }
  }

  MultigridSettings settings_;
  std::vector<MultigridLevel<Mem>> levels_;
};

}  // namespace shipslosh::slosh
