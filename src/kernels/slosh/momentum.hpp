// Explicit momentum predictor on the staggered grid: u* = u + dt (-(u.grad)u + f + nu lap u),
// upwind-biased advection (TVD, or first-order upwind), body force of the accelerating tank frame
// at the face.
#pragma once

#include "kernels/slosh/grid.hpp"

namespace shipslosh::slosh {

struct FluidParameters {
  Real density = 1000;        // [kg/m^3]
  Real viscosity = 0;         // kinematic [m^2/s]
};


enum class Advection {
  tvd,     // MUSCL with Koren's limiter: third order where the velocity is smooth, TVD at extrema
  upwind,  // first order: its numerical viscosity |u| h / 2 makes the error first order in h
};

// The value at the face between u0 and u1, reconstructed from the upwind side (um is upwind of
// u0): u0 + phi(r) (u0 - um) / 2 with Koren's limiter phi(r) = max(0, min(2r, (1 + 2r)/3, 2)),
// r = (u1 - u0) / (u0 - um); at an extremum (r <= 0) the upwind value. For r > 0 the three
// terms share the sign of u0 - um, so phi (u0 - um) / 2 = sign * min(|u1 - u0|,
// |u0 - um + 2 (u1 - u0)| / 6, |u0 - um|), without a division.
KOKKOS_INLINE_FUNCTION Real koren_face(Real um, Real u0, Real u1) {
  const Real behind = u0 - um, ahead = u1 - u0;
  if (behind * ahead <= 0) return u0;
  const Real step = kmin(kmath::abs(ahead), kmin(kmath::abs(behind + Real(2) * ahead) / Real(6), kmath::abs(behind)));
  return behind > 0 ? u0 + step : u0 - step;
}

// The kernel reads the velocity components through raw pointers and one linear offset per face
// (every field of a batch has the same extents): selecting a View per face, as a component
// loop inside the kernel would, copies it, and each View does its own index arithmetic.
template <class Space>
void predict_velocity(const GridShape& g, const SloshFields<typename Space::memory_space>& s,
                      const FluidParameters& fluid, Real dt, Advection advection = Advection::tvd) {
  const unsigned char* liquid = s.liquid.data();
  const auto kinv = s.kinematics;
  const Real* const u = s.u.data();
  const Real* const v = s.v.data();
  const Real* const w = s.w.data();
  const CellOffsets at = CellOffsets::of(s.u);
  const GridShape gs = g;
  const Real nu = fluid.viscosity;
  const bool tvd = advection == Advection::tvd;
  for (int axis = 0; axis < 3; ++axis) {
    // Along an axis of one cell both faces are walls: that component stays zero (fill() zeroes it).
    if (g.cells(axis) == 1) continue;
    Real* const out = (axis == 0 ? s.us : (axis == 1 ? s.vs : s.ws)).data();
    const unsigned char* open = (axis == 0 ? s.open_x : (axis == 1 ? s.open_y : s.open_z)).data();
    const Real* const self = axis == 0 ? u : (axis == 1 ? v : w);
    const int di = axis == 0 ? 1 : 0, dj = axis == 1 ? 1 : 0, dk = axis == 2 ? 1 : 0;
    const CellRange faces{g.nb, 1 - di, g.nx + 1, 1 - dj, g.ny + 1, 1 - dk, g.nz + 1};
    for_each_cell<Space>(
        "slosh::momentum::predict", faces, KOKKOS_LAMBDA(int b, int i, int j, int k) {
          const long stride[3] = {at.i, at.j, 1};
          const int n[3] = {gs.nx, gs.ny, gs.nz};
          const long o = at(b, i, j, k);
          const long across = stride[axis];  // the cell on the other side of this face
          if (!open[o] || !(liquid[o] || liquid[o + across])) {
            out[o] = self[o];
            return;
          }
          const Real h[3] = {gs.dx(), gs.dy(), gs.dz()};
          // Velocity vector at this face: own component plus the 4-point means of the others
          // (an axis of one cell has walls on both sides: that component is zero).
          Real vel[3] = {0, 0, 0};
          vel[axis] = self[o];
          for (int other = 0; other < 3; ++other) {
            if (other == axis || n[other] == 1) continue;
            const Real* ov = other == 0 ? u : (other == 1 ? v : w);
            const long so = stride[other];
            // The other component's faces around this face: cells (c) and (c + e_axis), faces
            // (c - e_other) and (c) along `other`.
            vel[other] = Real(0.25) * (ov[o] + ov[o - so] + ov[o + across] + ov[o + across - so]);
          }
          // Advection (u . grad) u_axis. Neighbours outside this component's face array (index
          // 0..n along its axis, 1..n across) take the face's own value (free slip), which makes
          // the TVD reconstruction first order there; along an axis of one cell the terms vanish.
          const Real uc = self[o];
          const int c[3] = {i, j, k};
          Real adv = 0;
          Real lap = 0;
          for (int d = 0; d < 3; ++d) {
            if (n[d] == 1) continue;
            const int lowest = d == axis ? 0 : 1;
            const long sd = stride[d];
            const Real up = c[d] + 1 <= n[d] ? self[o + sd] : uc;
            const Real dn = c[d] - 1 >= lowest ? self[o - sd] : uc;
            Real grad;
            if (tvd) {
              // Faces c + 1/2 and c - 1/2 reconstructed from the side vel[d] comes from.
              if (vel[d] > 0) {
                const Real dn2 = c[d] - 2 >= lowest ? self[o - 2 * sd] : uc;
                grad = (koren_face(dn, uc, up) - koren_face(dn2, dn, uc)) / h[d];
              } else {
                const Real up2 = c[d] + 2 <= n[d] ? self[o + 2 * sd] : uc;
                grad = (koren_face(up2, up, uc) - koren_face(up, uc, dn)) / h[d];
              }
            } else {
              grad = vel[d] > 0 ? (uc - dn) / h[d] : (up - uc) / h[d];
            }
            adv += vel[d] * grad;
            lap += (up - Real(2) * uc + dn) / (h[d] * h[d]);
          }
          const Vec3 x{axis == 0 ? gs.xf(i) : gs.xc(i), axis == 1 ? gs.yf(j) : gs.yc(j),
                       axis == 2 ? gs.zf(k) : gs.zc(k)};
          const Vec3 fb = body_force(kinv, b, x, Vec3{vel[0], vel[1], vel[2]});
          const Real fa = axis == 0 ? fb.x : (axis == 1 ? fb.y : fb.z);
          out[o] = uc + dt * (-adv + fa + nu * lap);
        });
  }
}

}  // namespace shipslosh::slosh
