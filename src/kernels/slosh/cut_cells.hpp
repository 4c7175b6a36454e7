// Cut cells of a prismatic tank (FAVOR-type, Hirt & Sicilian 1985; docs/architecture.md, "Cut
// cells"): a cut cell's area below a level (for the fill and the level fractions), the cut
// cells' level fractions and flags, and the transport's merging of small cut cells with a
// neighbour. The apertures themselves enter the Poisson operator (pressure.hpp), the
// transport's fluxes (free_surface.hpp) and the wall loads (loads.hpp).
#pragma once

#include "kernels/slosh/free_surface.hpp"

namespace shipslosh::slosh {

// The area of the part of cut cell c's open polygon below z = level [m^2].
template <class Outline, class Count>
KOKKOS_INLINE_FUNCTION Real cut_area_below(const Outline& outline, const Count& vertices, int c,
                                           Real level) {
  const int n = vertices(c);
  // Sutherland-Hodgman against z <= level, then the shoelace formula.
  Real y[cut_cell_max_vertices + 2], z[cut_cell_max_vertices + 2];
  int m = 0;
  for (int v = 0; v < n; ++v) {
    const int w = v + 1 == n ? 0 : v + 1;
    const Real ya = outline(c, v, 0), za = outline(c, v, 1);
    const Real yb = outline(c, w, 0), zb = outline(c, w, 1);
    const Real da = za - level, db = zb - level;
    if (da <= 0) {
      y[m] = ya;
      z[m] = za;
      ++m;
    }
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const Real t = da / (da - db);
      y[m] = ya + t * (yb - ya);
      z[m] = za + t * (zb - za);
      ++m;
    }
  }
  Real twice = 0;
  for (int v = 0; v < m; ++v) {
    const int w = v + 1 == m ? 0 : v + 1;
    twice += y[v] * z[w] - y[w] * z[v];
  }
  return Real(0.5) * twice;
}

// Each cut cell's level fraction (GeometryFields::level_fraction) from its volume fraction, and
// its liquid flag from that: a level surface crossing cut and whole cells then places them on
// the same side of the threshold, and the interface where it is. Full and empty cut cells are 1
// and 0 whatever the shape of their open part; the closed ones 1 below the section's middle and
// 0 above, as a wall is full behind the liquid and empty above it. Runs after every
// classification of a tank with cut cells.
template <class Space>
void classify_cut_cells(const GridShape& g, const GeometryFields<typename Space::memory_space>& geo,
                        const SurfaceFields<typename Space::memory_space>& surface) {
  const auto place = geo.cut_place;
  const auto outline = geo.cut_outline;
  const auto vertices = geo.cut_vertices;
  const auto open = geo.open_volume;
  const auto level = geo.level_fraction;
  const auto f = surface.fraction;
  const auto liquid = surface.liquid;
  const GridShape gs = g;
  const long cells = long(place.extent(0)) * g.nx;
  Kokkos::parallel_for(
      "slosh::cut::classify", Kokkos::RangePolicy<Space, Kokkos::IndexType<long>>(0, cells),
      KOKKOS_LAMBDA(const long n) {
        const int c = int(n / gs.nx), i = int(n % gs.nx) + 1;
        const int b = place(c, 0), j = place(c, 1), k = place(c, 2);
        const Real theta = open(b, i, j, k), fc = f(b, i, j, k);
        const Real bottom = gs.zf(k - 1), dz = gs.dz();
        Real height;
        if (!(theta > 0)) {
          height = gs.zc(k) < Real(0.5) * gs.lz ? Real(1) : Real(0);
        } else if (fc >= Real(1) - Real(1e-12)) {
          height = 1;
        } else if (fc <= Real(1e-12)) {
          height = 0;
        } else {
          // The area below z grows monotonically: bisection to round-off over the cell.
          const Real target = fc * theta * gs.dy() * dz;
          Real lo = bottom, hi = bottom + dz;
          for (int it = 0; it < 60; ++it) {
            const Real mid = Real(0.5) * (lo + hi);
            if (cut_area_below(outline, vertices, c, mid) < target)
              lo = mid;
            else
              hi = mid;
          }
          height = kclamp((Real(0.5) * (lo + hi) - bottom) / dz, Real(0), Real(1));
        }
        level(b, i, j, k) = height;
        liquid(b, i, j, k) = theta > 0 && height >= liquid_threshold ? 1 : 0;
      });
  // A merged small cell takes its master's flag: the group is one cell of the transport and of
  // the pressure solve, so that its indicator c is that of a divergence-free cell (Weymouth &
  // Yue's divergence term then sums to zero over the step, and the liquid is kept).
  const auto code = geo.merge_code;
  Kokkos::parallel_for(
      "slosh::cut::classify_merged", Kokkos::RangePolicy<Space, Kokkos::IndexType<long>>(0, cells),
      KOKKOS_LAMBDA(const long n) {
        const int c = int(n / gs.nx), i = int(n % gs.nx) + 1;
        const int b = place(c, 0), j = place(c, 1), k = place(c, 2);
        const int master = merge::master_of(code(b, i, j, k));
        if (master < 0)
          return;
        const int jm = j + (master == 0 ? -1 : (master == 1 ? 1 : 0));
        const int km = k + (master == 2 ? -1 : (master == 3 ? 1 : 0));
        liquid(b, i, j, k) = liquid(b, i, jm, km);
        // Beside it, in its layer, the master sees the level surface the small cell shares (a
        // full small cell cannot tell how far above it the surface lies): the same level, which
        // in a whole master is its volume fraction (its level field is not kept).
        if (master <= 1)
          level(b, i, j, k) = open(b, i, jm, km) < 1 ? level(b, i, jm, km) : f(b, i, jm, km);
      });
}

// After a transport sweep: each master cell and the small cut cells it carries share their
// liquid as one cell would, under one level surface: the level z where the open parts' areas
// below it hold the group's liquid, each small cell then the part of its open part below z and
// the master the rest (the group's liquid kept to round-off). A small cell alone would need a
// step as small as itself; the group moves by the Courant number of a cell of at least half a
// cell's volume. A level surface stays as it is, which merging by equal fractions would not
// (a small cell and its master at one level hold different fractions). Only the tanks that
// stepped. The cut cells' flags are set after the step's last sweep (classify_cut_cells).
template <class Space>
void merge_cut_cells(const GridShape& g, const GeometryFields<typename Space::memory_space>& geo,
                     const SurfaceFields<typename Space::memory_space>& surface,
                     const BatchScalars<typename Space::memory_space>& batch) {
  const auto kinv = batch.kinematics;
  Real* const f = surface.fraction.data();
  const Real* const open = geo.open_volume.data();
  const unsigned char* const code = geo.merge_code.data();
  const auto index = geo.cut_index;
  const auto outline = geo.cut_outline;
  const auto vertices = geo.cut_vertices;
  const CellOffsets at = CellOffsets::of(surface.fraction);
  const GridShape gs = g;
  for_each_cell<Space>(
      "slosh::cut::merge", g, KOKKOS_LAMBDA(int b, int i, int j, int k) {
        const long o = at(b, i, j, k);
        const unsigned char c = code[o];
        if ((c >> 4) == 0 || !takes_substep(kinv, b))
          return;
        const Real cell_area = gs.dy() * gs.dz();
        // The group: the master (m = 4) and the cells it carries, each with its offset, (j, k)
        // and the area of its open part below z.
        int jj[5], kk[5];
        long offset[5];
        int members = 0;
        for (int m = 0; m < 4; ++m)
          if (merge::carries(c, m)) {
            offset[members] = o + merge_neighbour(at, m);
            jj[members] = j + (m == 0 ? -1 : (m == 1 ? 1 : 0));
            kk[members] = k + (m == 2 ? -1 : (m == 3 ? 1 : 0));
            ++members;
          }
        offset[members] = o;
        jj[members] = j;
        kk[members] = k;
        auto area_below = [&](int n, Real z) {
          const int cut = index(b, jj[n], kk[n]);
          if (cut >= 0)
            return cut_area_below(outline, vertices, cut, z);
          return gs.dy() * kclamp(z - gs.zf(kk[n] - 1), Real(0), gs.dz());
        };
        Real liquid = 0, lo = gs.zf(k - 1), hi = gs.zf(k);
        for (int n = 0; n <= members; ++n) {
          liquid += open[offset[n]] * f[offset[n]] * cell_area;
          lo = kmin(lo, gs.zf(kk[n] - 1));
          hi = kmax(hi, gs.zf(kk[n]));
        }
        for (int it = 0; it < 60; ++it) {
          const Real mid = Real(0.5) * (lo + hi);
          Real held = 0;
          for (int n = 0; n <= members; ++n)
            held += area_below(n, mid);
          if (held < liquid)
            lo = mid;
          else
            hi = mid;
        }
        Real capacity = 0;
        for (int n = 0; n <= members; ++n)
          capacity += open[offset[n]] * cell_area;
        if (!(liquid > 0 && liquid < capacity)) {
          // Full, empty, or beyond either within a sweep (a split sweep may overshoot where the
          // next one returns): equal fractions, which keep the liquid whatever it is.
          for (int n = 0; n <= members; ++n)
            f[offset[n]] = liquid / capacity;
          return;
        }
        const Real level = Real(0.5) * (lo + hi);
        Real rest = liquid;
        for (int n = 0; n < members; ++n) {
          // At most the cell's open area: a small cell's polygon clipped at the top of its
          // open part can exceed it by round-off, which is 1e-11 of a cell a thousandth open.
          const Real share = kmin(kmin(area_below(n, level), open[offset[n]] * cell_area), rest);
          f[offset[n]] = share / (open[offset[n]] * cell_area);
          rest -= share;
        }
        f[o] = rest / (open[o] * cell_area);
      });
}

} // namespace shipslosh::slosh
