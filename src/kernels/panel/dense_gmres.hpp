// Restarted GMRES for the panel method's dense complex systems, with the matrix in the execution
// space's memory: the matrix-vector products, inner products and updates are kernels, the host
// keeps only the small Hessenberg least-squares problem (scalars come back, never the matrix).
// For meshes whose LU is too costly: a product costs N^2 where the LU costs N^3 / 3, and the
// second-kind equation (2 pi I - D) phi = -S v converges in a few tens of iterations.
#pragma once

#include "kernels/common/types.hpp"

#include <Kokkos_Complex.hpp>
#include <Kokkos_Core.hpp>

#include <cmath>
#include <complex>
#include <vector>

namespace shipslosh::panel {

using Cplx = Kokkos::complex<Real>;
template <class MemorySpace>
using ComplexMatrix = Kokkos::View<Cplx**, Kokkos::LayoutRight, MemorySpace>;
template <class MemorySpace> using ComplexVector = Kokkos::View<Cplx*, MemorySpace>;

// y = A x.
template <class Space>
void complex_matvec(const ComplexMatrix<typename Space::memory_space>& A,
                    const ComplexVector<typename Space::memory_space>& x,
                    const ComplexVector<typename Space::memory_space>& y) {
  const int rows = int(A.extent(0)), cols = int(A.extent(1));
  Kokkos::parallel_for(
      "panel::gmres::matvec", Kokkos::RangePolicy<Space>(0, rows), KOKKOS_LAMBDA(int i) {
        Cplx sum(0, 0);
        for (int j = 0; j < cols; ++j)
          sum += A(i, j) * x(j);
        y(i) = sum;
      });
}

// conj(u) . v
template <class Space>
std::complex<Real> complex_dot(const ComplexVector<typename Space::memory_space>& u,
                               const ComplexVector<typename Space::memory_space>& v) {
  Real re = 0, im = 0;
  Kokkos::parallel_reduce(
      "panel::gmres::dot_re", Kokkos::RangePolicy<Space>(0, int(u.extent(0))),
      KOKKOS_LAMBDA(int i, Real& s) { s += u(i).real() * v(i).real() + u(i).imag() * v(i).imag(); },
      re);
  Kokkos::parallel_reduce(
      "panel::gmres::dot_im", Kokkos::RangePolicy<Space>(0, int(u.extent(0))),
      KOKKOS_LAMBDA(int i, Real& s) { s += u(i).real() * v(i).imag() - u(i).imag() * v(i).real(); },
      im);
  return {re, im};
}

// y += a x
template <class Space>
void complex_axpy(std::complex<Real> a, const ComplexVector<typename Space::memory_space>& x,
                  const ComplexVector<typename Space::memory_space>& y) {
  const Cplx alpha(a.real(), a.imag());
  Kokkos::parallel_for(
      "panel::gmres::axpy", Kokkos::RangePolicy<Space>(0, int(x.extent(0))),
      KOKKOS_LAMBDA(int i) { y(i) += alpha * x(i); });
}

template <class Space>
void complex_scale(Real a, const ComplexVector<typename Space::memory_space>& x) {
  Kokkos::parallel_for(
      "panel::gmres::scale", Kokkos::RangePolicy<Space>(0, int(x.extent(0))),
      KOKKOS_LAMBDA(int i) { x(i) *= a; });
}

struct GmresReport {
  int iterations = 0;
  Real relative_residual = 0;
  bool converged = false;
};

// Solves A x = b to |b - A x| <= tolerance |b| (x in: the initial guess), GMRES(restart) with
// modified Gram-Schmidt and Givens rotations.
template <class Space>
GmresReport gmres(const ComplexMatrix<typename Space::memory_space>& A,
                  const ComplexVector<typename Space::memory_space>& b,
                  const ComplexVector<typename Space::memory_space>& x, Real tolerance, int restart,
                  int max_iterations) {
  using Vec = ComplexVector<typename Space::memory_space>;
  using C = std::complex<Real>;
  const int n = int(b.extent(0));
  GmresReport report;
  const Real b_norm = std::sqrt(complex_dot<Space>(b, b).real());
  if (b_norm == 0) {
    Kokkos::deep_copy(x, Cplx(0, 0));
    report.converged = true;
    return report;
  }
  std::vector<Vec> basis;
  for (int k = 0; k <= restart; ++k)
    basis.emplace_back("panel::gmres::basis", n);
  Vec w("panel::gmres::w", n);
  while (report.iterations < max_iterations) {
    // r = b - A x, the first basis vector r / |r|.
    complex_matvec<Space>(A, x, w);
    Kokkos::deep_copy(basis[0], b);
    complex_axpy<Space>(C(-1, 0), w, basis[0]);
    const Real beta = std::sqrt(complex_dot<Space>(basis[0], basis[0]).real());
    report.relative_residual = beta / b_norm;
    if (report.relative_residual <= tolerance) {
      report.converged = true;
      return report;
    }
    complex_scale<Space>(1 / beta, basis[0]);
    const std::size_t m = static_cast<std::size_t>(restart);
    std::vector<std::vector<C>> h(m + 1, std::vector<C>(m, C(0)));
    std::vector<C> cs(m), sn(m), g(m + 1, C(0));
    g[0] = beta;
    int j = 0;
    for (; j < restart && report.iterations < max_iterations; ++j, ++report.iterations) {
      complex_matvec<Space>(A, basis[std::size_t(j)], basis[std::size_t(j + 1)]);
      for (int i = 0; i <= j; ++i) {
        const C hij = complex_dot<Space>(basis[std::size_t(i)], basis[std::size_t(j + 1)]);
        h[std::size_t(i)][std::size_t(j)] = hij;
        complex_axpy<Space>(-hij, basis[std::size_t(i)], basis[std::size_t(j + 1)]);
      }
      const Real next = std::sqrt(
          complex_dot<Space>(basis[std::size_t(j + 1)], basis[std::size_t(j + 1)]).real());
      h[std::size_t(j + 1)][std::size_t(j)] = next;
      if (next > 0)
        complex_scale<Space>(1 / next, basis[std::size_t(j + 1)]);
      // The previous rotations on the new column, then one to zero its subdiagonal.
      for (int i = 0; i < j; ++i) {
        const C a = h[std::size_t(i)][std::size_t(j)], c = h[std::size_t(i + 1)][std::size_t(j)];
        h[std::size_t(i)][std::size_t(j)] =
            std::conj(cs[std::size_t(i)]) * a + std::conj(sn[std::size_t(i)]) * c;
        h[std::size_t(i + 1)][std::size_t(j)] = -sn[std::size_t(i)] * a + cs[std::size_t(i)] * c;
      }
      const C a = h[std::size_t(j)][std::size_t(j)], c = h[std::size_t(j + 1)][std::size_t(j)];
      const Real r = std::sqrt(std::norm(a) + std::norm(c));
      cs[std::size_t(j)] = r > 0 ? a / r : C(1);
      sn[std::size_t(j)] = r > 0 ? c / r : C(0);
      h[std::size_t(j)][std::size_t(j)] = r;
      h[std::size_t(j + 1)][std::size_t(j)] = 0;
      g[std::size_t(j + 1)] = -sn[std::size_t(j)] * g[std::size_t(j)];
      g[std::size_t(j)] = std::conj(cs[std::size_t(j)]) * g[std::size_t(j)];
      report.relative_residual = std::abs(g[std::size_t(j + 1)]) / b_norm;
      if (report.relative_residual <= tolerance) {
        ++j;
        ++report.iterations;
        break;
      }
    }
    // x += V y, H y = g (upper triangular, j columns).
    std::vector<C> y(std::size_t(j), C(0));
    for (int i = j - 1; i >= 0; --i) {
      C s = g[std::size_t(i)];
      for (int k = i + 1; k < j; ++k)
        s -= h[std::size_t(i)][std::size_t(k)] * y[std::size_t(k)];
      y[std::size_t(i)] = s / h[std::size_t(i)][std::size_t(i)];
    }
    for (int i = 0; i < j; ++i)
      complex_axpy<Space>(y[std::size_t(i)], basis[std::size_t(i)], x);
    if (report.relative_residual <= tolerance) {
      report.converged = true;
      return report;
    }
  }
  return report;
}

} // namespace shipslosh::panel
