// Influence matrices of the free-surface Green function over flat panels, deep water:
//   G = 1/r + 1/r1 + 2K F(KR, K(z + zeta)) + 2 pi i K e^{K(z + zeta)} J0(KR)  (e^{-i omega t}),
// and in depth h the same plus the bottom's image 1/r2 and the smooth correction C of
// finite_depth_green.hpp. S(i, j) = int_j G dS and D(i, j) = int_j dG/dn_xi dS at the centroid of
// panel i. The Rankine and image parts are integrated exactly (rankine.hpp; the images mirror
// the panel in z = 0 and in z = -h) once per mesh, since they do not depend on the frequency; the
// smooth wave part and C by the panel's centroid rule, per frequency.
#pragma once

#include "kernels/panel/dense_gmres.hpp"
#include "kernels/panel/finite_depth_green.hpp"
#include "kernels/panel/green_wave.hpp"
#include "kernels/panel/rankine.hpp"
#include "kernels/panel/wave_table.hpp"

namespace shipslosh::panel {

// Panel j's vertices (3 for a triangle, whose last vertex repeats) and their mirror images in
// z = 0 in reversed order, so that the image stays counter-clockwise about the mirrored normal.
template <class VertexView>
KOKKOS_INLINE_FUNCTION int load_panel(const VertexView& vert, int j, Vec3* v, Vec3* mirrored) {
  for (int k = 0; k < 4; ++k)
    v[k] = Vec3{vert(j, k, 0), vert(j, k, 1), vert(j, k, 2)};
  const int nv = (v[3].x == v[2].x && v[3].y == v[2].y && v[3].z == v[2].z) ? 3 : 4;
  for (int k = 0; k < nv; ++k)
    mirrored[k] = Vec3{v[nv - 1 - k].x, v[nv - 1 - k].y, -v[nv - 1 - k].z};
  return nv;
}

// Source and dipole integrals of panel j's image in the bottom z = -h at x.
template <class VertexView>
KOKKOS_INLINE_FUNCTION void bottom_image(const Vec3& x, const VertexView& vert, int j,
                                         const Vec3& nj, Real depth, Real& s2, Real& d2) {
  Vec3 v[4], mirrored[4];
  const int nv = load_panel(vert, j, v, mirrored);
  for (int k = 0; k < nv; ++k)
    mirrored[k].z -= 2 * depth; // z -> -z - 2h, still reversed
  panel_rankine_exact(x, mirrored, nv, Vec3{nj.x, nj.y, -nj.z}, s2, d2);
}

// Source and dipole integrals of panel j at x (its Rankine part, the dipole's principal value 0
// on the panel itself) and of its image in z = 0.
template <class VertexView>
KOKKOS_INLINE_FUNCTION void rankine_and_image(const Vec3& x, const VertexView& vert, int j,
                                              const Vec3& nj, bool self, Real& s0, Real& d0,
                                              Real& s1, Real& d1) {
  Vec3 v[4], mirrored[4];
  const int nv = load_panel(vert, j, v, mirrored);
  panel_rankine_exact(x, v, nv, nj, s0, d0);
  if (self)
    d0 = 0;
  panel_rankine_exact(x, mirrored, nv, Vec3{nj.x, nj.y, -nj.z}, s1, d1);
}

template <class Mem> struct ComplexMatrices { DenseMatrix<Mem> s_re, s_im, d_re, d_im; };

// The frequency-independent part, Rankine plus image (1/r + 1/r1), and in depth h > 0 the
// bottom's image 1/r2, all exact: assembled once per mesh and reused at every frequency.
template <class Space>
void assemble_rankine_image(const PanelSet<typename Space::memory_space>& panels,
                            const DenseMatrix<typename Space::memory_space>& S,
                            const DenseMatrix<typename Space::memory_space>& D, Real depth) {
  const auto vert = panels.vertices;
  const auto cen = panels.centroid, nor = panels.normal;
  const int n = panels.count();
  const auto s_out = S, d_out = D;
  Kokkos::parallel_for(
      "panel::rankine_image::assemble",
      Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>>({0, 0}, {n, n}), KOKKOS_LAMBDA(int i, int j) {
        Real s0, d0, s1, d1;
        const Vec3 x{cen(i, 0), cen(i, 1), cen(i, 2)}, nj{nor(j, 0), nor(j, 1), nor(j, 2)};
        rankine_and_image(x, vert, j, nj, i == j, s0, d0, s1, d1);
        Real s2 = 0, d2 = 0;
        if (depth > 0)
          bottom_image(x, vert, j, nj, depth, s2, d2);
        s_out(i, j) = s0 + s1 + s2;
        d_out(i, j) = d0 + d1 + d2;
      });
}

// The wave part of G, 2K F(KR, K(z + zeta)) + 2 pi i K e^{K(z + zeta)} J0(KR), and its derivative
// along n_j (with respect to xi), integrated over panel j: by the centroid rule when x is far,
// by a 4 x 4 Gauss rule on the panel's bilinear map when near (within 3 panel sizes). The rule
// has no node at the centroid, so the logarithmic singularity of a self-term on z = 0 is
// integrated, not hit. Used where the lid meets the body, whose near field the centroid rule
// resolves too coarsely for the interior identity the lid's rows impose.
struct WaveSourceDipole {
  Complex source, dipole;
};

// What the wave part at x from a source at xi shares with the part at xi from a source at x:
// both depend on R and z + zeta only, so the table's interpolation, the Bessel functions and the
// exponential serve both pairs of a body; only the normal and the horizontal direction (reversed)
// differ. at() gives the same arithmetic, bit for bit, as evaluating each pair on its own.
struct WavePairTerms {
  Real K, ux, uy; // (ux, uy): the unit horizontal vector from xi to x (0 when above each other)
  Real source_re, source_im, dre_dX, dre_dY, dim_dX, dim_dY;

  // The source and its derivative along the source panel's normal nj; reversed: the pair seen
  // from the other panel (x and xi swapped).
  KOKKOS_INLINE_FUNCTION WaveSourceDipole at(const Vec3& nj, bool reversed) const {
    const Real hx = reversed ? -ux : ux, hy = reversed ? -uy : uy;
    WaveSourceDipole r;
    r.source = Complex{source_re, source_im};
    r.dipole = Complex{-K * hx * dre_dX * nj.x - K * hy * dre_dX * nj.y + K * dre_dY * nj.z,
                       -K * hx * dim_dX * nj.x - K * hy * dim_dX * nj.y + K * dim_dY * nj.z};
    return r;
  }
};

template <class Table>
KOKKOS_INLINE_FUNCTION WavePairTerms wave_pair_terms(const Vec3& x, const Vec3& xi, Real K,
                                                     const Table& table) {
  const Real dx = x.x - xi.x, dy = x.y - xi.y;
  const Real R = kmath::sqrt(dx * dx + dy * dy);
  const Real X = K * R, Y = K * (x.z + xi.z);
  const WaveIntegral w = wave_integral_tabulated(table, X, Y);
  Real j0, j1;
  bessel_j01(X, j0, j1);
  const Real ey = kmath::exp(Y);
  // Gradient with respect to xi: dX/dxi_h = -K (x_h - xi_h)/R, dY/dzeta = K.
  WavePairTerms t;
  t.K = K;
  t.ux = R > 0 ? dx / R : 0;
  t.uy = R > 0 ? dy / R : 0;
  t.dre_dX = 2 * K * w.dF_dX;
  t.dre_dY = 2 * K * w.dF_dY;
  t.dim_dX = -2 * pi * K * ey * j1;
  t.dim_dY = 2 * pi * K * ey * j0;
  t.source_re = 2 * K * w.F;
  t.source_im = 2 * pi * K * ey * j0;
  return t;
}

template <class Table>
KOKKOS_INLINE_FUNCTION WaveSourceDipole wave_point(const Vec3& x, const Vec3& xi, const Vec3& nj,
                                                   Real K, const Table& table) {
  return wave_pair_terms(x, xi, K, table).at(nj, false);
}

// The finite-depth correction C at x from a unit source at xi, and its derivative along n_j.
KOKKOS_INLINE_FUNCTION WaveSourceDipole depth_point(const Vec3& x, const Vec3& xi, const Vec3& nj,
                                                    const FiniteDepth& fd) {
  const Real dx = x.x - xi.x, dy = x.y - xi.y;
  const Real R = kmath::sqrt(dx * dx + dy * dy);
  const DepthCorrection c = finite_depth_correction(fd, R, x.z, xi.z);
  // dR/dxi_h = -(x_h - xi_h) / R.
  const Real ux = R > 0 ? dx / R : 0, uy = R > 0 ? dy / R : 0;
  const Real horizontal = -(ux * nj.x + uy * nj.y);
  WaveSourceDipole r;
  r.source = c.value;
  r.dipole = Complex{c.d_R.re * horizontal + c.d_zeta.re * nj.z,
                     c.d_R.im * horizontal + c.d_zeta.im * nj.z};
  return r;
}

template <class VertexView, class Table>
KOKKOS_INLINE_FUNCTION WaveSourceDipole wave_over_panel(const Vec3& x, const VertexView& vert,
                                                        int j, const Vec3& cj, const Vec3& nj,
                                                        Real area_j, Real size_j, Real K,
                                                        const Table& table) {
  const Vec3 d = x - cj;
  if (dot(d, d) > 9 * size_j * size_j) {
    const WaveSourceDipole g = wave_point(x, cj, nj, K, table);
    return {Complex{area_j * g.source.re, area_j * g.source.im},
            Complex{area_j * g.dipole.re, area_j * g.dipole.im}};
  }
  const Real gp[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                      0.8611363115940526};
  const Real gq[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                      0.3478548451374538};
  Vec3 v[4];
  for (int k = 0; k < 4; ++k)
    v[k] = Vec3{vert(j, k, 0), vert(j, k, 1), vert(j, k, 2)};
  WaveSourceDipole sum;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const Real s = gp[a], t = gp[b];
      // Bilinear map of the (possibly degenerate: triangle) quadrilateral, and its Jacobian.
      const Real w0 = (1 - s) * (1 - t) / 4, w1 = (1 + s) * (1 - t) / 4, w2 = (1 + s) * (1 + t) / 4,
                 w3 = (1 - s) * (1 + t) / 4;
      const Vec3 p = w0 * v[0] + w1 * v[1] + w2 * v[2] + w3 * v[3];
      const Vec3 ds = Real(0.25) * ((1 - t) * (v[1] - v[0]) + (1 + t) * (v[2] - v[3]));
      const Vec3 dt = Real(0.25) * ((1 - s) * (v[3] - v[0]) + (1 + s) * (v[2] - v[1]));
      const Vec3 c = cross(ds, dt);
      const Real weight = gq[a] * gq[b] * kmath::sqrt(dot(c, c));
      const WaveSourceDipole g = wave_point(x, p, nj, K, table);
      sum.source = sum.source + Complex{weight * g.source.re, weight * g.source.im};
      sum.dipole = sum.dipole + Complex{weight * g.dipole.re, weight * g.dipole.im};
    }
  return sum;
}

// The matrices at wavenumber K, collocation rows 0 .. rows - 1 (all n, or the half of a mirror-
// symmetric body whose mirror images follow it): the Rankine-image part (above) plus the wave
// part at the centroid of panel j, and in finite depth (fd active) the correction C there.
// Panels from `first_lid` on are an interior lid at z = 0 (irregular frequencies): between two
// of them S is integrated as above and D = K S, the free-surface condition dG/dzeta = K G that
// the whole G satisfies there (in finite depth too).
template <class Space>
void assemble_free_surface(const PanelSet<typename Space::memory_space>& panels, Real K,
                           const FiniteDepth fd,
                           const WaveTable<typename Space::memory_space>& wave_table,
                           const DenseMatrix<typename Space::memory_space>& rankine_image_s,
                           const DenseMatrix<typename Space::memory_space>& rankine_image_d,
                           const ComplexMatrices<typename Space::memory_space>& out, int first_lid,
                           int rows) {
  const auto cen = panels.centroid, nor = panels.normal;
  const auto area = panels.area, size = panels.size;
  const auto vert = panels.vertices;
  const int n = panels.count();
  const auto table = wave_table;
  const auto s_ri = rankine_image_s, d_ri = rankine_image_d;
  const auto sr = out.s_re, si = out.s_im, dr = out.d_re, di = out.d_im;
  // Without mirror images (rows == n) the thread of body pair (i, j), j > i, also writes pair
  // (j, i), which shares its wave terms (WavePairTerms): half the table interpolations and
  // Bessel functions. With images the rows are half (a quarter) of the panels, and each pair is
  // its own.
  const bool share_pairs = rows == n;
  // On the host, square tiles handed out as threads come free: a tile's mirrored stores then
  // fill whole cache lines, and the tiles below the diagonal, with no work, do not unbalance
  // the threads (at 2028 panels the assembly took 0.239 s with the default tiles, 0.125 s with
  // 32 x 32, 0.113 s with 64 x 64, as with 128 x 128).
  using Policy = Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>, Kokkos::Schedule<Kokkos::Dynamic>>;
  const bool on_host =
      Kokkos::SpaceAccessibility<Kokkos::HostSpace, typename Space::memory_space>::accessible;
  const Policy policy = on_host ? Policy({0, 0}, {rows, n}, {64, 64}) : Policy({0, 0}, {rows, n});
  Kokkos::parallel_for(
      "panel::free_surface::assemble", policy, KOKKOS_LAMBDA(int i, int j) {
        const bool body_pair = i < first_lid && j < first_lid;
        if (share_pairs && body_pair && j < i)
          return; // written by pair (j, i)
        const Vec3 ci{cen(i, 0), cen(i, 1), cen(i, 2)};
        const Vec3 nj{nor(j, 0), nor(j, 1), nor(j, 2)};
        const Vec3 cj{cen(j, 0), cen(j, 1), cen(j, 2)};
        // The pair's wave part: a lid row or column with the near-field rule, a body pair by the
        // centroid rule. A lid panel's dipole is K times its source (on z = 0 the Rankine-image
        // part has no vertical derivative). Then the finite-depth correction, and the stores.
        auto store = [&](int row, int col, WaveSourceDipole g, const Vec3& x, const Vec3& xi,
                         const Vec3& n_col) {
          if (fd.active()) {
            const WaveSourceDipole c = depth_point(x, xi, n_col, fd);
            g.source = g.source + Complex{area(col) * c.source.re, area(col) * c.source.im};
            g.dipole = g.dipole + Complex{area(col) * c.dipole.re, area(col) * c.dipole.im};
          }
          sr(row, col) = s_ri(row, col) + g.source.re;
          si(row, col) = g.source.im;
          if (col >= first_lid) {
            dr(row, col) = K * sr(row, col);
            di(row, col) = K * si(row, col);
          } else {
            dr(row, col) = d_ri(row, col) + g.dipole.re;
            di(row, col) = g.dipole.im;
          }
        };
        auto scaled = [&](WaveSourceDipole g, Real a) {
          g.source = Complex{a * g.source.re, a * g.source.im};
          g.dipole = Complex{a * g.dipole.re, a * g.dipole.im};
          return g;
        };
        if (!body_pair) {
          store(i, j, wave_over_panel(ci, vert, j, cj, nj, area(j), size(j), K, table), ci, cj, nj);
          return;
        }
        const WavePairTerms terms = wave_pair_terms(ci, cj, K, table);
        store(i, j, scaled(terms.at(nj, false), area(j)), ci, cj, nj);
        if (share_pairs && j != i) {
          const Vec3 ni{nor(i, 0), nor(i, 1), nor(i, 2)};
          store(j, i, scaled(terms.at(ni, true), area(i)), cj, ci, ni);
        }
      });
}

// The same Green function from the body's panels j < body_panels at field points in the fluid
// (z <= 0, off the body): S(p, j) = int_j G(x_p, xi) dS, D(p, j) = int_j dG/dn_xi dS, for the
// representation phi(x) = (D phi - S dphi/dn) / (4 pi) of the potential there. The wave part is
// integrated by the near-field rule within 3 panel sizes of the point (the free-surface points
// next to the waterline), by the centroid rule beyond.
template <class Space>
void assemble_field(
    const PanelSet<typename Space::memory_space>& panels,
    const Kokkos::View<Real* [3], Kokkos::LayoutRight, typename Space::memory_space>& points,
    Real K, const FiniteDepth fd, const WaveTable<typename Space::memory_space>& wave_table,
    int body_panels, const ComplexMatrices<typename Space::memory_space>& out) {
  const auto cen = panels.centroid, nor = panels.normal;
  const auto area = panels.area, size = panels.size;
  const auto vert = panels.vertices;
  const auto table = wave_table;
  const auto at = points;
  const auto sr = out.s_re, si = out.s_im, dr = out.d_re, di = out.d_im;
  const int np = int(points.extent(0));
  Kokkos::parallel_for(
      "panel::field::assemble",
      Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>>({0, 0}, {np, body_panels}),
      KOKKOS_LAMBDA(int p, int j) {
        const Vec3 x{at(p, 0), at(p, 1), at(p, 2)};
        const Vec3 nj{nor(j, 0), nor(j, 1), nor(j, 2)}, cj{cen(j, 0), cen(j, 1), cen(j, 2)};
        Real s0, d0, s1, d1;
        rankine_and_image(x, vert, j, nj, false, s0, d0, s1, d1);
        Real s2 = 0, d2 = 0;
        if (fd.active())
          bottom_image(x, vert, j, nj, fd.depth, s2, d2);
        WaveSourceDipole g = wave_over_panel(x, vert, j, cj, nj, area(j), size(j), K, table);
        if (fd.active()) {
          const WaveSourceDipole c = depth_point(x, cj, nj, fd);
          g.source = g.source + Complex{area(j) * c.source.re, area(j) * c.source.im};
          g.dipole = g.dipole + Complex{area(j) * c.dipole.re, area(j) * c.dipole.im};
        }
        sr(p, j) = s0 + s1 + s2 + g.source.re;
        si(p, j) = g.source.im;
        dr(p, j) = d0 + d1 + d2 + g.dipole.re;
        di(p, j) = g.dipole.im;
      });
}

// The infinite-frequency limit: phi = 0 on z = 0, G = 1/r - 1/r1 (Rankine minus image), real;
// in finite depth (fd its infinite-frequency parameters) plus 1/r2 and the smooth correction.
template <class Space>
void assemble_infinite_frequency(const PanelSet<typename Space::memory_space>& panels,
                                 const DenseMatrix<typename Space::memory_space>& S,
                                 const DenseMatrix<typename Space::memory_space>& D,
                                 const FiniteDepth fd) {
  const auto vert = panels.vertices;
  const auto cen = panels.centroid, nor = panels.normal;
  const auto area = panels.area;
  const int n = panels.count();
  const auto s_out = S, d_out = D;
  Kokkos::parallel_for(
      "panel::infinite_frequency::assemble",
      Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>>({0, 0}, {n, n}), KOKKOS_LAMBDA(int i, int j) {
        Real s0, d0, s1, d1;
        const Vec3 x{cen(i, 0), cen(i, 1), cen(i, 2)}, nj{nor(j, 0), nor(j, 1), nor(j, 2)};
        rankine_and_image(x, vert, j, nj, i == j, s0, d0, s1, d1);
        s_out(i, j) = s0 - s1;
        d_out(i, j) = d0 - d1;
        if (fd.active()) {
          Real s2, d2;
          bottom_image(x, vert, j, nj, fd.depth, s2, d2);
          const WaveSourceDipole c = depth_point(x, Vec3{cen(j, 0), cen(j, 1), cen(j, 2)}, nj, fd);
          s_out(i, j) += s2 + area(j) * c.source.re;
          d_out(i, j) += d2 + area(j) * c.dipole.re;
        }
      });
}

} // namespace shipslosh::panel

namespace shipslosh::panel {

// The sign of image k of a panel (bit 0: mirrored in y, bit 1: in x) in the potential of parity
// class c (bit 0: odd in y, bit 1: odd in x): -1 when they share an odd number of mirrors.
KOKKOS_INLINE_FUNCTION Real image_sign(int parity_class, int image) {
  int odd = parity_class & image;
  odd ^= odd >> 1;
  return (odd & 1) ? Real(-1) : Real(1);
}

// The system of one parity class of a body with `images` mirror images (1: none; 2: y; 4: x and
// y, image k of panel a being a + k q, q = body panels / images), from matrices assembled over
// its first rows: A(a, b) = sum_k s_k (diag(a) delta(a, b + k q) - D(a, b + k q)) and
// S(a, b) = sum_k s_k S(a, b + k q), s_k = -1 where class and image share an odd number of
// mirrors. With one image A is every row and column (a lid's included: diag -4 pi there) and S
// the body's columns.
template <class Space>
void build_parity_system(const ComplexMatrices<typename Space::memory_space>& m, int body_panels,
                         int images, int parity_class,
                         const ComplexMatrix<typename Space::memory_space>& A,
                         const ComplexMatrix<typename Space::memory_space>& S) {
  const int rows = int(A.extent(0)), cols = int(A.extent(1)), s_cols = int(S.extent(1));
  const int q = images > 1 ? body_panels / images : 0, nb = body_panels;
  const auto sr = m.s_re, si = m.s_im, dr = m.d_re, di = m.d_im;
  // On the host, tiles of whole cache lines along the rows (the default tiles are narrow).
  using Policy = Kokkos::MDRangePolicy<Space, Kokkos::Rank<2>>;
  const bool on_host =
      Kokkos::SpaceAccessibility<Kokkos::HostSpace, typename Space::memory_space>::accessible;
  const Policy policy =
      on_host ? Policy({0, 0}, {rows, cols}, {4, 256}) : Policy({0, 0}, {rows, cols});
  Kokkos::parallel_for(
      "panel::parity_system", policy, KOKKOS_LAMBDA(int a, int b) {
        const Real pi2 = 2 * Real(3.14159265358979323846);
        if (images == 1) {
          A(a, b) = Cplx((a == b ? (a < nb ? pi2 : -2 * pi2) : Real(0)) - dr(a, b), -di(a, b));
          if (b < s_cols)
            S(a, b) = Cplx(sr(a, b), si(a, b));
          return;
        }
        Cplx lhs(0, 0), src(0, 0);
        for (int k = 0; k < images; ++k) {
          const Real sign = image_sign(parity_class, k);
          const int j = b + k * q;
          lhs += sign * Cplx((a == j ? pi2 : Real(0)) - dr(a, j), -di(a, j));
          src += sign * Cplx(sr(a, j), si(a, j));
        }
        A(a, b) = lhs;
        S(a, b) = src;
      });
}

} // namespace shipslosh::panel
