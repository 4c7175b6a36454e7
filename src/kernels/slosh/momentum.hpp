// Explicit momentum predictor on the staggered grid: u* = u + dt (-(u.grad)u + f + nu lap u),
// first-order upwind advection, body force of the accelerating tank frame at the face.
#pragma once

#include "kernels/slosh/grid.hpp"

namespace shipslosh::slosh {

struct FluidParameters {
  Real density = 1000;        // [kg/m^3]
  Real viscosity = 0;         // kinematic [m^2/s]
};


template <class Space>
void predict_velocity(const GridShape& g, const SloshFields<typename Space::memory_space>& s,
                      const FluidParameters& fluid, Real dt) {
  const auto liquid = s.liquid;
  const auto kinv = s.kinematics;
  const auto u = s.u, v = s.v, w = s.w;
  const GridShape gs = g;
  const Real nu = fluid.viscosity;
  for (int axis = 0; axis < 3; ++axis) {
    const auto out = axis == 0 ? s.us : (axis == 1 ? s.vs : s.ws);
    const auto open = axis == 0 ? s.open_x : (axis == 1 ? s.open_y : s.open_z);
    const int di = axis == 0 ? 1 : 0, dj = axis == 1 ? 1 : 0, dk = axis == 2 ? 1 : 0;
    const CellRange faces{g.nb, 1 - di, g.nx + 1, 1 - dj, g.ny + 1, 1 - dk, g.nz + 1};
    for_each_cell<Space>(
        "slosh::momentum::predict", faces, KOKKOS_LAMBDA(int b, int i, int j, int k) {
          const auto self = axis == 0 ? u : (axis == 1 ? v : w);
          if (!open(b, i, j, k) || !(liquid(b, i, j, k) || liquid(b, i + di, j + dj, k + dk))) {
            out(b, i, j, k) = self(b, i, j, k);
            return;
          }
          const Real h[3] = {gs.dx(), gs.dy(), gs.dz()};
          // Index limits of this component's face array; tangential neighbours outside them
          // take the face's own value (free slip).
          const int imax = gs.nx, jmax = gs.ny, kmax = gs.nz;
          const int imin = axis == 0 ? 0 : 1, jmin = axis == 1 ? 0 : 1, kmin = axis == 2 ? 0 : 1;
          auto nb_val = [&](int a, int c, int d) {
            if (a < imin || a > imax || c < jmin || c > jmax || d < kmin || d > kmax)
              return self(b, i, j, k);
            return self(b, a, c, d);
          };
          // Velocity vector at this face: own component plus the 4-point means of the others.
          Real vel[3];
          vel[axis] = self(b, i, j, k);
          for (int other = 0; other < 3; ++other) {
            if (other == axis) continue;
            const auto ov = other == 0 ? u : (other == 1 ? v : w);
            const int oi = other == 0 ? 1 : 0, oj = other == 1 ? 1 : 0, ok = other == 2 ? 1 : 0;
            // The other component's faces around this face: cells (c) and (c + e_axis), faces
            // (c - e_other) and (c) along `other`.
            vel[other] = Real(0.25) * (ov(b, i, j, k) + ov(b, i - oi, j - oj, k - ok) +
                                       ov(b, i + di, j + dj, k + dk) +
                                       ov(b, i + di - oi, j + dj - oj, k + dk - ok));
          }
          // First-order upwind advection (u . grad) u_axis.
          const Real uc = self(b, i, j, k);
          Real adv = 0;
          Real lap = 0;
          for (int d = 0; d < 3; ++d) {
            const int ei = d == 0, ej = d == 1, ek = d == 2;
            const Real up = nb_val(i + ei, j + ej, k + ek);
            const Real dn = nb_val(i - ei, j - ej, k - ek);
            const Real grad = vel[d] > 0 ? (uc - dn) / h[d] : (up - uc) / h[d];
            adv += vel[d] * grad;
            lap += (up - Real(2) * uc + dn) / (h[d] * h[d]);
          }
          const Vec3 x{axis == 0 ? gs.xf(i) : gs.xc(i), axis == 1 ? gs.yf(j) : gs.yc(j),
                       axis == 2 ? gs.zf(k) : gs.zc(k)};
          const Vec3 fb = body_force(kinv, b, x, Vec3{vel[0], vel[1], vel[2]});
          const Real fa = axis == 0 ? fb.x : (axis == 1 ? fb.y : fb.z);
          out(b, i, j, k) = uc + dt * (-adv + fa + nu * lap);
        });
  }
}

}  // namespace shipslosh::slosh
