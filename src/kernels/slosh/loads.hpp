// Integrated loads on a tank from its liquid: force and moment from the pressure on walls and
// members (F = sum p n dA, M = sum (r - r_ref) x p n dA, n out of the liquid), liquid volume and
// first moment of volume; and the wave and pressure probes.
#pragma once

#include "kernels/slosh/batch_reduce.hpp"
#include "kernels/slosh/free_surface.hpp"
#include "kernels/slosh/momentum.hpp"

namespace shipslosh::slosh {

namespace load {
enum : int {
  fx = 0,
  fy = 1,
  fz = 2,
  mx = 3,
  my = 4,
  mz = 5,
  volume = 6,
  sx = 7,
  sy = 8,
  sz = 9,
  count = 10
};
} // namespace load

namespace loads_detail {

// A column's load sums, with each force's moment taken about the tank's reference point.
struct ColumnSums {
  Real sum[load::count];
  Vec3 ref;

  KOKKOS_INLINE_FUNCTION explicit ColumnSums(const Vec3& reference) : ref(reference) {
    for (int n = 0; n < load::count; ++n)
      sum[n] = 0;
  }
  KOKKOS_INLINE_FUNCTION void add_force_and_moment(const Vec3& force, const Vec3& moment) {
    sum[load::fx] += force.x;
    sum[load::fy] += force.y;
    sum[load::fz] += force.z;
    sum[load::mx] += moment.x;
    sum[load::my] += moment.y;
    sum[load::mz] += moment.z;
  }
  // A force acting at a point.
  KOKKOS_INLINE_FUNCTION void add_load(const Vec3& force, const Vec3& point) {
    add_force_and_moment(force, cross(point - ref, force));
  }
};

// What every column of the batch shares: spacings, face areas, the fields' data at one offset
// per cell, and which axes are of one cell (both faces tank walls).
struct LoadGrid {
  Real h[3], area[3], dv, half_lx, half_ly, rho;
  const Real *fp, *pp, *up, *vp, *wp;
  const unsigned char* lq;
  const unsigned char* open_of[3];
  CellOffsets at;
  long stride[3];
  bool thin[3];

  // The cell-centre velocity, the mean of the cell's two faces along each axis (zero along an
  // axis of one cell, whose faces are walls).
  KOKKOS_FORCEINLINE_FUNCTION Vec3 cell_velocity(long o) const {
    return Vec3{thin[0] ? Real(0) : Real(0.5) * (up[o] + up[o - at.i]),
                thin[1] ? Real(0) : Real(0.5) * (vp[o] + vp[o - at.j]),
                thin[2] ? Real(0) : Real(0.5) * (wp[o] + wp[o - 1])};
  }
};

// A liquid cell next to a wall or member, or the surface cell of a one-cell axis, at cell
// centre xc with pressure pc, body force fb, and (top: the surface cell) its interface theta
// cells above the centre.
struct WallCell {
  long o;
  Vec3 xc, fb;
  Real pc, theta;
  bool top;
};

// The two walls of an axis a of one cell, together: the cell-centre pressure cancels between
// them, and so does the surface cell's hydrostatic profile (equal and opposite at the same
// height); what is left is the wall-to-centre difference, rho f_a h_a / 2 on each, a force
// rho f_a times the wet volume along the axis, through the centre of the wet part of the cell
// (a force along the axis has no moment from the offset along it). The liquid cannot move along
// that axis, so the walls also hold the Coriolis force's component along it, -2 (Omega x u)_a,
// which the pressure carries in a tank of more cells.
KOKKOS_FORCEINLINE_FUNCTION void add_thin_walls(const LoadGrid& grid, const TankFrame& frame,
                                                const WallCell& cell, int a, ColumnSums& sums) {
  const Real fcomp[3] = {cell.fb.x, cell.fb.y, cell.fb.z};
  const Real wet_share = cell.top ? cell.theta + Real(0.5) : Real(1);
  Vec3 centre = cell.xc;
  if (cell.top)
    centre.z = cell.xc.z - Real(0.5) * grid.h[2] + Real(0.5) * wet_share * grid.h[2];
  const Vec3 coriolis = Real(-2) * cross(frame.omega, grid.cell_velocity(cell.o));
  const Real push = grid.rho * (fcomp[a] + component(coriolis, a)) * grid.dv * wet_share;
  sums.add_load(along_axis(a, push), centre);
}

// Every closed face of the cell: the wall pressure p_c + rho f_a sd h_a / 2 at the face centre;
// a vertical face of the surface cell carries its hydrostatic profile instead.
KOKKOS_FORCEINLINE_FUNCTION void add_wall_faces(const LoadGrid& grid, const TankFrame& frame,
                                                const WallCell& cell, ColumnSums& sums) {
  const Real fcomp[3] = {cell.fb.x, cell.fb.y, cell.fb.z};
  const Real* const h = grid.h;
  for (int m = 0; m < 6; ++m) {
    const int a = m / 2, sd = (m % 2) ? -1 : 1;
    if (grid.thin[a]) {
      if (sd > 0)
        add_thin_walls(grid, frame, cell, a, sums);
      continue;
    }
    // The face on side sd of the cell along a: stored at the cell's index, or the one below.
    if (grid.open_of[a][sd > 0 ? cell.o : cell.o - grid.stride[a]])
      continue;
    auto add_face = [&](Real pw, Vec3 point) {
      if (a == 0)
        point.x += sd * Real(0.5) * h[0];
      if (a == 1)
        point.y += sd * Real(0.5) * h[1];
      if (a == 2)
        point.z += sd * Real(0.5) * h[2];
      const Real push = sd * pw * grid.area[a];
      sums.add_load(along_axis(a, push), point);
    };
    if (cell.top && a != 2) {
      // The hydrostatic profile acting at a third of the wet height, plus the wall-to-centre
      // difference rho f_a h_a / 2 uniform over the wet height (without it a one-cell axis
      // would lose the top cell's share of m f_a).
      const Real theta = cell.theta;
      const Real wet = (theta + Real(0.5)) * h[2];
      Vec3 point = cell.xc;
      point.z = cell.xc.z - Real(0.5) * h[2] + wet / Real(3);
      add_face(cell.pc * (theta + Real(0.5)) * (theta + Real(0.5)) / (Real(2) * theta), point);
      point.z = cell.xc.z - Real(0.5) * h[2] + wet / Real(2);
      add_face(grid.rho * fcomp[a] * sd * Real(0.5) * h[a] * wet / h[2], point);
    } else {
      add_face(cell.pc + grid.rho * fcomp[a] * sd * Real(0.5) * h[a], cell.xc);
    }
  }
}

// The cut cells' geometry as the loads read it (GeometryFields, kernels/slosh/cut_cells.hpp).
template <class MemorySpace> struct CutLoadGeometry {
  const Real *open = nullptr, *area_y = nullptr, *area_z = nullptr;
  Kokkos::View<int***, Kokkos::LayoutRight, MemorySpace> index;
  Kokkos::View<int*, MemorySpace> vertices;
  Kokkos::View<Real* [cut_cell_max_vertices][2], MemorySpace> outline;
  Kokkos::View<unsigned char* [cut_cell_max_vertices], MemorySpace> wall;
  Kokkos::View<Real* [2], MemorySpace> centroid;
};

// The walls of liquid cut cell c (open part `open` of the cell): each wall edge of its open
// polygon carries the pressure extrapolated from the centre, p_c + rho f.(r - r_c), which is
// exact for hydrostatics, over the part of it where that is positive (the gas above the surface
// carries none), with the exact force and moment of a linear pressure on a segment:
// F = dx l p_mean n, M = dx [(r_mid - ref) x F / dx + (p_b - p_a) l^2 / 12 t x n], t x n = -e_x.
// The x ends (walls or members, of area open dy dz) and the members across the cut cell's
// y and z faces carry p_c + rho f_a sd h_a / 2 as whole cells' faces do; a one-cell x axis carries
// rho (f_x + Coriolis) times the cell's liquid, through its open part's centroid.
template <class CutGeometryView>
KOKKOS_INLINE_FUNCTION void add_cut_cell_walls(const LoadGrid& grid, const TankFrame& frame,
                                               const WallCell& cell, const CutGeometryView& cut,
                                               int c, Real open, Real fraction, ColumnSums& sums) {
  const Real dx = grid.h[0];
  const Vec3 centroid{cell.xc.x, cut.centroid(c, 0), cut.centroid(c, 1)};
  const int n = cut.vertices(c);
  for (int v = 0; v < n; ++v) {
    if (!cut.wall(c, v))
      continue;
    const int w = v + 1 == n ? 0 : v + 1;
    Vec3 a{cell.xc.x, cut.outline(c, v, 0), cut.outline(c, v, 1)};
    Vec3 e{cell.xc.x, cut.outline(c, w, 0), cut.outline(c, w, 1)};
    Real pa = cell.pc + grid.rho * dot(cell.fb, a - cell.xc);
    Real pe = cell.pc + grid.rho * dot(cell.fb, e - cell.xc);
    if (pa <= 0 && pe <= 0)
      continue;
    // Only the wetted part, where the extrapolated pressure is positive.
    if (pa < 0 || pe < 0) {
      const Real t = pa / (pa - pe);
      const Vec3 zero = a + t * (e - a);
      if (pa < 0) {
        a = zero;
        pa = 0;
      } else {
        e = zero;
        pe = 0;
      }
    }
    const Real ly = e.y - a.y, lz = e.z - a.z;
    const Real length = kmath::sqrt(ly * ly + lz * lz);
    if (!(length > 0))
      continue;
    const Vec3 normal{0, lz / length, -ly / length}; // out of the liquid: the outline is CCW
    const Vec3 force = (dx * length * Real(0.5) * (pa + pe)) * normal;
    const Vec3 middle = Real(0.5) * (a + e);
    const Vec3 linear_part{-dx * (pe - pa) * length * length / Real(12), 0, 0};
    sums.add_force_and_moment(force, cross(middle - sums.ref, force) + linear_part);
  }
  const Real fcomp[3] = {cell.fb.x, cell.fb.y, cell.fb.z};
  if (grid.thin[0]) {
    const Vec3 coriolis = Real(-2) * cross(frame.omega, grid.cell_velocity(cell.o));
    const Real push = grid.rho * (fcomp[0] + coriolis.x) * grid.dv * open * fraction;
    sums.add_load(along_axis(0, push), centroid);
  } else {
    for (int sd = -1; sd <= 1; sd += 2) {
      if (grid.open_of[0][sd > 0 ? cell.o : cell.o - grid.stride[0]])
        continue;
      Vec3 point = centroid;
      point.x += sd * Real(0.5) * dx;
      const Real pw = cell.pc + grid.rho * dot(cell.fb, point - cell.xc);
      const Real push = sd * kmax(pw, Real(0)) * open * grid.area[0];
      sums.add_load(along_axis(0, push), point);
    }
  }
  // Members across the cut cell's faces normal to y and z (the tank's own walls are edges of
  // the outline, with zero aperture).
  for (int m = 2; m < 6; ++m) {
    const int a = m / 2, sd = (m % 2) ? -1 : 1;
    const long face = sd > 0 ? cell.o : cell.o - grid.stride[a];
    const Real aperture = a == 1 ? cut.area_y[face] : cut.area_z[face];
    if (grid.open_of[a][face] || !(aperture > 0))
      continue;
    Vec3 point = cell.xc;
    if (a == 1)
      point.y += sd * Real(0.5) * grid.h[1];
    else
      point.z += sd * Real(0.5) * grid.h[2];
    const Real pw = cell.pc + grid.rho * fcomp[a] * sd * Real(0.5) * grid.h[a];
    sums.add_load(along_axis(a, sd * kmax(pw, Real(0)) * aperture * grid.area[a]), point);
  }
}

// The full liquid cells of a 2-D tank's column away from walls and members, counted in the
// column's loop: their number, the sums of k - 1/2 and of its square (exact: small integers and
// quarters), and of their velocity and velocity times k - 1/2.
struct PlainCells {
  Real cells = 0, k = 0, k2 = 0;
  Vec3 velocity{0, 0, 0}, velocity_k{0, 0, 0};
};

// Their thin-axis walls: the force P = rho dv sum_k (f_a(k) + c_a(k)) along e_a, with f_a(k)
// = f_bottom_a + (k - 1/2) f_step_a and the Coriolis part c(k) = -2 Omega x u_c(k) linear in
// the velocity, acts along the column at the P-weighted mean of the centres, so its moment is
// (sum_k P_k (x_k - ref)) x e_a (per cell in the loop, this was 0.08 of a 400x200 step, 3x the
// rest of the loads).
KOKKOS_INLINE_FUNCTION void add_plain_thin_walls(const LoadGrid& grid, const TankFrame& frame,
                                                 const PlainCells& plain, Real x, Real y,
                                                 const Vec3& f_bottom, const Vec3& f_step,
                                                 ColumnSums& sums) {
  const Vec3 coriolis = Real(-2) * cross(frame.omega, plain.velocity);
  const Vec3 coriolis_k = Real(-2) * cross(frame.omega, plain.velocity_k);
  const Vec3 ref = sums.ref;
  const Real rho = grid.rho, dv = grid.dv, hz = grid.h[2];
  for (int a = 0; a < 3; ++a) {
    if (!grid.thin[a])
      continue;
    const Real fa0 = component(f_bottom, a), fas = component(f_step, a);
    const Real push = rho * dv * (plain.cells * fa0 + plain.k * fas + component(coriolis, a));
    // sum_k P_k z_k
    const Real push_z = rho * dv * hz * (plain.k * fa0 + plain.k2 * fas + component(coriolis_k, a));
    const Vec3 lever{(x - ref.x) * push, (y - ref.y) * push, push_z - ref.z * push};
    sums.add_force_and_moment(along_axis(a, push), cross(lever, along_axis(a, 1)));
  }
}

// Cut cell o (open part `open` > 0 of the cell, centre xc, body force `body` there, level
// fraction `level`): its liquid, with its open part's centroid, and, when it holds liquid, its
// walls from its outline.
// A cut cell on the gas side of the surface that holds liquid below it (outside the pressure
// solve) carries the hydrostatic pressure below its level surface, at height (k - 1 + level) h_z:
// its centre's value, negative where the centre is above the surface, is carried to the walls
// and cut at zero as a liquid cell's.
template <class Mem>
KOKKOS_INLINE_FUNCTION void add_cut_cell(const LoadGrid& grid, const TankFrame& frame,
                                         const CutLoadGeometry<Mem>& cut, Real level, int b, int j,
                                         int k, long o, const Vec3& xc, const Vec3& body, Real open,
                                         ColumnSums& sums) {
  const Real fc = grid.fp[o];
  const int c = cut.index(b, j, k);
  const Real liquid_volume = open * fc * grid.dv;
  sums.sum[load::volume] += liquid_volume;
  sums.sum[load::sx] += liquid_volume * xc.x;
  sums.sum[load::sy] += liquid_volume * cut.centroid(c, 0);
  sums.sum[load::sz] += liquid_volume * cut.centroid(c, 1);
  if (!(grid.lq[o] || fc > 0))
    return;
  const Real surface_above_centre = (level - Real(0.5)) * grid.h[2];
  const Real pc = grid.lq[o] ? grid.pp[o] : -grid.rho * body.z * surface_above_centre;
  const WallCell cell{o, xc, body, pc, Real(1), false};
  add_cut_cell_walls(grid, frame, cell, cut, c, open, fc, sums);
}

// A whole liquid cell with a wall or member on a face across, or the surface above (top, its
// interface theta cells above its centre): every closed face, or, when no face across is closed,
// the walls of the one-cell axes alone.
KOKKOS_FORCEINLINE_FUNCTION void add_wall_cell(const LoadGrid& grid, const TankFrame& frame,
                                               const WallCell& cell, bool no_walls_across,
                                               ColumnSums& sums) {
  if (no_walls_across) {
    for (int a = 0; a < 3; ++a)
      if (grid.thin[a])
        add_thin_walls(grid, frame, cell, a, sums);
    return;
  }
  add_wall_faces(grid, frame, cell, sums);
}

// Whether the Coriolis force has a component along a one-cell axis, which needs a rotation
// about another axis: an anti-roll tank in roll alone, or a translating tank, has none, and
// skips the velocities.
KOKKOS_FORCEINLINE_FUNCTION bool coriolis_along_thin_axis(const LoadGrid& grid, const Vec3& om) {
  return (grid.thin[0] && (om.y != 0 || om.z != 0)) || (grid.thin[1] && (om.x != 0 || om.z != 0)) ||
         (grid.thin[2] && (om.x != 0 || om.y != 0));
}

// The loads of one cell (b, i, j, k), the GPU's pattern (a cell per thread, k fastest): the
// column's terms cell by cell, each cell's body force from the frame and its one-cell axes'
// walls per cell. Its sums agree with the column's to round-off.
template <class Mem> struct CellLoads {
  LoadGrid grid;
  GridShape shape;
  BatchArray<Mem> kinematics;
  CutLoadGeometry<Mem> cut_geometry;
  LevelFraction level;
  bool cut, vertical_axis, stepping_tanks_only;

  KOKKOS_INLINE_FUNCTION void operator()(int b, int i, int j, int k, Real* acc) const {
    if (stepping_tanks_only && !takes_substep(kinematics, b))
      return;
    const long o = grid.at(b, i, j, k);
    const Real fc = grid.fp[o];
    if (fc == 0 && !grid.lq[o])
      return; // no liquid, no wall pressure (the column leaves such cells out above its top)
    const TankFrame frame = TankFrame::of(kinematics, b);
    ColumnSums sums(Vec3{kinematics(b, kin::mx), kinematics(b, kin::my), kinematics(b, kin::mz)});
    const Real* const h = grid.h;
    const Vec3 xc{(i - Real(0.5)) * h[0] - grid.half_lx, (j - Real(0.5)) * h[1] - grid.half_ly,
                  (k - Real(0.5)) * h[2]};
    const Vec3 body = frame.body_force(xc, Vec3{});
    if (cut && cut_geometry.open[o] < 1) {
      const Real open = cut_geometry.open[o];
      if (open > 0)
        add_cut_cell(grid, frame, cut_geometry, level(b, i, j, k), b, j, k, o, xc, body, open,
                     sums);
    } else {
      const Real liquid_volume = fc * grid.dv;
      sums.sum[load::volume] += liquid_volume;
      sums.sum[load::sx] += liquid_volume * xc.x;
      sums.sum[load::sy] += liquid_volume * xc.y;
      sums.sum[load::sz] += liquid_volume * xc.z;
      const unsigned char *const oxp = grid.open_of[0], *const oyp = grid.open_of[1],
                                 *const ozp = grid.open_of[2];
      const bool no_walls_across = (grid.thin[0] || (oxp[o] && oxp[o - grid.at.i])) &&
                                   (grid.thin[1] || (oyp[o] && oyp[o - grid.at.j])) &&
                                   (grid.thin[2] || (ozp[o] && ozp[o - 1]));
      const bool any_thin = grid.thin[0] || grid.thin[1] || grid.thin[2];
      const bool top = vertical_axis && ozp[o] && !grid.lq[o + 1];
      if (!grid.lq[o] || (!any_thin && no_walls_across)) {
        // the volume only
      } else if (no_walls_across && !top) {
        // The one-cell axes' walls, rho (f_a + Coriolis_a) dv, through the centre.
        const Vec3 coriolis = coriolis_along_thin_axis(grid, frame.omega)
                                  ? Real(-2) * cross(frame.omega, grid.cell_velocity(o))
                                  : Vec3{0, 0, 0};
        for (int a = 0; a < 3; ++a)
          if (grid.thin[a])
            sums.add_load(
                along_axis(a, grid.rho * (component(body, a) + component(coriolis, a)) * grid.dv),
                xc);
      } else {
        const Real theta = top ? interface_theta(level, shape, b, i, j, k, 2, 1) : Real(1);
        const WallCell cell{o, xc, body, grid.pp[o], theta, top};
        add_wall_cell(grid, frame, cell, no_walls_across, sums);
      }
    }
    for (int n = 0; n < load::count; ++n)
      acc[n] += sums.sum[n];
  }
};

} // namespace loads_detail

// Wall pressure from the cell-centre value: the normal momentum equation at a wall where
// u.n = 0 gives dp/dn = rho f.n, so p_wall = p_c + rho f_axis dir h/2 (exact for hydrostatics).
// On a vertical face of the topmost liquid cell the pressure falls linearly from the cell centre
// to zero at the interface, theta cells above the centre; the face carries the integral of that
// profile, p_c (theta + 1/2)^2 h / (2 theta) per unit width, acting at a third of the wet height.
// stepping_tanks_only: the tanks that sit the launch out add nothing (a sub-step's loads).
template <class Space>
void compute_loads(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                   const SurfaceFields<typename Space::memory_space>& surface,
                   const PressureFields<typename Space::memory_space>& pressure_solve,
                   const GeometryFields<typename Space::memory_space>& geometry,
                   const BatchScalars<typename Space::memory_space>& batch,
                   const FluidParameters& fluid,
                   const BatchArray<typename Space::memory_space>& out,
                   bool stepping_tanks_only = false) {
  using namespace loads_detail;
  const auto f = surface.fraction;
  const auto kinv = batch.kinematics;
  const GridShape gs = g;
  const bool vertical_axis = g.nz > 1;
  const int nz = g.nz;
  // Spacings, face areas and the cell volume computed once: inside the loop the compiler
  // recomputes them (two divisions each) after every store to the sums.
  const Real hx = g.dx(), hy = g.dy(), hz = g.dz(), dv = g.cell_volume();
  const CellOffsets at = CellOffsets::of(f);
  const LoadGrid grid{{hx, hy, hz},
                      {hx * hy * hz / hx, hx * hy * hz / hy, hx * hy * hz / hz},
                      dv,
                      Real(0.5) * g.lx,
                      Real(0.5) * g.ly,
                      fluid.density,
                      f.data(),
                      pressure_solve.pressure.data(),
                      flow.u.data(),
                      flow.v.data(),
                      flow.w.data(),
                      surface.liquid.data(),
                      {geometry.open_x.data(), geometry.open_y.data(), geometry.open_z.data()},
                      at,
                      {at.i, at.j, 1},
                      {g.nx == 1, g.ny == 1, g.nz == 1}};
  const bool thin_x = grid.thin[0], thin_y = grid.thin[1], thin_z = grid.thin[2];
  const bool any_thin = thin_x || thin_y || thin_z;
  const bool cut = geometry.cut;
  const auto level = LevelFraction::of(f, geometry);
  CutLoadGeometry<typename Space::memory_space> cut_geometry;
  if (cut)
    cut_geometry = {geometry.open_volume.data(), geometry.area_y.data(), geometry.area_z.data(),
                    geometry.cut_index,          geometry.cut_vertices,  geometry.cut_outline,
                    geometry.cut_wall,           geometry.cut_centroid};
  // On a CPU a column at a time: the frame, the reference point and the body force, which is
  // affine along the column, are set up once (per cell they cost more than the rest in a 2-D
  // tank, where every liquid cell carries the two walls of its one-cell axis).
  auto column = KOKKOS_LAMBDA(int b, int i, int j, Real* acc) {
    if (stepping_tanks_only && !takes_substep(kinv, b))
      return; // its sums stay zero: the caller keeps its earlier loads
    const TankFrame frame = TankFrame::of(kinv, b);
    ColumnSums sums(Vec3{kinv(b, kin::mx), kinv(b, kin::my), kinv(b, kin::mz)});
    const Real x = (i - Real(0.5)) * hx - grid.half_lx, y = (j - Real(0.5)) * hy - grid.half_ly;
    // The body force at the cell centre of layer k is f_bottom + (k - 1/2) f_step.
    const Vec3 f_bottom = frame.body_force(Vec3{x, y, 0}, Vec3{});
    const Vec3 f_step = frame.body_force(Vec3{x, y, hz}, Vec3{}) - f_bottom;
    const long base = at(b, i, j, 0);
    const Real* const fp = grid.fp;
    const unsigned char *const lq = grid.lq, *const oxp = grid.open_of[0],
                               *const oyp = grid.open_of[1], *const ozp = grid.open_of[2];
    // Above the column's highest cell with liquid in it every cell adds f = 0 to the volume
    // sums, +0 or -0 to sums that start at +0, which changes none of them: found from the top
    // and left out (at 64^3 half full, half the cells).
    int k_top = nz;
    while (k_top > 0 && fp[base + k_top] == 0)
      --k_top;
    PlainCells plain;
    const bool coriolis_along_thin = coriolis_along_thin_axis(grid, frame.omega);
    // The column's liquid, sum_k f, and its first moment along k, sum_k f (k - 1/2): x and y are
    // the column's, so the volume and its moments follow after the loop.
    Real column_fraction = 0, column_fraction_k = 0;
    for (int k = 1; k <= k_top; ++k) {
      const long o = base + k;
      const Real fc = fp[o];
      if (cut && cut_geometry.open[o] < 1) {
        const Real open = cut_geometry.open[o];
        if (open > 0)
          add_cut_cell(grid, frame, cut_geometry, level(b, i, j, k), b, j, k, o,
                       Vec3{x, y, (k - Real(0.5)) * hz}, f_bottom + (k - Real(0.5)) * f_step, open,
                       sums);
        continue;
      }
      column_fraction += fc;
      column_fraction_k += fc * (k - Real(0.5));
      if (!lq[o])
        continue;
      // Only faces closed by a wall or member carry load; most liquid cells have none, except
      // the two walls of an axis of one cell, which every liquid cell has.
      const bool no_walls_across = (thin_x || (oxp[o] && oxp[o - at.i])) &&
                                   (thin_y || (oyp[o] && oyp[o - at.j])) &&
                                   (thin_z || (ozp[o] && ozp[o - 1]));
      if (!any_thin && no_walls_across)
        continue;
      // Surface cell: gas (and an open face) above.
      const bool top = vertical_axis && ozp[o] && !lq[o + 1];
      // A 2-D tank's full liquid cells away from its walls and members carry only the one-cell
      // axis's walls, rho f_a dv each with f_a affine in k: counted here, summed in closed form
      // after the column.
      if (no_walls_across && !top) {
        const Real kc = k - Real(0.5);
        plain.cells += 1;
        plain.k += kc;
        plain.k2 += kc * kc;
        if (coriolis_along_thin) {
          const Vec3 uc = grid.cell_velocity(o);
          plain.velocity = plain.velocity + uc;
          plain.velocity_k = plain.velocity_k + kc * uc;
        }
        continue;
      }
      const WallCell cell{o,
                          Vec3{x, y, (k - Real(0.5)) * hz}, // as GridShape::xc, yc, zc
                          f_bottom + (k - Real(0.5)) * f_step,
                          grid.pp[o],
                          top ? interface_theta(level, gs, b, i, j, k, 2, 1) : Real(1),
                          top};
      add_wall_cell(grid, frame, cell, no_walls_across, sums);
    }
    sums.sum[load::volume] += column_fraction * dv;
    sums.sum[load::sx] += column_fraction * dv * x;
    sums.sum[load::sy] += column_fraction * dv * y;
    sums.sum[load::sz] += column_fraction_k * dv * hz;
    if (plain.cells > 0)
      add_plain_thin_walls(grid, frame, plain, x, y, f_bottom, f_step, sums);
    for (int n = 0; n < load::count; ++n)
      acc[n] += sums.sum[n];
  };
  const CellLoads<typename Space::memory_space> cell_loads{
      grid, gs, kinv, cut_geometry, level, cut, vertical_axis, stepping_tanks_only};
  const char* const label = "slosh::loads";
  in_loop_pattern<Space>(
      [&](auto) {
        detail::batch_cell_sum_by_team<Space, load::count>(label, g, load::count, cell_loads, out);
      },
      [&](auto) { batch_column_sum<Space>(label, g, load::count, column, out); });
}

// The pieces of every pressure sensor (api.hpp, SensorPiece), probe by probe: probe n's are
// first(n) .. first(n + 1) - 1 (none for a point probe).
template <class MemorySpace> struct SensorPieces {
  Kokkos::View<int*, MemorySpace> first;
  Kokkos::View<int* [4], MemorySpace> cell; // tank, i, j, k
  // weight, offset x, y, z, half height, half width, on a cut cell (1) or a wall face (0)
  Kokkos::View<Real* [7], MemorySpace> shape;
};

// The mean over z0 .. z1 of max(0, p(z)) for p linear from p0 at z0 to p1 at z1: the pressure is
// zero in the gas above the liquid's surface.
KOKKOS_INLINE_FUNCTION Real mean_of_positive_part(Real p0, Real p1) {
  if (p0 >= 0 && p1 >= 0)
    return Real(0.5) * (p0 + p1);
  if (p0 <= 0 && p1 <= 0)
    return 0;
  const Real high = p0 > p1 ? p0 : p1;
  const Real span = p0 > p1 ? p0 - p1 : p1 - p0;
  return Real(0.5) * high * high / span;
}

// Probes. A wave probe reads the liquid height of the cell column (b, i, j): sum_k f dz, with
// the level fraction in place of f in cut cells (grid.hpp, LevelFraction), so that the height is
// the surface's above the tank's bottom where the column crosses a chamfer.
// A point pressure probe reads the cell-centre pressure of cell (b, i, j, k). A sensor reads the
// mean pressure over its rectangle: on each piece, the pressure of the piece's cell carried to
// the piece by the hydrostatic gradient of the frame's body force, rho f, as the loads carry it
// to the walls; linear, so its mean over the piece is its value at the piece's centroid, but for
// the zero it meets at the surface, which the piece's extent along y and z resolves. Where the
// piece's cell is outside the pressure solve, a wall face's piece takes the liquid cell below
// it, and a chamfer's piece (on a cut cell, whose cell below is the wall) the hydrostatic
// pressure under the cell's level surface, as the loads do.
template <class Space>
void read_probes(const GridShape& g, const SurfaceFields<typename Space::memory_space>& surface,
                 const PressureFields<typename Space::memory_space>& pressure_solve,
                 const GeometryFields<typename Space::memory_space>& geometry,
                 const BatchScalars<typename Space::memory_space>& batch, Real rho,
                 const Kokkos::View<int* [4], typename Space::memory_space>& wave_cells,
                 const Kokkos::View<int* [4], typename Space::memory_space>& pressure_cells,
                 const SensorPieces<typename Space::memory_space>& sensors,
                 const Vector<typename Space::memory_space>& wave_out,
                 const Vector<typename Space::memory_space>& pressure_out) {
  const auto f = surface.fraction;
  const auto liquid = surface.liquid;
  const auto p = pressure_solve.pressure;
  const auto kinematics = batch.kinematics;
  const int nz = g.nz;
  const Real dz = g.dz();
  const GridShape shape = g;
  const auto wc = wave_cells, pcells = pressure_cells;
  const SensorPieces<typename Space::memory_space> pieces = sensors;
  const auto wo = wave_out, po = pressure_out;
  const auto level = LevelFraction::of(f, geometry);
  if (wc.extent(0) > 0)
    Kokkos::parallel_for(
        "slosh::probes::wave", Kokkos::RangePolicy<Space>(0, wc.extent(0)), KOKKOS_LAMBDA(int n) {
          Real height = 0;
          for (int k = 1; k <= nz; ++k)
            height += level(wc(n, 0), wc(n, 1), wc(n, 2), k);
          wo(n) = height * dz;
        });
  if (pcells.extent(0) > 0)
    Kokkos::parallel_for(
        "slosh::probes::pressure", Kokkos::RangePolicy<Space>(0, pcells.extent(0)),
        KOKKOS_LAMBDA(int n) {
          if (pieces.first(n) == pieces.first(n + 1)) {
            po(n) = p(pcells(n, 0), pcells(n, 1), pcells(n, 2), pcells(n, 3));
            return;
          }
          Real mean = 0;
          for (int e = pieces.first(n); e < pieces.first(n + 1); ++e) {
            const int b = pieces.cell(e, 0), i = pieces.cell(e, 1), j = pieces.cell(e, 2);
            int k = pieces.cell(e, 3);
            Real oz = pieces.shape(e, 3);
            const bool on_cut_cell = pieces.shape(e, 6) != 0;
            Real pc = 0;
            if (on_cut_cell) {
              if (!liquid(b, i, j, k) && !(f(b, i, j, k) > 0))
                continue; // gas: no pressure
            } else if (f(b, i, j, k) < Real(0.5)) {
              if (k == 1 || f(b, i, j, k - 1) < Real(0.5))
                continue; // gas: no pressure
              --k;
              oz += dz;
            }
            const Vec3 centre{shape.xc(i), shape.yc(j), shape.zc(k)};
            const Vec3 force = TankFrame::of(kinematics, b).body_force(centre, Vec3{0, 0, 0});
            if (on_cut_cell && !liquid(b, i, j, k))
              pc = -rho * force.z * (level(b, i, j, k) - Real(0.5)) * dz;
            else
              pc = p(b, i, j, k);
            const Real at_centroid = pc + rho * (force.x * pieces.shape(e, 1) +
                                                 force.y * pieces.shape(e, 2) + force.z * oz);
            const Real half =
                rho * force.y * pieces.shape(e, 5) + rho * force.z * pieces.shape(e, 4);
            mean +=
                pieces.shape(e, 0) * mean_of_positive_part(at_centroid - half, at_centroid + half);
          }
          po(n) = mean;
        });
}

// Adds each probe's value, weighted by its tank's sub-step (kin::dt, 0 for a tank that sat the
// launch out), to its running sum: a sample of ProbeSampling::mean is the sum over its interval
// divided by the interval.
template <class Space>
void add_probe_sums(const BatchScalars<typename Space::memory_space>& batch,
                    const Kokkos::View<int* [4], typename Space::memory_space>& cells,
                    const Vector<typename Space::memory_space>& values,
                    const Vector<typename Space::memory_space>& sums) {
  if (cells.extent(0) == 0)
    return;
  const auto kinematics = batch.kinematics;
  const auto probe_cells = cells;
  const auto value = values, sum = sums;
  Kokkos::parallel_for(
      "slosh::probes::sum", Kokkos::RangePolicy<Space>(0, probe_cells.extent(0)),
      KOKKOS_LAMBDA(int n) { sum(n) += kinematics(probe_cells(n, 0), kin::dt) * value(n); });
}

} // namespace shipslosh::slosh
