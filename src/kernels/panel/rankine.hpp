// Rankine part of the panel-method influence coefficients, as Kokkos kernels.
//
// For a collocation point x and a flat panel S (vertices counter-clockwise seen from the fluid,
// unit normal n out of the body):
//   source    S(x) = int_S 1/|x - xi| dS,
//   dipole    D(x) = int_S d/dn_xi (1/|x - xi|) dS = int_S (x - xi).n / |x - xi|^3 dS,
// both exact for flat polygons near x (Newman 1986: edge logarithms and the solid angle, the
// latter by van Oosterom & Strackee's triangle formula) and by the one-point (centroid) rule
// beyond `far_ratio` panel sizes. Kernels see flat Views only.
#pragma once

#include "kernels/common/compat.hpp"
#include "kernels/common/types.hpp"

namespace shipslosh::panel {

template <class Mem> struct PanelSet {
  Kokkos::View<Real* [4][3], Kokkos::LayoutRight, Mem> vertices; // triangles repeat vertex 2
  Kokkos::View<Real*[3], Kokkos::LayoutRight, Mem> centroid, normal;
  Kokkos::View<Real*, Mem> area, size; // size: the largest distance from centroid to a vertex
  int count() const { return int(area.extent(0)); }
};

// Dense matrices for the host solver: LayoutLeft, so a host mirror maps onto Eigen.
template <class Mem> using DenseMatrix = Kokkos::View<Real**, Kokkos::LayoutLeft, Mem>;

KOKKOS_INLINE_FUNCTION Real triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Signed solid angle of triangle (a, b, c) seen from the origin: positive when the vertices
  // turn counter-clockwise seen from the origin, i.e. the normal (b-a)x(c-a) points away from it.
  const Real la = kmath::sqrt(dot(a, a)), lb = kmath::sqrt(dot(b, b)), lc = kmath::sqrt(dot(c, c));
  const Real numerator = dot(a, cross(b, c));
  const Real denominator = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return Real(2) * kmath::atan2(numerator, denominator);
}

// Source and dipole integrals of one flat panel (nv = 3 or 4 vertices) at point x.
KOKKOS_INLINE_FUNCTION void panel_rankine_exact(const Vec3& x, const Vec3* v, int nv, const Vec3& n,
                                                Real& source, Real& dipole) {
  // Solid angle subtended at x, signed with respect to n: the dipole integral is its negative
  // (the integrand (x - xi).n / r^3 is positive on the side n points to, where the vertices are
  // seen clockwise).
  const Real z = dot(x - v[0], n);
  const Vec3 diag = v[2] - v[0];
  if (kmath::abs(z) <= Real(1e-12) * kmath::sqrt(dot(diag, diag))) {
    dipole = 0; // in the panel's plane: principal value (the +-2 pi jump is the solver's)
  } else {
    Real omega = 0;
    const Vec3 r0 = v[0] - x;
    for (int k = 1; k + 1 < nv; ++k)
      omega += triangle_solid_angle(r0, v[k] - x, v[k + 1] - x);
    dipole = -omega;
  }
  // Source: sum over edges of q_k log((R_k + R_k+1 + s_k) / (R_k + R_k+1 - s_k)) - z * D,
  // with q_k the in-plane distance from x's projection to edge k (positive inside) and z the
  // height of x above the panel's plane.
  Real sum = 0;
  for (int k = 0; k < nv; ++k) {
    const Vec3 a = v[k], b = v[(k + 1) % nv];
    const Vec3 e = b - a;
    const Real s = kmath::sqrt(dot(e, e));
    if (s <= Real(0))
      continue;
    const Vec3 t = (Real(1) / s) * e;
    const Real q = dot(cross(a - x, t), n);
    const Real ra = kmath::sqrt(dot(a - x, a - x)), rb = kmath::sqrt(dot(b - x, b - x));
    const Real den = ra + rb - s;
    if (q == Real(0) || den <= Real(0))
      continue; // x on the edge's line: the term vanishes
    sum += q * kmath::log((ra + rb + s) / den);
  }
  source = sum - z * dipole;
}

// S(i, j) and D(i, j) for collocation points at the panel centroids, all pairs in parallel.
template <class Space>
void assemble_rankine(const PanelSet<typename Space::memory_space>& panels,
                      const DenseMatrix<typename Space::memory_space>& S,
                      const DenseMatrix<typename Space::memory_space>& D, Real far_ratio = 4) {
  const auto vert = panels.vertices;
  const auto cen = panels.centroid, nor = panels.normal;
  const auto area = panels.area, size = panels.size;
  const int n = panels.count();
  const auto s_out = S, d_out = D;
  Kokkos::parallel_for(
      "panel::rankine::assemble", Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>>({0, 0}, {n, n}),
      KOKKOS_LAMBDA(int i, int j) {
        const Vec3 x{cen(i, 0), cen(i, 1), cen(i, 2)};
        const Vec3 c{cen(j, 0), cen(j, 1), cen(j, 2)};
        const Vec3 nj{nor(j, 0), nor(j, 1), nor(j, 2)};
        const Vec3 d = x - c;
        const Real r = kmath::sqrt(dot(d, d));
        Real source, dipole;
        if (i != j && r > far_ratio * size(j)) {
          source = area(j) / r;
          dipole = area(j) * dot(d, nj) / (r * r * r);
        } else {
          Vec3 v[4];
          int nv = 4;
          for (int k = 0; k < 4; ++k)
            v[k] = Vec3{vert(j, k, 0), vert(j, k, 1), vert(j, k, 2)};
          if (v[3].x == v[2].x && v[3].y == v[2].y && v[3].z == v[2].z)
            nv = 3;
          panel_rankine_exact(x, v, nv, nj, source, dipole);
          if (i == j)
            dipole = 0; // principal value on a flat panel; the jump is added by the solver
        }
        s_out(i, j) = source;
        d_out(i, j) = dipole;
      });
}

} // namespace shipslosh::panel
