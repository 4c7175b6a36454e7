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

// Predictor of the component normal to Axis, a column of faces along k at a time. Axis is a
// compile-time constant, so the strides and spacings are constants of the kernel; what is fixed
// along a column (the kinematics, the neighbour offsets along i and j, the face's x and y) is
// set once per column; the spacings enter as inverses (a division per term cost more than the
// rest of the face). The velocity components are read through raw pointers at one linear offset
// per face: all fields of a batch have the same extents. 1.6x faster than a per-face kernel
// with the axis a run-time value, to round-off the same result (docs/benchmarks.md,
// 2026-12-17). The frame's force apart from Coriolis is affine along the column, so a face
// costs an add and a multiply for it and Coriolis only its own component; the Laplacian is
// compiled in only for a viscous liquid: together another 1.2-1.3x. A branch-free version
// that GCC vectorises was 2-3x slower: it has to compute both upwind sides and the gas faces
// too, and the default x86-64 target has two lanes.
template <class Space, int Axis, bool Tvd, bool Viscous, int ThinAxis>
void predict_component(const GridShape& g, const FlowFields<typename Space::memory_space>& flow,
                       const SurfaceFields<typename Space::memory_space>& surface,
                       const GeometryFields<typename Space::memory_space>& geometry,
                       const BatchScalars<typename Space::memory_space>& batch,
                       const FluidParameters& fluid) {
  const unsigned char* const liquid = surface.liquid.data();
  const auto kinv = batch.kinematics;
  const Real* const u = flow.u.data();
  const Real* const v = flow.v.data();
  const Real* const w = flow.w.data();
  Real* const out = (Axis == 0 ? flow.us : (Axis == 1 ? flow.vs : flow.ws)).data();
  const unsigned char* const open =
      (Axis == 0 ? geometry.open_x : (Axis == 1 ? geometry.open_y : geometry.open_z)).data();
  const CellOffsets at = CellOffsets::of(flow.u);
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  const Real hx = g.dx(), hy = g.dy(), hz = g.dz();
  const Real ihx = 1 / hx, ihy = 1 / hy, ihz = 1 / hz;
  const Real x0 = -Real(0.5) * g.lx, y0 = -Real(0.5) * g.ly;
  const Real nu = fluid.viscosity;
  constexpr int di = Axis == 0, dj = Axis == 1, dk = Axis == 2;
  // A 2-D tank's axis of one cell (ThinAxis 0 or 1; -1 in 3-D): that velocity component is zero
  // and so is every difference along it, and their terms are compiled out (1.2x faster at
  // 400x200; what they added was +0).
  constexpr bool across_x = ThinAxis != 0, across_y = ThinAxis != 1;
  static_assert(ThinAxis != Axis, "no velocity component along an axis of one cell");
  const CellRange faces{g.nb, 1 - di, nx + 1, 1 - dj, ny + 1, 1 - dk, nz + 1};
  for_each_column<Space>(
      "slosh::momentum::predict", faces, KOKKOS_LAMBDA(int b, int i, int j) {
        if (!takes_substep(kinv, b))
          return; // the tank sits this launch out: its velocity stays, and the projection too
        const Real dt = kinv(b, kin::dt_velocity);
        const Real* const self = Axis == 0 ? u : (Axis == 1 ? v : w);
        const long stride[3] = {at.i, at.j, 1};
        const long across = stride[Axis]; // the cell on the other side of the face
        const TankFrame frame = TankFrame::of(kinv, b);
        // Neighbours of the same component along i and j, fixed over the column: outside the
        // face array (0..n along its axis, 1..n across) the face's own value (free slip, offset
        // 0; the TVD reconstruction first order there). Along an axis of one cell all are 0.
        const int n[2] = {nx, ny}, c[2] = {i, j};
        long up[2], dn[2], up2[2], dn2[2];
        for (int d = 0; d < 2; ++d) {
          const int lowest = d == Axis ? 0 : 1;
          up[d] = c[d] + 1 <= n[d] ? stride[d] : 0;
          dn[d] = c[d] - 1 >= lowest ? -stride[d] : 0;
          up2[d] = c[d] + 2 <= n[d] ? 2 * stride[d] : 0;
          dn2[d] = c[d] - 2 >= lowest ? -2 * stride[d] : 0;
        }
        const int k_lowest = Axis == 2 ? 0 : 1;
        // The face centre: at a face index along Axis, at a cell centre across it.
        const Real xf = x0 + (i - (di ? Real(0) : Real(0.5))) * hx;
        const Real yf = y0 + (j - (dj ? Real(0) : Real(0.5))) * hy;
        // The frame's position-dependent force (gravity, angular and centripetal acceleration)
        // is affine in the face position, so along the column it is f0 + k * fk.
        const Real z_offset = dk ? Real(0) : Real(0.5);
        const Vec3 coriolis_free{0, 0, 0};
        const Vec3 f_at0 = frame.body_force(Vec3{xf, yf, -z_offset * hz}, coriolis_free);
        const Vec3 f_at1 = frame.body_force(Vec3{xf, yf, (1 - z_offset) * hz}, coriolis_free);
        const Real f0 = Axis == 0 ? f_at0.x : (Axis == 1 ? f_at0.y : f_at0.z);
        const Real fk = (Axis == 0 ? f_at1.x : (Axis == 1 ? f_at1.y : f_at1.z)) - f0;
        const Real two_ox = 2 * frame.omega.x, two_oy = 2 * frame.omega.y,
                   two_oz = 2 * frame.omega.z;
        const long base = at(b, i, j, 0);
        // Along k, the face k + 1/2 reconstructed at this face from one side is the face
        // k' - 1/2 of the next face from the same side, with the same three values (away from
        // the column's ends, where a missing neighbour is replaced by each face's own value):
        // carried, it spares one of the two Koren faces of the k direction.
        Real carried_from_below = 0, carried_from_above = 0;
        bool have_from_below = false, have_from_above = false;
        // Above the highest face that touches liquid, every face keeps its velocity (the gas
        // branch below): copied in a loop of their own, those faces cost less than the main
        // loop's tests (the predictor 3 % faster at 64^3 half full; the same result).
        const int k_end = end_of_wet_faces(liquid, base, across, faces.k0, faces.k1);
        for (int k = k_end; k < faces.k1; ++k)
          out[base + k] = self[base + k];
        for (int k = faces.k0; k < k_end; ++k) {
          const long o = base + k;
          const Real uc = self[o];
          // Faces closed, or with gas on both sides, keep their velocity.
          if (!open[o] || !(liquid[o] || liquid[o + across])) {
            out[o] = uc;
            have_from_below = have_from_above = false;
            continue;
          }
          // Velocity vector at the face: own component plus the 4-point means of the others
          // around it (cells c and c + e_axis, faces c - e_other and c along `other`); along an
          // axis of one cell that component is zero everywhere.
          const Real vx =
              Axis == 0  ? uc
              : across_x ? Real(0.25) * (u[o] + u[o - at.i] + u[o + across] + u[o + across - at.i])
                         : Real(0);
          const Real vy =
              Axis == 1  ? uc
              : across_y ? Real(0.25) * (v[o] + v[o - at.j] + v[o + across] + v[o + across - at.j])
                         : Real(0);
          const Real vz =
              Axis == 2 ? uc : Real(0.25) * (w[o] + w[o - 1] + w[o + across] + w[o + across - 1]);
          // Neighbours along k; beyond the face array the face's own value.
          const Real k_up = k + 1 <= nz ? self[o + 1] : uc,
                     k_dn = k - 1 >= k_lowest ? self[o - 1] : uc;
          const Real k_upup = k + 2 <= nz ? self[o + 2] : uc,
                     k_dndn = k - 2 >= k_lowest ? self[o - 2] : uc;
          const Real i_up = across_x ? self[o + up[0]] : uc, i_dn = across_x ? self[o + dn[0]] : uc;
          const Real j_up = across_y ? self[o + up[1]] : uc, j_dn = across_y ? self[o + dn[1]] : uc;
          Real k_difference;
          if constexpr (Tvd) {
            // upwind_difference along k, with the carried face where it is the same.
            if (vz > 0) {
              const Real lower = have_from_below && k - 2 >= k_lowest
                                     ? carried_from_below
                                     : koren_face(k_dndn, k_dn, uc);
              carried_from_below = koren_face(k_dn, uc, k_up);
              k_difference = carried_from_below - lower;
              have_from_below = true;
              have_from_above = false;
            } else {
              const Real lower =
                  have_from_above && k + 1 <= nz ? carried_from_above : koren_face(k_up, uc, k_dn);
              carried_from_above = koren_face(k_upup, k_up, uc);
              k_difference = carried_from_above - lower;
              have_from_above = true;
              have_from_below = false;
            }
          } else {
            k_difference = upwind_difference<Tvd>(vz, uc, k_up, k_dn, k_upup, k_dndn);
          }
          const Real adv_x = across_x
                                 ? vx *
                                       upwind_difference<Tvd>(vx, uc, i_up, i_dn, self[o + up2[0]],
                                                              self[o + dn2[0]]) *
                                       ihx
                                 : Real(0);
          const Real adv_y = across_y
                                 ? vy *
                                       upwind_difference<Tvd>(vy, uc, j_up, j_dn, self[o + up2[1]],
                                                              self[o + dn2[1]]) *
                                       ihy
                                 : Real(0);
          const Real adv = adv_x + adv_y + vz * k_difference * ihz;
          // Coriolis, -2 (Omega x u), this component only.
          const Real coriolis =
              Axis == 0 ? two_oz * vy - two_oy * vz
                        : (Axis == 1 ? two_ox * vz - two_oz * vx : two_oy * vx - two_ox * vy);
          Real rate = f0 + Real(k) * fk + coriolis - adv;
          // A plain if on the template constant (folded all the same): nvcc refuses a device
          // lambda whose first use of a captured variable lies inside `if constexpr`.
          if (Viscous) {
            const Real lap_x = across_x ? (i_up - Real(2) * uc + i_dn) * (ihx * ihx) : Real(0);
            const Real lap_y = across_y ? (j_up - Real(2) * uc + j_dn) * (ihy * ihy) : Real(0);
            const Real lap = lap_x + lap_y + (k_up - Real(2) * uc + k_dn) * (ihz * ihz);
            rate += nu * lap;
          }
          out[o] = uc + dt * rate;
        }
      });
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
