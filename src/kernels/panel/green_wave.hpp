// The wave part of the deep-water free-surface Green function (time dependence e^{-i omega t}):
//   G = 1/r + 1/r1 + 2K F(X, Y) + 2 pi i K e^Y J0(X),   X = K R, Y = K (z + zeta) <= 0,
//   F(X, Y) = PV int_0^inf e^{tY} J0(tX) / (t - 1) dt,
// with K = omega^2 / g, R the horizontal distance and r1 the distance to the image point.
// Writing J0(tX) = (1/pi) int_0^pi e^{i t X cos(theta)} d theta turns the principal-value
// integral into the exponential integral (Delhommeau's route; Capytaine's too):
//   F = (1/pi) int_0^pi Re[e^z (E1(z) + i pi sign(Im z))] d theta,  z = Y + i X cos(theta),
//   dF/dY = (1/pi) int Re[e^z E1(z) - 1/z] d theta,  dF/dX = (1/pi) int Re[i cos(theta) (e^z E1(z)
//   - 1/z)],
// integrated by Gauss-Legendre after removing the singular parts in closed form (below). E1 by its
// series near the origin and along the negative real axis, by the continued fraction elsewhere.
#pragma once

#include "kernels/common/compat.hpp"
#include "kernels/common/types.hpp"

namespace shipslosh::panel {

struct Complex {
  Real re = 0, im = 0;
};
KOKKOS_INLINE_FUNCTION Complex operator+(Complex a, Complex b) {
  return {a.re + b.re, a.im + b.im};
}
KOKKOS_INLINE_FUNCTION Complex operator-(Complex a, Complex b) {
  return {a.re - b.re, a.im - b.im};
}
KOKKOS_INLINE_FUNCTION Complex operator*(Complex a, Complex b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
KOKKOS_INLINE_FUNCTION Complex operator/(Complex a, Complex b) {
  const Real d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}
KOKKOS_INLINE_FUNCTION Complex cexp(Complex z) {
  const Real m = kmath::exp(z.re);
  return {m * kmath::cos(z.im), m * kmath::sin(z.im)};
}
KOKKOS_INLINE_FUNCTION Complex clog(Complex z) {
  return {Real(0.5) * kmath::log(z.re * z.re + z.im * z.im), kmath::atan2(z.im, z.re)};
}

// Exponential integral E1(z), principal branch (cut along the negative real axis).
KOKKOS_INLINE_FUNCTION Complex expint_e1(Complex z) {
  const Real modulus = kmath::sqrt(z.re * z.re + z.im * z.im);
  if (modulus + z.re < Real(15)) {
    // E1(z) = -gamma - log z - sum_{k>=1} (-z)^k / (k k!): no cancellation while |z| + Re z is
    // moderate (on the negative real axis E1 is as large as the terms).
    const Real euler_gamma = 0.57721566490153286061;
    Complex term{1, 0}, sum{0, 0};
    for (int k = 1; k < 200; ++k) {
      term = term * Complex{-z.re / k, -z.im / k};
      const Complex add = Complex{term.re / k, term.im / k};
      sum = sum + add;
      if (kmath::abs(add.re) + kmath::abs(add.im) <=
          Real(1e-17) * (kmath::abs(sum.re) + kmath::abs(sum.im)))
        break;
    }
    const Complex lz = clog(z);
    return Complex{-euler_gamma - lz.re - sum.re, -lz.im - sum.im};
  }
  // Modified Lentz evaluation of E1(z) = e^{-z} / (z + 1 - 1/(z + 3 - 4/(z + 5 - ...))).
  const Real tiny = 1e-300;
  Complex b{z.re + 1, z.im};
  Complex c{1 / tiny, 0};
  Complex d = Complex{1, 0} / b;
  Complex h = d;
  for (int i = 1; i < 500; ++i) {
    const Real an = -Real(i) * i;
    b = Complex{b.re + 2, b.im};
    d = Complex{1, 0} / (Complex{an * d.re + b.re, an * d.im + b.im});
    c = b + Complex{an, 0} / c;
    const Complex del = c * d;
    h = h * del;
    if (kmath::abs(del.re - 1) + kmath::abs(del.im) < Real(1e-16))
      break;
  }
  return h * cexp(Complex{-z.re, -z.im});
}

// J0 and J1 by the rational approximations of Hart et al. (as in Numerical Recipes' bessj0/1),
// absolute error below 1e-8 for all x >= 0.
KOKKOS_INLINE_FUNCTION void bessel_j01(Real x, Real& j0, Real& j1) {
  const Real ax = kmath::abs(x);
  if (ax < 8) {
    const Real y = x * x;
    j0 = (57568490574.0 +
          y * (-13362590354.0 +
               y * (651619640.7 + y * (-11214424.18 + y * (77392.33017 + y * (-184.9052456)))))) /
         (57568490411.0 +
          y * (1029532985.0 + y * (9494680.718 + y * (59272.64853 + y * (267.8532712 + y * 1.0)))));
    j1 = x *
         (72362614232.0 +
          y * (-7895059235.0 +
               y * (242396853.1 + y * (-2972611.439 + y * (15704.48260 + y * (-30.16036606)))))) /
         (144725228442.0 +
          y * (2300535178.0 + y * (18583304.74 + y * (99447.43394 + y * (376.9991397 + y * 1.0)))));
  } else {
    const Real z = 8 / ax, y = z * z;
    const Real x0 = ax - 0.785398164, x1 = ax - 2.356194491;
    const Real p0 = 1 + y * (-0.1098628627e-2 +
                             y * (0.2734510407e-4 + y * (-0.2073370639e-5 + y * 0.2093887211e-6)));
    const Real q0 =
        -0.1562499995e-1 +
        y * (0.1430488765e-3 + y * (-0.6911147651e-5 + y * (0.7621095161e-6 - y * 0.934935152e-7)));
    const Real p1 =
        1 +
        y * (0.183105e-2 + y * (-0.3516396496e-4 + y * (0.2457520174e-5 + y * (-0.240337019e-6))));
    const Real q1 =
        0.04687499995 +
        y * (-0.2002690873e-3 + y * (0.8449199096e-5 + y * (-0.88228987e-6 + y * 0.105787412e-6)));
    const Real s = kmath::sqrt(Real(0.636619772) / ax);
    j0 = s * (kmath::cos(x0) * p0 - z * kmath::sin(x0) * q0);
    j1 = s * (kmath::cos(x1) * p1 - z * kmath::sin(x1) * q1);
    if (x < 0)
      j1 = -j1;
  }
}

struct WaveIntegral {
  Real F = 0, dF_dX = 0, dF_dY = 0;
};

// F(X, Y) and its derivatives by an n-point Gauss-Legendre rule (nodes and weights on [-1, 1]),
// Y < 0. The parts that are singular as |z| -> 0 are integrated in closed form, with
// r = sqrt(X^2 + Y^2):
//   (1/pi) int_0^pi ln|z| dtheta = ln((|Y| + r)/2),   (1/pi) int Re(1/z) dtheta = -1/r,
//   (1/pi) int Re(i cos(theta) / z) dtheta = (1 - |Y|/r) / X,
// so the rule only sees the bounded remainders; and since d(e^z E1)/dz = e^z E1 - 1/z,
//   dF/dY = F + 1/r exactly. The integrands are symmetric about theta = pi/2 (z -> conj z), so
// [0, pi/2] is integrated, graded towards pi/2 by theta = (pi/2)(1 - u^2).
KOKKOS_INLINE_FUNCTION WaveIntegral wave_integral(Real X, Real Y, const Real* nodes,
                                                  const Real* weights, int n) {
  const Real half_pi = Real(0.5) * pi;
  Real regular = 0, regular_x = 0;
  for (int q = 0; q < n; ++q) {
    const Real u = Real(0.5) * (nodes[q] + 1);
    const Real theta = half_pi * (1 - u * u);
    const Real c = kmath::cos(theta);
    const Complex z{Y, X * c};
    // The principal value at t = 1 adds i pi sign(Im z) to E1 (half the residue, on the side
    // the straight path passes the pole); this also continues E1 smoothly across its cut.
    Complex e1 = expint_e1(z);
    if (z.im > 0)
      e1.im += pi;
    if (z.im < 0)
      e1.im -= pi;
    const Complex ez_e1 = cexp(z) * e1;
    const Real wq =
        weights[q] * (pi * u * Real(0.5)) * 2 / pi; // d theta = pi u du; both halves; 1/pi
    regular += wq * (ez_e1.re + Real(0.5) * kmath::log(z.re * z.re + z.im * z.im));
    regular_x += wq * (-c * ez_e1.im);
  }
  const Real r = kmath::sqrt(X * X + Y * Y);
  WaveIntegral w;
  w.F = regular - kmath::log(Real(0.5) * (kmath::abs(Y) + r));
  w.dF_dY = w.F + 1 / r;
  w.dF_dX = X > Real(0) ? regular_x - (1 - kmath::abs(Y) / r) / X : Real(0);
  return w;
}

} // namespace shipslosh::panel
