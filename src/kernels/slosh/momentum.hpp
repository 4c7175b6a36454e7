// Explicit momentum predictor on the staggered grid: u* = u + dt (-(u.grad)u + f + nu lap u),
// upwind-biased advection (TVD, or first-order upwind), body force of the accelerating tank frame
// at the face.
#pragma once

#include "kernels/slosh/grid.hpp"

namespace shipslosh::slosh {

// The value at the face between u0 and u1, reconstructed from the upwind side (um is upwind of
// u0): u0 + phi(r) (u0 - um) / 2 with Koren's limiter phi(r) = max(0, min(2r, (1 + 2r)/3, 2)),
// r = (u1 - u0) / (u0 - um); at an extremum (r <= 0) the upwind value. For r > 0 the three
// terms share the sign of u0 - um, so phi (u0 - um) / 2 = sign * min(|u1 - u0|,
// |u0 - um + 2 (u1 - u0)| / 6, |u0 - um|), without a division.
KOKKOS_FORCEINLINE_FUNCTION Real koren_face(Real um, Real u0, Real u1) {
  const Real behind = u0 - um, ahead = u1 - u0;
  if (behind * ahead <= 0)
    return u0;
  // Same signs: |behind + 2 ahead| = |behind| + 2 |ahead|, to the bit.
  const Real b = kmath::abs(behind), a = kmath::abs(ahead);
  const Real step = kmin(a, kmin((b + Real(2) * a) * (Real(1) / Real(6)), b));
  return behind > 0 ? u0 + step : u0 - step;
}

// The difference of the faces c + 1/2 and c - 1/2 of a component along one direction, each
// reconstructed from the side the advecting velocity `a` comes from (TVD), or the first-order
// upwind difference; up/dn are the neighbours at c +- 1, up2/dn2 at c +- 2.
template <bool Tvd>
KOKKOS_FORCEINLINE_FUNCTION Real upwind_difference(Real a, Real uc, Real up, Real dn, Real up2,
                                                   Real dn2) {
  if constexpr (Tvd) {
    if (a > 0)
      return koren_face(dn, uc, up) - koren_face(dn2, dn, uc);
    return koren_face(up2, up, uc) - koren_face(up, uc, dn);
  } else {
    return a > 0 ? uc - dn : up - uc;
  }
}

template <bool Tvd> struct UpwindDifference {
  KOKKOS_FORCEINLINE_FUNCTION Real operator()(Real a, Real uc, Real up, Real dn, Real up2,
                                              Real dn2) const {
    return upwind_difference<Tvd>(a, uc, up, dn, up2, dn2);
  }
};

// Predictor of the component normal to Axis, one face at a time. Axis is a compile-time
// constant, so the strides and spacings are constants of the kernel; the spacings enter as
// inverses (a division per term cost more than the rest of the face). The velocity components
// are read through raw pointers at one linear offset per face: all fields of a batch have the
// same extents. 1.6x faster than a per-face kernel with the axis a run-time value, to round-off
// the same result (docs/benchmarks.md, 2026-12-17). The frame's force apart from Coriolis is
// affine along a column, so a face costs an add and a multiply for it and Coriolis only its own
// component; the Laplacian is compiled in only for a viscous liquid: together another
// 1.2-1.3x. A branch-free version that GCC vectorises was 2-3x slower: it has to compute both
// upwind sides and the gas faces too, and the default x86-64 target has two lanes.
template <int Axis, bool Tvd, bool Viscous, int ThinAxis> struct FacePredictor {
  static constexpr int di = Axis == 0, dj = Axis == 1, dk = Axis == 2;
  // A 2-D tank's axis of one cell (ThinAxis 0 or 1; -1 in 3-D): that velocity component is zero
  // and so is every difference along it, and their terms are compiled out (1.2x faster at
  // 400x200; what they added was +0).
  static constexpr bool across_x = ThinAxis != 0, across_y = ThinAxis != 1;
  static_assert(ThinAxis != Axis, "no velocity component along an axis of one cell");
  static constexpr int k_lowest = Axis == 2 ? 0 : 1;

  const unsigned char* liquid;
  const unsigned char* open;
  const Real *u, *v, *w, *self;
  Real* out;
  CellOffsets at;
  int nx, ny, nz;
  Real hz, ihx, ihy, ihz, x0, y0, hx, hy, nu;

  template <class Mem>
  static FacePredictor of(const GridShape& g, const FlowFields<Mem>& flow,
                          const SurfaceFields<Mem>& surface, const GeometryFields<Mem>& geometry,
                          const FluidParameters& fluid) {
    FacePredictor p;
    p.liquid = surface.liquid.data();
    p.open = (Axis == 0 ? geometry.open_x : (Axis == 1 ? geometry.open_y : geometry.open_z)).data();
    p.u = flow.u.data();
    p.v = flow.v.data();
    p.w = flow.w.data();
    p.self = Axis == 0 ? p.u : (Axis == 1 ? p.v : p.w);
    p.out = (Axis == 0 ? flow.us : (Axis == 1 ? flow.vs : flow.ws)).data();
    p.at = CellOffsets::of(flow.u);
    p.nx = g.nx;
    p.ny = g.ny;
    p.nz = g.nz;
    p.hx = g.dx();
    p.hy = g.dy();
    p.hz = g.dz();
    p.ihx = 1 / p.hx;
    p.ihy = 1 / p.hy;
    p.ihz = 1 / p.hz;
    p.x0 = -Real(0.5) * g.lx;
    p.y0 = -Real(0.5) * g.ly;
    p.nu = fluid.viscosity;
    return p;
  }

  // The faces of this component: 0..n along Axis, 1..n across.
  CellRange faces(int nb) const { return {nb, 1 - di, nx + 1, 1 - dj, ny + 1, 1 - dk, nz + 1}; }
  // The cell on the other side of a face.
  KOKKOS_INLINE_FUNCTION long across() const { return Axis == 0 ? at.i : (Axis == 1 ? at.j : 1); }

  // What is fixed along a column of faces: the step, the frame's force, the neighbours of the
  // same component along i and j.
  struct Column {
    Real dt, f0, fk, two_ox, two_oy, two_oz;
    long up[2], dn[2], up2[2], dn2[2];
    long base;
  };
  template <class KinView>
  KOKKOS_FORCEINLINE_FUNCTION Column column(const KinView& kinv, int b, int i, int j) const {
    Column c;
    c.dt = kinv(b, kin::dt_velocity);
    const TankFrame frame = TankFrame::of(kinv, b);
    // Outside the face array (0..n along its axis, 1..n across) the face's own value (free
    // slip, offset 0; the TVD reconstruction first order there).
    const long stride[2] = {at.i, at.j};
    const int n[2] = {nx, ny}, index[2] = {i, j};
    for (int d = 0; d < 2; ++d) {
      const int lowest = d == Axis ? 0 : 1;
      c.up[d] = index[d] + 1 <= n[d] ? stride[d] : 0;
      c.dn[d] = index[d] - 1 >= lowest ? -stride[d] : 0;
      c.up2[d] = index[d] + 2 <= n[d] ? 2 * stride[d] : 0;
      c.dn2[d] = index[d] - 2 >= lowest ? -2 * stride[d] : 0;
    }
    // The face centre: at a face index along Axis, at a cell centre across it. The frame's
    // position-dependent force (gravity, angular and centripetal acceleration) is affine in
    // the face position, so along the column it is f0 + k * fk.
    const Real xf = x0 + (i - (di ? Real(0) : Real(0.5))) * hx;
    const Real yf = y0 + (j - (dj ? Real(0) : Real(0.5))) * hy;
    const Real z_offset = dk ? Real(0) : Real(0.5);
    const Vec3 coriolis_free{0, 0, 0};
    const Vec3 f_at0 = frame.body_force(Vec3{xf, yf, -z_offset * hz}, coriolis_free);
    const Vec3 f_at1 = frame.body_force(Vec3{xf, yf, (1 - z_offset) * hz}, coriolis_free);
    c.f0 = Axis == 0 ? f_at0.x : (Axis == 1 ? f_at0.y : f_at0.z);
    c.fk = (Axis == 0 ? f_at1.x : (Axis == 1 ? f_at1.y : f_at1.z)) - c.f0;
    c.two_ox = 2 * frame.omega.x;
    c.two_oy = 2 * frame.omega.y;
    c.two_oz = 2 * frame.omega.z;
    c.base = at(b, i, j, 0);
    return c;
  }

  // A face closed, or with gas on both sides, keeps its velocity.
  KOKKOS_FORCEINLINE_FUNCTION bool keeps_velocity(long o) const {
    return !open[o] || !(liquid[o] || liquid[o + across()]);
  }

  // u* at face o (index k along its column) of a face that does not keep its velocity.
  // k_difference(vz, uc, up, dn, up2, dn2): the upwind difference along k (the column loop
  // carries one of its Koren faces from the face below).
  template <class KDifference>
  KOKKOS_FORCEINLINE_FUNCTION Real predicted(const Column& c, long o, int k,
                                             const KDifference& k_difference) const {
    const long across_offset = across();
    const Real uc = self[o];
    // Velocity vector at the face: own component plus the 4-point means of the others around
    // it (cells c and c + e_axis, faces c - e_other and c along `other`); along an axis of one
    // cell that component is zero everywhere.
    const Real vx =
        Axis == 0 ? uc
        : across_x
            ? Real(0.25) * (u[o] + u[o - at.i] + u[o + across_offset] + u[o + across_offset - at.i])
            : Real(0);
    const Real vy =
        Axis == 1 ? uc
        : across_y
            ? Real(0.25) * (v[o] + v[o - at.j] + v[o + across_offset] + v[o + across_offset - at.j])
            : Real(0);
    const Real vz =
        Axis == 2
            ? uc
            : Real(0.25) * (w[o] + w[o - 1] + w[o + across_offset] + w[o + across_offset - 1]);
    // Neighbours along k; beyond the face array the face's own value.
    const Real k_up = k + 1 <= nz ? self[o + 1] : uc, k_dn = k - 1 >= k_lowest ? self[o - 1] : uc;
    const Real k_upup = k + 2 <= nz ? self[o + 2] : uc,
               k_dndn = k - 2 >= k_lowest ? self[o - 2] : uc;
    const Real i_up = across_x ? self[o + c.up[0]] : uc, i_dn = across_x ? self[o + c.dn[0]] : uc;
    const Real j_up = across_y ? self[o + c.up[1]] : uc, j_dn = across_y ? self[o + c.dn[1]] : uc;
    const Real adv_x = across_x ? vx *
                                      upwind_difference<Tvd>(vx, uc, i_up, i_dn, self[o + c.up2[0]],
                                                             self[o + c.dn2[0]]) *
                                      ihx
                                : Real(0);
    const Real adv_y = across_y ? vy *
                                      upwind_difference<Tvd>(vy, uc, j_up, j_dn, self[o + c.up2[1]],
                                                             self[o + c.dn2[1]]) *
                                      ihy
                                : Real(0);
    const Real adv = adv_x + adv_y + vz * k_difference(vz, uc, k_up, k_dn, k_upup, k_dndn) * ihz;
    // Coriolis, -2 (Omega x u), this component only.
    const Real coriolis =
        Axis == 0 ? c.two_oz * vy - c.two_oy * vz
                  : (Axis == 1 ? c.two_ox * vz - c.two_oz * vx : c.two_oy * vx - c.two_ox * vy);
    Real rate = c.f0 + Real(k) * c.fk + coriolis - adv;
    if constexpr (Viscous) {
      const Real lap_x = across_x ? (i_up - Real(2) * uc + i_dn) * (ihx * ihx) : Real(0);
      const Real lap_y = across_y ? (j_up - Real(2) * uc + j_dn) * (ihy * ihy) : Real(0);
      const Real lap = lap_x + lap_y + (k_up - Real(2) * uc + k_dn) * (ihz * ihz);
      rate += nu * lap;
    }
    return uc + c.dt * rate;
  }
};

// The predictor in the CPU's pattern: a column of faces per thread. What is fixed along it is
// set up once; above the highest face that touches liquid every face keeps its velocity, and
// those faces are copied in a loop of their own, which costs less than the main loop's tests
// (the predictor 3 % faster at 64^3 half full). Along k, the face k + 1/2 reconstructed at
// this face from one side is the face k' - 1/2 of the next face from the same side, with the
// same three values (away from the column's ends, where a missing neighbour is replaced by each
// face's own value): carried, it spares one of the two Koren faces of the k direction.
template <class Space, int Axis, bool Tvd, bool Viscous, int ThinAxis>
void predict_component_by_column(const FacePredictor<Axis, Tvd, Viscous, ThinAxis>& predictor,
                                 const CellRange& faces,
                                 const BatchArray<typename Space::memory_space>& kinv) {
  for_each_column<Space>(
      "slosh::momentum::predict", faces, KOKKOS_LAMBDA(int b, int i, int j) {
        // In a local: for the compiler a store of a velocity could change a captured value.
        const auto p = predictor;
        if (!takes_substep(kinv, b))
          return; // the tank sits this launch out: its velocity stays, and the projection too
        const auto c = p.column(kinv, b, i, j);
        const int k_end = end_of_wet_faces(p.liquid, c.base, p.across(), faces.k0, faces.k1);
        for (int k = k_end; k < faces.k1; ++k)
          p.out[c.base + k] = p.self[c.base + k];
        Real carried_from_below = 0, carried_from_above = 0;
        bool have_from_below = false, have_from_above = false;
        const int nz = p.nz, k_lowest = p.k_lowest;
        for (int k = faces.k0; k < k_end; ++k) {
          const long o = c.base + k;
          if (p.keeps_velocity(o)) {
            p.out[o] = p.self[o];
            have_from_below = have_from_above = false;
            continue;
          }
          // upwind_difference along k, with the carried face where it is the same.
          const auto carried = [&](Real vz, Real uc, Real k_up, Real k_dn, Real k_upup,
                                   Real k_dndn) {
            if (!Tvd) // not `if constexpr`: nvcc refuses it around a device lambda's captures
              return upwind_difference<Tvd>(vz, uc, k_up, k_dn, k_upup, k_dndn);
            if (vz > 0) {
              const Real lower = have_from_below && k - 2 >= k_lowest
                                     ? carried_from_below
                                     : koren_face(k_dndn, k_dn, uc);
              carried_from_below = koren_face(k_dn, uc, k_up);
              have_from_below = true;
              have_from_above = false;
              return carried_from_below - lower;
            } else {
              const Real lower =
                  have_from_above && k + 1 <= nz ? carried_from_above : koren_face(k_up, uc, k_dn);
              carried_from_above = koren_face(k_upup, k_up, uc);
              have_from_above = true;
              have_from_below = false;
              return carried_from_above - lower;
            }
          };
          p.out[o] = p.predicted(c, o, k, carried);
        }
      });
}

// The predictor in the GPU's pattern: a face per thread, k fastest, so that neighbouring
// threads read neighbouring doubles; each face sets up its column's constants itself (a few
// dozen flops against its loads) and computes both Koren faces along k.
template <class Space, int Axis, bool Tvd, bool Viscous, int ThinAxis>
void predict_component_by_face(const FacePredictor<Axis, Tvd, Viscous, ThinAxis>& p,
                               const CellRange& faces,
                               const BatchArray<typename Space::memory_space>& kinv) {
  detail::for_each_cell_by_cell<Space>(
      "slosh::momentum::predict", faces, KOKKOS_LAMBDA(int b, int i, int j, int k) {
        if (!takes_substep(kinv, b))
          return;
        const auto c = p.column(kinv, b, i, j);
        const long o = c.base + k;
        p.out[o] = p.keeps_velocity(o) ? p.self[o] : p.predicted(c, o, k, UpwindDifference<Tvd>{});
      });
}

template <class Space, int Axis, bool Tvd, bool Viscous, int ThinAxis>
void predict_component(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                       const SurfaceFields<typename Space::memory_space>& surface,
                       const GeometryFields<typename Space::memory_space>& geometry,
                       const BatchScalars<typename Space::memory_space>& batch,
                       const FluidParameters& fluid) {
  const auto p = FacePredictor<Axis, Tvd, Viscous, ThinAxis>::of(g, flow, surface, geometry, fluid);
  const CellRange faces = p.faces(g.nb);
  in_loop_pattern<Space>(
      [&](auto) { predict_component_by_face<Space>(p, faces, batch.kinematics); },
      [&](auto) { predict_component_by_column<Space>(p, faces, batch.kinematics); });
}

template <class Space, bool Tvd, bool Viscous>
void predict_components(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                        const SurfaceFields<typename Space::memory_space>& surface,
                        const GeometryFields<typename Space::memory_space>& geometry,
                        const BatchScalars<typename Space::memory_space>& batch,
                        const FluidParameters& fluid) {
  if (g.nx == 1 && g.ny > 1) {
    predict_component<Space, 1, Tvd, Viscous, 0>(g, flow, surface, geometry, batch, fluid);
    if (g.nz > 1)
      predict_component<Space, 2, Tvd, Viscous, 0>(g, flow, surface, geometry, batch, fluid);
  } else if (g.ny == 1 && g.nx > 1) {
    predict_component<Space, 0, Tvd, Viscous, 1>(g, flow, surface, geometry, batch, fluid);
    if (g.nz > 1)
      predict_component<Space, 2, Tvd, Viscous, 1>(g, flow, surface, geometry, batch, fluid);
  } else {
    if (g.nx > 1)
      predict_component<Space, 0, Tvd, Viscous, -1>(g, flow, surface, geometry, batch, fluid);
    if (g.ny > 1)
      predict_component<Space, 1, Tvd, Viscous, -1>(g, flow, surface, geometry, batch, fluid);
    if (g.nz > 1)
      predict_component<Space, 2, Tvd, Viscous, -1>(g, flow, surface, geometry, batch, fluid);
  }
}

template <class Space>
void predict_velocity(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                      const SurfaceFields<typename Space::memory_space>& surface,
                      const GeometryFields<typename Space::memory_space>& geometry,
                      const BatchScalars<typename Space::memory_space>& batch,
                      const FluidParameters& fluid, Advection advection = Advection::tvd) {
  // Along an axis of one cell both faces are walls: that component stays zero (fill() zeroes it).
  const bool viscous = fluid.viscosity != 0;
  if (advection == Advection::tvd) {
    if (viscous)
      predict_components<Space, true, true>(g, flow, surface, geometry, batch, fluid);
    else
      predict_components<Space, true, false>(g, flow, surface, geometry, batch, fluid);
  } else {
    if (viscous)
      predict_components<Space, false, true>(g, flow, surface, geometry, batch, fluid);
    else
      predict_components<Space, false, false>(g, flow, surface, geometry, batch, fluid);
  }
}

} // namespace shipslosh::slosh
