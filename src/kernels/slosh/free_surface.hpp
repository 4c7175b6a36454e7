// Free surface: which cells are liquid, where the interface lies between a liquid and a gas cell,
// the conservative bounded volume-fraction transport, and the velocity extension into gas.
#pragma once

#include "kernels/slosh/grid.hpp"

#include <type_traits>

namespace shipslosh::slosh {

// A cell takes part in the pressure solve when at least half full (the same test gives the
// indicator c of Weymouth & Yue (2010) eq. 8, which makes the split transport conservative).
constexpr Real liquid_threshold = 0.5;
// Smallest interface distance (in cells) used by the ghost-fluid Dirichlet condition.
constexpr Real theta_min = 0.01;

// Fraction with zero-gradient continuation into the ghost layer (for normals and heights only).
template <class View>
KOKKOS_INLINE_FUNCTION Real fraction_at(const View& f, const GridShape& g, int b, int i, int j,
                                        int k) {
  i = kclamp(i, 1, g.nx);
  j = kclamp(j, 1, g.ny);
  k = kclamp(k, 1, g.nz);
  return f(b, i, j, k);
}

// Distance, in cells along axis `axis` (0, 1, 2) and direction `dir` (+1/-1), from the centre of
// liquid cell (i, j, k) to the interface towards its gas neighbour. Where the interface is
// roughly normal to the axis, a height function over three cells (liquid behind, this cell, gas
// ahead) locates it; otherwise the crossing of f = 1/2 is interpolated linearly between the two
// centres. Used for p = p_ullage at the interface (ghost fluid, Gibou et al. 2002). A cut-away
// cell of a chamfer is a wall here as the tank's walls are: full behind the liquid, and no
// gradient of f towards it. (Its level, 1 or 0 by the section's middle, would read as an
// interface along the chamfer and, under an upper chamfer, misplace a level surface.)
template <class View>
KOKKOS_INLINE_FUNCTION Real interface_theta(const View& f, const GridShape& g, int b, int i, int j,
                                            int k, int axis, int dir) {
  const int di = axis == 0 ? dir : 0, dj = axis == 1 ? dir : 0, dk = axis == 2 ? dir : 0;
  const Real fc = f(b, i, j, k);
  // f beside the cell, continued without gradient past the walls and into cut-away cells.
  auto beside = [&](int ii, int jj, int kk) {
    ii = kclamp(ii, 1, g.nx);
    jj = kclamp(jj, 1, g.ny);
    kk = kclamp(kk, 1, g.nz);
    return f.closed(b, ii, jj, kk) ? fc : f(b, ii, jj, kk);
  };
  const Real fn = beside(i + di, j + dj, k + dk);
  // The liquid side behind this cell: a wall counts as full.
  const bool behind_wall = (axis == 0 && (i - di < 1 || i - di > g.nx)) ||
                           (axis == 1 && (j - dj < 1 || j - dj > g.ny)) ||
                           (axis == 2 && (k - dk < 1 || k - dk > g.nz)) ||
                           f.closed(b, i - di, j - dj, k - dk);
  const Real fb = behind_wall ? Real(1) : f(b, i - di, j - dj, k - dk);
  // Interface normal estimate from central differences of f.
  const Real gx = beside(i + 1, j, k) - beside(i - 1, j, k);
  const Real gy = beside(i, j + 1, k) - beside(i, j - 1, k);
  const Real gz = beside(i, j, k + 1) - beside(i, j, k - 1);
  const Real ga = kmath::abs(axis == 0 ? gx : (axis == 1 ? gy : gz));
  const Real gmax = kmax(kmath::abs(gx), kmax(kmath::abs(gy), kmath::abs(gz)));
  Real theta;
  if (ga >= gmax && fb > Real(0.999)) {
    theta = fb + fc + fn - Real(1.5);
  } else {
    theta = (fc - liquid_threshold) / kmax(fc - fn, Real(1e-12));
  }
  return kclamp(theta, theta_min, Real(1));
}

// The flux (fraction of a cell volume, sign of the flow) out of donor cell (id, jd, kd), cut by
// the interface (0 < fd < 1), through its face normal to `axis` (di, dj, dk its unit vector),
// for |Courant number| `amount`: the one-dimensional (SLIC) reconstruction of the donor.
// Most donors are (within round-off) full or empty and never come here. `depth` is the donor's
// open volume per unit of the face's open area, in cells (1 for whole cells): the liquid (or the
// gas) in front of the interface that can pass the face before the interface reaches it.
template <class View>
KOKKOS_INLINE_FUNCTION Real cut_cell_flux(const View& f, const GridShape& gs, int b, int id, int jd,
                                          int kd, int di, int dj, int sgn, Real fd, Real amount,
                                          Real depth = 1) {
  const Real gx = fraction_at(f, gs, b, id + 1, jd, kd) - fraction_at(f, gs, b, id - 1, jd, kd);
  const Real gy = fraction_at(f, gs, b, id, jd + 1, kd) - fraction_at(f, gs, b, id, jd - 1, kd);
  const Real gz = fraction_at(f, gs, b, id, jd, kd + 1) - fraction_at(f, gs, b, id, jd, kd - 1);
  const Real ga = di ? gx : (dj ? gy : gz);
  const Real others =
      di ? kmax(kmath::abs(gy), kmath::abs(gz))
         : (dj ? kmax(kmath::abs(gx), kmath::abs(gz)) : kmax(kmath::abs(gx), kmath::abs(gy)));
  Real flux;
  if (kmath::abs(ga) > others && kmath::abs(ga) > Real(1e-12)) {
    // Interface normal to the sweep: liquid sits on the side of increasing f.
    const bool liquid_downstream = (ga > 0) == (sgn > 0);
    flux = liquid_downstream ? kmin(amount, fd * depth)
                             : kmax(Real(0), amount - (Real(1) - fd) * depth);
  } else {
    flux = fd * amount; // interface parallel to the sweep (or a uniform cell)
  }
  return sgn * flux;
}

// One directional sweep of the conservative split VOF of Weymouth & Yue (2010):
// f_new = f - (Phi_out - Phi_in) + c (U_out - U_in), with c = [f_start >= 1/2] fixed over the
// step and Phi the geometric flux of a one-dimensional (SLIC) reconstruction of the donor cell.
// Reads `src`, writes `dst`: never in place. The last sweep of a step also classifies the cells
// for the next (Classify: liquid = [f_new >= 1/2], what classify_cells would do in a pass of its
// own): a cell reads its own flag, as c, before it writes it, and no other cell reads it here.
// Into `rates(b, slot)` goes the largest |velocity| / h of the faces tank b's cells read (each
// cell's upper face: the faces 1..n of speed_and_health), +infinity if one of them or a new
// fraction is not finite.
// Each tank sweeps with its own step (kin::dt). The sweeps' order alternates with a tank's own
// steps, so tanks of one batch may be at different axes: `parity` >= 0 sweeps only the tanks of
// that parity (another launch takes the others), -1 all. A tank that sits the launch out (dt =
// 0) keeps its fraction: `copy_resting` (one launch of each sweep) copies it to dst, since the
// buffers swap after every sweep, and reports its rate all the same.
template <int Axis, bool Classify> struct FractionSweep {
  static constexpr int di = Axis == 0, dj = Axis == 1, dk = Axis == 2;
  FieldReader f; // src, for the interface normals
  const Real* fraction_in;
  const Real* velocity;
  Real* fraction_out;
  unsigned char* indicator;
  CellOffsets at;
  long ahead; // the next cell along the sweep
  GridShape shape;
  Real h, inv_h; // the spacing along the sweep
  // Cut cells: the fluxes through each face weighted by its open fraction, the change of a
  // cell's fraction divided by its own (null: every cell whole).
  bool cut;
  const Real* face_open;
  const Real* cell_open;
  const unsigned char* merge_codes;

  template <class Mem>
  static FractionSweep of(const GridShape& g, const FlowFields<Mem>& flow,
                          const SurfaceFields<Mem>& surface, const GeometryFields<Mem>& geometry,
                          const GridField<Mem>& src, const GridField<Mem>& dst) {
    FractionSweep w;
    w.f = FieldReader::of(src);
    w.fraction_in = src.data();
    w.velocity = (Axis == 0 ? flow.u : (Axis == 1 ? flow.v : flow.w)).data();
    w.fraction_out = dst.data();
    w.indicator = surface.liquid.data();
    w.at = CellOffsets::of(src);
    w.ahead = Axis == 0 ? w.at.i : (Axis == 1 ? w.at.j : 1);
    w.shape = g;
    w.h = Axis == 0 ? g.dx() : (Axis == 1 ? g.dy() : g.dz());
    w.inv_h = 1 / w.h;
    w.cut = geometry.cut;
    w.face_open =
        w.cut
            ? (Axis == 0 ? geometry.area_x : (Axis == 1 ? geometry.area_y : geometry.area_z)).data()
            : nullptr;
    w.cell_open = w.cut ? geometry.open_volume.data() : nullptr;
    w.merge_codes = w.cut ? geometry.merge_code.data() : nullptr;
    return w;
  }

  // Geometric flux (fraction of a cell volume) through the face between cells a (behind) and
  // a + e (ahead), for Courant number cu of that face; o is the offset of cell a.
  KOKKOS_FORCEINLINE_FUNCTION Real face_flux(int b, int ia, int ja, int ka, long o, Real cu) const {
    const long donor = cu > 0 ? o : o + ahead; // the donor is the upwind cell
    Real donor_volume = 1;
    const Real fd =
        cut ? donor_fraction(fraction_in, cell_open, merge_codes, at, donor, donor_volume)
            : fraction_in[donor];
    // A full or empty donor gives fd * |cu| by either reconstruction (|cu| <= 1), and within
    // 1e-12 of full or empty the two differ by less than 1e-12 of a cell: most cells are there
    // (the split transport leaves full cells a few ulps below 1), so the interface normal is
    // computed only at the surface. Both cells of a face take the same flux: conservative.
    // (fd * cu is sign(cu) fd |cu| to the bit, and 0 for cu = 0.)
    if (fd <= Real(1e-12) || fd >= Real(1) - Real(1e-12))
      return fd * cu;
    if (cu == Real(0))
      return Real(0);
    const int sgn = cu > 0 ? 1 : -1;
    const int id = cu > 0 ? ia : ia + di, jd = cu > 0 ? ja : ja + dj;
    const int kd = cu > 0 ? ka : ka + dk;
    // A cut donor: the SLIC flux of its (group's) open volume behind the open area through
    // which it leaves on this side (the face's own, for a cell in no group).
    const Real side = cut ? group_side_area(face_open, merge_codes, at, donor, ahead, sgn) : 0;
    const Real depth = side > 0 ? donor_volume / side : Real(1);
    return cut_cell_flux(f, shape, b, id, jd, kd, di, dj, sgn, fd, kmath::abs(cu), depth);
  }

  // Cell o's new fraction from its fluxes in and out and its Courant numbers (written, with
  // its flag when classifying).
  KOKKOS_FORCEINLINE_FUNCTION Real update(long o, Real u_in, Real u_out, Real phi_in,
                                          Real phi_out) const {
    const Real c = indicator[o] ? Real(1) : Real(0);
    Real f_new;
    if (cut) {
      const Real a_in = face_open[o - ahead], a_out = face_open[o], open = cell_open[o];
      f_new =
          open > 0
              ? fraction_in[o] +
                    (c * (a_out * u_out - a_in * u_in) - (a_out * phi_out - a_in * phi_in)) / open
              : Real(0);
    } else {
      f_new = fraction_in[o] - (phi_out - phi_in) + c * (u_out - u_in);
    }
    fraction_out[o] = f_new;
    if (Classify)
      indicator[o] = f_new >= liquid_threshold ? 1 : 0;
    return f_new;
  }

  // A cell above every liquid its sweep can reach: it holds +0 (see the column loop).
  KOKKOS_FORCEINLINE_FUNCTION void empty(long o) const {
    fraction_out[o] = 0;
    if (Classify)
      indicator[o] = 0;
  }

  // Both donors of each face of cell o are empty and its c is zero.
  KOKKOS_FORCEINLINE_FUNCTION bool stays_empty(long o) const {
    return !indicator[o] && fraction_in[o] == 0 && fraction_in[o - ahead] == 0 &&
           fraction_in[o + ahead] == 0;
  }

  // |velocity| / h of cell o's upper face.
  KOKKOS_FORCEINLINE_FUNCTION Real rate(long o) const { return kmath::abs(velocity[o]) * inv_h; }
};

// The sweep in the CPU's pattern: a column per thread. Sweeping along k, the flux out of a
// cell is the flux into the next.
template <class Space, class Sweep>
void advect_fraction_by_column(const Sweep& sweep, const GridShape& g,
                               const BatchArray<typename Space::memory_space>& kinv,
                               const BatchArray<typename Space::memory_space>& rates, int slot,
                               int parity, bool copy_resting) {
  constexpr int di = Sweep::di, dj = Sweep::dj, dk = Sweep::dk;
  const int nz = g.nz;
  column_max_per_tank<Space>(
      "slosh::vof::sweep", interior(g),
      KOKKOS_LAMBDA(int b, int i, int j) {
        // What the loop reads, in a local: the stores of fractions (and of flags, which may
        // alias any object) would make the compiler load every captured value again after each
        // cell.
        const Sweep w = sweep;
        const Real step = kinv(b, kin::dt);
        const long base = w.at(b, i, j, 0);
        if (!(step > 0)) {
          if (!copy_resting)
            return Real(0);
          Real largest = 0, sum = 0;
          for (int k = 1; k <= nz; ++k) {
            const long o = base + k;
            w.fraction_out[o] = w.fraction_in[o];
            const Real speed = w.rate(o);
            largest = kmax(largest, speed);
            sum += speed + w.fraction_in[o];
          }
          return kmath::isfinite(sum) ? largest : Real(infinity);
        }
        if (parity >= 0 && kinv(b, kin::parity) != Real(parity))
          return Real(0);
        const Real cell_courant = step / w.h;
        // Above the highest cell that is not empty, or whose neighbour along the sweep is not,
        // or whose indicator c is not zero, both donors of each face are empty: the fluxes are
        // 0 * cu = +-0 and c = 0, so f_new = +0 - (+-0) + 0 (u_out - u_in) = +0, what the cell
        // holds. Found from the top, those cells only store +0 and their face's speed (at 64^3
        // half full, half the cells, which cost as much as the others).
        // (With cut cells an empty small cell may still donate its group's fraction: no skip.)
        int k_top = nz;
        while (!w.cut && k_top > 0 && w.stays_empty(base + k_top))
          --k_top;
        Real phi_in = dk ? w.face_flux(b, i, j, 0, base, w.velocity[base] * cell_courant) : Real(0);
        Real largest = 0, sum = 0; // sum: not finite if a velocity or new fraction is not
        for (int k = 1; k <= k_top; ++k) {
          const long o = base + k;
          const Real u_in = w.velocity[o - w.ahead] * cell_courant;
          const Real u_out = w.velocity[o] * cell_courant;
          if (!dk)
            phi_in = w.face_flux(b, i - di, j - dj, k, o - w.ahead, u_in);
          const Real phi_out = w.face_flux(b, i, j, k, o, u_out);
          const Real f_new = w.update(o, u_in, u_out, phi_in, phi_out);
          if (dk)
            phi_in = phi_out;
          const Real speed = w.rate(o);
          largest = kmax(largest, speed);
          sum += speed + f_new;
        }
        for (int k = k_top + 1; k <= nz; ++k) {
          const long o = base + k;
          w.empty(o);
          const Real speed = w.rate(o);
          largest = kmax(largest, speed);
          sum += speed; // + f_new = +0: the same sum
        }
        return kmath::isfinite(sum) ? largest : Real(infinity);
      },
      rates, slot);
}

// The sweep in the GPU's pattern: a cell per thread, k fastest; each cell computes both its
// fluxes (the column loop's flux out is the next cell's flux in, the same bits).
template <class Space, class Sweep>
void advect_fraction_by_cell(const Sweep& w, const GridShape& g,
                             const BatchArray<typename Space::memory_space>& kinv,
                             const BatchArray<typename Space::memory_space>& rates, int slot,
                             int parity, bool copy_resting) {
  constexpr int di = Sweep::di, dj = Sweep::dj, dk = Sweep::dk;
  cell_max_per_tank<Space>(
      "slosh::vof::sweep", interior(g),
      KOKKOS_LAMBDA(int b, int i, int j, int k) {
        const Real step = kinv(b, kin::dt);
        const long o = w.at(b, i, j, k);
        if (!(step > 0)) {
          if (!copy_resting)
            return Real(0);
          w.fraction_out[o] = w.fraction_in[o];
          const Real speed = w.rate(o);
          return kmath::isfinite(speed + w.fraction_in[o]) ? speed : Real(infinity);
        }
        if (parity >= 0 && kinv(b, kin::parity) != Real(parity))
          return Real(0);
        const Real cell_courant = step / w.h;
        const Real u_in = w.velocity[o - w.ahead] * cell_courant;
        const Real u_out = w.velocity[o] * cell_courant;
        const Real phi_in = w.face_flux(b, i - di, j - dj, k - dk, o - w.ahead, u_in);
        const Real phi_out = w.face_flux(b, i, j, k, o, u_out);
        const Real f_new = w.update(o, u_in, u_out, phi_in, phi_out);
        const Real speed = w.rate(o);
        return kmath::isfinite(speed + f_new) ? speed : Real(infinity);
      },
      rates, slot);
}

template <class Space, int Axis, bool Classify>
void advect_fraction_along(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                           const SurfaceFields<typename Space::memory_space>& surface,
                           const GeometryFields<typename Space::memory_space>& geometry,
                           const BatchScalars<typename Space::memory_space>& batch,
                           const GridField<typename Space::memory_space>& src,
                           const GridField<typename Space::memory_space>& dst, int slot, int parity,
                           bool copy_resting) {
  const auto sweep = FractionSweep<Axis, Classify>::of(g, flow, surface, geometry, src, dst);
  in_loop_pattern<Space>(
      [&](auto) {
        advect_fraction_by_cell<Space>(sweep, g, batch.kinematics, surface.sweep_rates, slot,
                                       parity, copy_resting);
      },
      [&](auto) {
        advect_fraction_by_column<Space>(sweep, g, batch.kinematics, surface.sweep_rates, slot,
                                         parity, copy_resting);
      });
}

// The step's n-th sweep along `axis` (its rates into column n of surface.sweep_rates) of the
// tanks `parity` selects; classify: the last sweep (see advect_fraction_along).
template <class Space>
void advect_fraction_sweep(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                           const SurfaceFields<typename Space::memory_space>& surface,
                           const GeometryFields<typename Space::memory_space>& geometry,
                           const BatchScalars<typename Space::memory_space>& batch, int axis,
                           const GridField<typename Space::memory_space>& src,
                           const GridField<typename Space::memory_space>& dst, int n = 0,
                           bool classify = false, int parity = -1, bool copy_resting = true) {
  const auto run = [&](auto axis_constant, auto classify_constant) {
    advect_fraction_along<Space, decltype(axis_constant)::value,
                          decltype(classify_constant)::value>(g, flow, surface, geometry, batch,
                                                              src, dst, n, parity, copy_resting);
  };
  using Yes = std::true_type;
  using No = std::false_type;
  if (classify) {
    if (axis == 0)
      run(std::integral_constant<int, 0>{}, Yes{});
    else if (axis == 1)
      run(std::integral_constant<int, 1>{}, Yes{});
    else
      run(std::integral_constant<int, 2>{}, Yes{});
  } else {
    if (axis == 0)
      run(std::integral_constant<int, 0>{}, No{});
    else if (axis == 1)
      run(std::integral_constant<int, 1>{}, No{});
    else
      run(std::integral_constant<int, 2>{}, No{});
  }
}

// Classify cells at the start of a step: liquid (in the pressure solve) when f >= 1/2.
template <class Space>
void classify_cells(const GridShape& g,
                    const SurfaceFields<typename Space::memory_space>& surface) {
  const auto f = surface.fraction;
  const auto liquid = surface.liquid;
  for_each_cell<Space>(
      "slosh::free_surface::classify", g, KOKKOS_LAMBDA(int b, int i, int j, int k) {
        liquid(b, i, j, k) = f(b, i, j, k) >= liquid_threshold ? 1 : 0;
      });
}

// Velocity extension of the component normal to Axis: faces without a liquid neighbour take the
// mean of their already valid neighbours of the same component, `passes` layers deep; the rest
// of the gas faces are zero, so that stale gas velocities never reach the CFL limit or the
// transport. valid: 1 wet, p + 1 extended in pass p, 0 not (yet), 255 closed. The projection
// (project_component) marks the faces, zeroes the gas ones and records each column's run of wet
// faces: this runs right after it. One column of faces of one pass; the components are
// independent, so a pass of all of them is one launch (extend_velocity).
template <int Axis> struct ExtendColumn {
  Real* vel;
  unsigned char* valid;
  const int* band_data; // the wet runs, through a raw pointer: through the View it cost as
                        // much as the filling
  CellOffsets at;
  int nx, ny, nz;
  long per_row, per_tank; // the runs of a column are wet_run::count apart

  template <class Mem>
  static ExtendColumn of(const GridShape& g, const FlowFields<Mem>& flow,
                         const SurfaceFields<Mem>& surface) {
    const auto& band = flow.wet_band;
    ExtendColumn e;
    e.vel = (Axis == 0 ? flow.u : (Axis == 1 ? flow.v : flow.w)).data();
    e.valid = (Axis == 0 ? flow.valid_x : (Axis == 1 ? flow.valid_y : flow.valid_z)).data();
    e.band_data = band.data();
    e.at = CellOffsets::of(surface.liquid);
    e.nx = g.nx;
    e.ny = g.ny;
    e.nz = g.nz;
    e.per_row = long(band.extent(2)) * wet_run::count;
    e.per_tank = long(band.extent(1)) * e.per_row;
    return e;
  }

  // Faces of this component run over index 0..n along their axis, 1..n across.
  KOKKOS_INLINE_FUNCTION bool has_column(int i, int j) const {
    return i >= (Axis == 0 ? 0 : 1) && i <= nx && j >= (Axis == 1 ? 0 : 1) && j <= ny;
  }

  // Neighbours along i and j inside the face array, fixed over a column (an offset of 0 is the
  // face itself, never valid when it is looked at).
  struct Neighbours {
    long i_up, i_dn, j_up, j_dn;
  };
  KOKKOS_INLINE_FUNCTION Neighbours neighbours(int i, int j) const {
    constexpr int di = Axis == 0, dj = Axis == 1;
    return {i + 1 <= nx ? at.i : 0, i - 1 >= 1 - di ? -at.i : 0, j + 1 <= ny ? at.j : 0,
            j - 1 >= 1 - dj ? -at.j : 0};
  }

  // Face o (index k along its column) in pass `pass`: if not valid yet, the mean of its
  // neighbours valid before this pass. Only faces of valid 0 change, and only from faces of
  // valid 1..pass: the faces of a pass are independent of each other.
  KOKKOS_FORCEINLINE_FUNCTION void fill_face(long o, int k, int pass,
                                             const Neighbours& across) const {
    // The members in locals: for the compiler the stores below could change them.
    Real* const v = vel;
    unsigned char* const ok = valid;
    if (ok[o] != 0)
      return;
    constexpr int dk = Axis == 2;
    const long k_up = k + 1 <= nz ? 1 : 0, k_dn = k - 1 >= 1 - dk ? -1 : 0;
    const long neighbour[6] = {across.i_dn, across.i_up, across.j_dn,
                               across.j_up, k_dn,        k_up}; // the order of the sum
    Real sum = 0;
    int n = 0;
    for (int m = 0; m < 6; ++m) {
      // valid in [1, pass]: set before this pass.
      if (neighbour[m] != 0 && static_cast<unsigned char>(ok[o + neighbour[m]] - 1) < pass) {
        sum += v[o + neighbour[m]];
        ++n;
      }
    }
    if (n > 0) {
      v[o] = sum / n;
      ok[o] = static_cast<unsigned char>(pass + 1);
    }
  }

  // Face (b, i, j, k) in the GPU's pattern, which looks at every face: one of valid 0 with no
  // valid neighbour changes nothing.
  KOKKOS_INLINE_FUNCTION void fill_face(int b, int i, int j, int k, int pass) const {
    constexpr int dk = Axis == 2;
    if (has_column(i, j) && k >= 1 - dk)
      fill_face(at(b, i, j, k), k, pass, neighbours(i, j));
  }

  // Column (b, i, j) of pass `pass` in the CPU's pattern, within reach of the wet runs.
  KOKKOS_INLINE_FUNCTION void operator()(int b, int i, int j, int pass) const {
    constexpr int di = Axis == 0, dj = Axis == 1, dk = Axis == 2;
    constexpr int lowest_at = wet_run::lowest(Axis), highest_at = wet_run::highest(Axis);
    constexpr int unbroken_at = wet_run::unbroken(Axis);
    constexpr long per_column = wet_run::count;
    // A face reached in pass p lies within p steps of a wet face: within p of the wet k range
    // of a column at most p away in i and in j. Outside that, nothing can change (the same
    // result as looking at every face, without the gas far above).
    int k0 = nz + 1, k1 = -1;
    const int j_first = kmax(1 - dj, j - pass), j_last = kmin(ny, j + pass);
    for (int ii = kmax(1 - di, i - pass); ii <= kmin(nx, i + pass); ++ii) {
      const int* run = band_data + b * per_tank + ii * per_row + j_first * per_column;
      for (int jj = j_first; jj <= j_last; ++jj, run += per_column) {
        k0 = kmin(k0, run[lowest_at]);
        k1 = kmax(k1, run[highest_at]);
      }
    }
    if (k1 < k0)
      return; // no wet face within reach
    k0 = kmax(1 - dk, k0 - pass);
    k1 = kmin(nz, k1 + pass);
    const Neighbours across = neighbours(i, j);
    const long base = at(b, i, j, 0);
    auto fill = [&](int k) { fill_face(base + k, k, pass, across); };
    // Where the column's own wet faces are one unbroken run, every face of it is valid: only
    // the faces below and above it can change.
    const int* const own = band_data + b * per_tank + i * per_row + j * per_column;
    if (own[unbroken_at]) {
      const int own_lowest = own[lowest_at], own_highest = own[highest_at];
      for (int k = k0; k <= kmin(k1, own_lowest - 1); ++k)
        fill(k);
      for (int k = kmax(k0, own_highest + 1); k <= k1; ++k)
        fill(k);
    } else {
      for (int k = k0; k <= k1; ++k)
        fill(k);
    }
  }
};

// One pass of the extension of every component in the GPU's pattern: a face per thread, of
// the union of the components' faces (from 0 along z too).
template <class Space, class X, class Y, class Z>
void extend_pass_by_face(const CellRange& columns, const X& ex, const Y& ey, const Z& ez,
                         bool with_x, bool with_y, bool with_z,
                         const BatchArray<typename Space::memory_space>& kinv, int pass) {
  CellRange faces = columns;
  faces.k0 = with_z ? 0 : 1;
  detail::for_each_cell_by_cell<Space>(
      "slosh::free_surface::extend", faces, KOKKOS_LAMBDA(int b, int i, int j, int k) {
        if (!takes_substep(kinv, b))
          return;
        if (with_x)
          ex.fill_face(b, i, j, k, pass);
        if (with_y)
          ey.fill_face(b, i, j, k, pass);
        if (with_z)
          ez.fill_face(b, i, j, k, pass);
      });
}

// The same in the CPU's pattern: a column of every component's faces per thread.
template <class Space, class X, class Y, class Z>
void extend_pass_by_column(const CellRange& columns, const X& ex, const Y& ey, const Z& ez,
                           bool with_x, bool with_y, bool with_z,
                           const BatchArray<typename Space::memory_space>& kinv, int pass) {
  for_each_column<Space>(
      "slosh::free_surface::extend", columns, KOKKOS_LAMBDA(int b, int i, int j) {
        if (!takes_substep(kinv, b))
          return;
        if (with_x && ex.has_column(i, j))
          ex(b, i, j, pass);
        if (with_y && ey.has_column(i, j))
          ey(b, i, j, pass);
        if (with_z && ez.has_column(i, j))
          ez(b, i, j, pass);
      });
}

template <class Space>
void extend_velocity(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                     const SurfaceFields<typename Space::memory_space>& surface,
                     const BatchScalars<typename Space::memory_space>& batch, int passes) {
  const auto kinv = batch.kinematics; // a tank that sits the launch out is extended already
  // Along an axis of one cell all its faces are walls: the component stays zero.
  const bool with_x = g.nx > 1, with_y = g.ny > 1, with_z = g.nz > 1;
  const auto ex = ExtendColumn<0>::of(g, flow, surface);
  const auto ey = ExtendColumn<1>::of(g, flow, surface);
  const auto ez = ExtendColumn<2>::of(g, flow, surface);
  // Columns of every component's faces: from 0 along x (or y) where that component exists.
  const CellRange columns{g.nb, with_x ? 0 : 1, g.nx + 1, with_y ? 0 : 1, g.ny + 1, 1, g.nz + 1};
  for (int pass = 1; pass <= passes; ++pass) {
    in_loop_pattern<Space>(
        [&](auto) {
          extend_pass_by_face<Space>(columns, ex, ey, ez, with_x, with_y, with_z, kinv, pass);
        },
        [&](auto) {
          extend_pass_by_column<Space>(columns, ex, ey, ez, with_x, with_y, with_z, kinv, pass);
        });
  }
}

} // namespace shipslosh::slosh
