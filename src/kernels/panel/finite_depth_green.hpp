// The finite-depth free-surface Green function as the deep-water one plus a smooth correction
// (time dependence e^{-i omega t}; water depth h, K = omega^2 / g, k0 tanh(k0 h) = K):
//   G_h = 1/r + 1/r1 + 1/r2 + 2K F(KR, K(z + zeta)) + 2 pi i K e^{K(z + zeta)} J0(KR) + C,
// r2 the distance to the source's image in the bottom, z = -2h - zeta. John's (1950) integral
// form, G_h = 1/r + 1/r2 + PV int_0^inf 2 (k + K) e^{-kh} cosh k(z + h) cosh k(zeta + h)
// / (k sinh kh - K cosh kh) J0(kR) dk + i pi Res(k0), less the deep-water function
// 1/r + PV int (k + K)/(k - K) e^{ks} J0(kR) dk + i pi Res(K), leaves
//   C = PV int_0^inf Delta(k) J0(kR) dk + i pi (r_K + r_0),
//   Delta(k) = (k + K)/P(k) [(k + K)/(k - K) e^{k(s - 2h)} + e^{-k(s + 4h)} + e^{-k(2h - d)} +
//   e^{-k(2h + d)}],
// with s = z + zeta, d = z - zeta, P(k) = (k - K) - (k + K) e^{-2kh} (zero at k0), and r_K, r_0
// the residues of Delta J0 at its two simple poles K and k0. Every exponent is at most -k(2h - |d|)
// <= -kh, so the integral ends at k ~ 35 / (2h - |d|): by Gauss-Legendre on segments that have the
// poles as end points, after subtracting r/(k - p) (whose principal value over [0, L] is
// r ln|(L - p)/p|). In the infinite-frequency limit (phi = 0 on z = 0),
//   G_inf = 1/r - 1/r1 + 1/r2 + int_0^inf [e^{k(s - 2h)} - E(k)] / (1 + e^{-2kh}) J0(kR) dk,
// E the last three exponentials above, with no poles. The 1/r2 image is the panel method's
// frequency-independent part (integrated exactly, like 1/r and 1/r1); C is smooth on the scale
// of the depth and is taken by the panels' centroid rule.
#pragma once

#include "kernels/common/compat.hpp"
#include "kernels/common/types.hpp"
#include "kernels/panel/green_wave.hpp"

namespace shipslosh::panel {

// A frequency's parameters of the correction (host-computed, passed by value to kernels).
struct FiniteDepth {
  Real depth = 0;   // h [m]; 0: deep water, no correction
  Real K = 0;       // omega^2 / g [1/m]
  Real k0 = 0;      // propagating wavenumber [1/m]
  Real upper = 0;   // end of the k integral [1/m]
  Real segment = 0; // longest Gauss segment [1/m] before the Bessel factor's own limit
  bool infinite_frequency = false;
  KOKKOS_INLINE_FUNCTION bool active() const { return depth > 0; }
};

// The correction's value and its derivatives with respect to R and to zeta (the source's height).
struct DepthCorrection {
  Complex value, d_R, d_zeta;
};

// Delta(k) (or its infinite-frequency limit) and its zeta derivative, without the Bessel factor.
// Three exponentials give all five: e^{k(s - 2h)} = e^{ks} q, e^{-k(s + 4h)} = q^2 / e^{ks},
// e^{-k(2h -+ d)} = q e^{+-kd}, q = e^{-2kh} (none underflows: k s, k d >= -70 up to the end).
KOKKOS_INLINE_FUNCTION void depth_integrand(const FiniteDepth& p, Real k, Real s, Real d,
                                            Real& value, Real& d_zeta) {
  const Real q = kmath::exp(-2 * k * p.depth), es = kmath::exp(k * s), ed = kmath::exp(k * d);
  const Real e_low = es * q, e_a = q * q / es, e_b = q * ed, e_c = q / ed;
  if (p.infinite_frequency) {
    const Real w = 1 / (1 + q);
    value = w * (e_low - e_a - e_b - e_c);
    d_zeta = w * k * (e_low + e_a + e_b - e_c);
    return;
  }
  const Real K = p.K;
  const Real a = (k + K) / ((k - K) - (k + K) * q);
  const Real lower = (k + K) / (k - K) * e_low;
  value = a * (lower + e_a + e_b + e_c);
  d_zeta = a * k * (lower - e_a - e_b + e_c);
}

// C at horizontal distance R between heights z (field) and zeta (source), both in [-h, 0].
KOKKOS_INLINE_FUNCTION DepthCorrection finite_depth_correction(const FiniteDepth& p, Real R, Real z,
                                                               Real zeta) {
  const Real gx[8] = {0.095012509837637454, 0.28160355077925892, 0.45801677765722737,
                      0.61787624440264377,  0.755404408355003,   0.86563120238783176,
                      0.9445750230732326,   0.98940093499164994};
  const Real gw[8] = {0.18945061045506859,  0.18260341504492361, 0.16915651939500262,
                      0.14959598881657676,  0.12462897125553403, 0.095158511682492591,
                      0.062253523938647706, 0.027152459411754037};
  const Real s = z + zeta, d = z - zeta, h = p.depth, K = p.K, k0 = p.k0, L = p.upper;
  // Residues of Delta J0 at K and k0 (with their R and zeta derivatives). At k0, P = 0 makes
  // (k0 + K) e^{-2 k0 h} / (k0 - K) = 1, which keeps the first term finite as k0 -> K.
  Real rK = 0, rK_R = 0, rK_z = 0, r0 = 0, r0_R = 0, r0_z = 0;
  if (!p.infinite_frequency) {
    Real j0, j1;
    bessel_j01(K * R, j0, j1);
    const Real eK = -2 * K * kmath::exp(K * s);
    rK = eK * j0;
    rK_R = -eK * K * j1;
    rK_z = K * rK;
    bessel_j01(k0 * R, j0, j1);
    const Real e0 = kmath::exp(k0 * s), ea = kmath::exp(-k0 * (s + 4 * h)),
               eb = kmath::exp(-k0 * (2 * h - d)), ec = kmath::exp(-k0 * (2 * h + d));
    const Real q = kmath::exp(-2 * k0 * h);
    const Real slope = 1 - q + 2 * h * (k0 + K) * q; // P'(k0)
    const Real c0 = (k0 + K) / slope;
    r0 = c0 * (e0 + ea + eb + ec) * j0;
    r0_R = -c0 * (e0 + ea + eb + ec) * k0 * j1;
    r0_z = c0 * k0 * (e0 - ea - eb + ec) * j0;
  }
  // Segment end points: 0, the poles (merged when they coincide), L.
  Real ends[4];
  int n_ends = 0;
  ends[n_ends++] = 0;
  if (!p.infinite_frequency) {
    const Real lo = K < k0 ? K : k0, hi = K < k0 ? k0 : K;
    if (lo < L)
      ends[n_ends++] = lo;
    if (hi < L && hi - lo > Real(1e-9) * hi)
      ends[n_ends++] = hi;
  }
  ends[n_ends++] = L;
  // The Bessel factor: k R <= 10 over a segment (the 16-point rule's degree 31 takes cos over
  // 10 radians to 1e-13).
  const Real longest = R > 0 && 10 / R < p.segment ? 10 / R : p.segment;
  Real sum = 0, sum_R = 0, sum_z = 0;
  for (int e = 0; e + 1 < n_ends; ++e) {
    const Real a = ends[e], b = ends[e + 1];
    const int pieces = 1 + int((b - a) / longest);
    const Real width = (b - a) / pieces;
    for (int piece = 0; piece < pieces; ++piece) {
      const Real mid = a + (piece + Real(0.5)) * width, half = Real(0.5) * width;
      for (int q = 0; q < 16; ++q) {
        const Real k = mid + (q < 8 ? -gx[q] : gx[q - 8]) * half;
        const Real w = gw[q < 8 ? q : q - 8] * half;
        Real f, f_z, j0, j1;
        depth_integrand(p, k, s, d, f, f_z);
        bessel_j01(k * R, j0, j1);
        Real value = f * j0, value_R = -f * k * j1, value_z = f_z * j0;
        if (!p.infinite_frequency) {
          const Real uK = 1 / (k - K), u0 = 1 / (k - k0);
          value -= rK * uK + r0 * u0;
          value_R -= rK_R * uK + r0_R * u0;
          value_z -= rK_z * uK + r0_z * u0;
        }
        sum += w * value;
        sum_R += w * value_R;
        sum_z += w * value_z;
      }
    }
  }
  DepthCorrection c;
  if (!p.infinite_frequency) {
    const Real lK = kmath::log(kmath::abs((L - K) / K)), l0 = kmath::log(kmath::abs((L - k0) / k0));
    sum += rK * lK + r0 * l0;
    sum_R += rK_R * lK + r0_R * l0;
    sum_z += rK_z * lK + r0_z * l0;
    c.value.im = pi * (rK + r0);
    c.d_R.im = pi * (rK_R + r0_R);
    c.d_zeta.im = pi * (rK_z + r0_z);
  }
  c.value.re = sum;
  c.d_R.re = sum_R;
  c.d_zeta.re = sum_z;
  return c;
}

// The correction's parameters at K (K <= 0: the infinite-frequency limit) for a body whose
// vertical extent is `height`: k0 by Newton on k tanh(kh) = K, the integral's end where the
// slowest exponential, e^{-k(2h - height)}, is below 1e-15, and segments short enough for the
// fastest, e^{-k(s + 4h)}: at most 32 e-folds each, which the 16-point rule integrates to 4e-15.
inline FiniteDepth finite_depth_parameters(Real depth, Real K, Real height) {
  FiniteDepth p;
  p.depth = depth;
  if (!(depth > 0))
    return p;
  p.infinite_frequency = !(K > 0);
  p.K = p.infinite_frequency ? 0 : K;
  if (!p.infinite_frequency) {
    Real k = K > 1 / depth ? K : kmath::sqrt(K / depth);
    for (int it = 0; it < 100; ++it) {
      const Real t = kmath::tanh(k * depth);
      const Real f = k * t - K, df = t + k * depth * (1 - t * t);
      const Real step = f / df;
      k -= step;
      if (kmath::abs(step) <= Real(1e-15) * k)
        break;
    }
    p.k0 = k;
  }
  const Real decay = 2 * depth - height > depth ? 2 * depth - height : depth;
  p.upper = Real(35) / decay;
  const Real pole = p.K > p.k0 ? p.K : p.k0;
  if (p.upper < Real(1.25) * pole)
    p.upper = Real(1.25) * pole;
  p.segment = Real(8) / depth;
  return p;
}

} // namespace shipslosh::panel
