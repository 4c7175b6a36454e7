// Restarted GMRES for the panel method's dense complex systems, with the matrix in the execution
// space's memory: the matrix-vector products, inner products and updates are kernels, the host
// keeps only the small Hessenberg least-squares problem (scalars come back, never the matrix).
// For meshes whose LU is too costly: a product costs N^2 where the LU costs N^3 / 3, and the
// second-kind equation (2 pi I - D) phi = -S v converges in a few tens of iterations.
#pragma once

#include "kernels/common/types.hpp"

#include <Kokkos_Complex.hpp>
#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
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

// Several right-hand sides at once: GMRES on each column of A X = B, in lockstep, so that every
// iteration reads A once for all columns. The product with one vector is bound by reading A
// (16 bytes per 8 flops); with k vectors a pass over A does k times the work, which is what the
// solve of a frequency's six modes and its headings needs.
constexpr int max_block_columns = 16;
constexpr int block_product_rows = 4; // rows of A per thread in the block product
template <class MemorySpace>
using ComplexBlock = Kokkos::View<Cplx**, Kokkos::LayoutRight, MemorySpace>; // n x k

// One value per column, captured by value into the kernels (no copy to the device).
struct ColumnValues {
  Cplx value[max_block_columns];
};

// k complex sums in one reduction (Kokkos reduces a type with += and a reduction identity).
struct ColumnSums {
  Real re[max_block_columns], im[max_block_columns];
  KOKKOS_INLINE_FUNCTION ColumnSums() {
    for (int c = 0; c < max_block_columns; ++c)
      re[c] = im[c] = 0;
  }
  KOKKOS_INLINE_FUNCTION ColumnSums& operator+=(const ColumnSums& o) {
    for (int c = 0; c < max_block_columns; ++c) {
      re[c] += o.re[c];
      im[c] += o.im[c];
    }
    return *this;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile ColumnSums& o) volatile {
    for (int c = 0; c < max_block_columns; ++c) {
      re[c] += o.re[c];
      im[c] += o.im[c];
    }
  }
};

} // namespace shipslosh::panel

namespace Kokkos {
template <> struct reduction_identity<shipslosh::panel::ColumnSums> {
  KOKKOS_FORCEINLINE_FUNCTION static shipslosh::panel::ColumnSums sum() { return {}; }
};
} // namespace Kokkos

namespace shipslosh::panel {

// Y = A X for K columns: each thread block_product_rows rows of A, so that a row of X, loaded
// once, serves them all (once A is read only once per pass, the product is bound by those loads
// from cache; at 2028 panels and 7 columns, 4 rows took 0.95 of the time of 2, and 8 no less).
template <class Space, int K>
void complex_block_product_of(const ComplexMatrix<typename Space::memory_space>& A,
                              const ComplexBlock<typename Space::memory_space>& X,
                              const ComplexBlock<typename Space::memory_space>& Y) {
  const int rows = int(A.extent(0)), cols = int(A.extent(1));
  constexpr int R = block_product_rows;
  Kokkos::parallel_for(
      "panel::gmres::block_product", Kokkos::RangePolicy<Space>(0, (rows + R - 1) / R),
      KOKKOS_LAMBDA(int group) {
        int row[R];
        for (int r = 0; r < R; ++r)
          row[r] = R * group + r < rows ? R * group + r : rows - 1;
        Real re[R][K], im[R][K];
        for (int r = 0; r < R; ++r)
          for (int c = 0; c < K; ++c)
            re[r][c] = im[r][c] = 0;
        for (int j = 0; j < cols; ++j) {
          Real ar[R], ai[R];
          for (int r = 0; r < R; ++r) {
            ar[r] = A(row[r], j).real();
            ai[r] = A(row[r], j).imag();
          }
          for (int c = 0; c < K; ++c) {
            const Real xr = X(j, c).real(), xi = X(j, c).imag();
            for (int r = 0; r < R; ++r) {
              re[r][c] += ar[r] * xr - ai[r] * xi;
              im[r][c] += ar[r] * xi + ai[r] * xr;
            }
          }
        }
        for (int r = 0; r < R; ++r)
          if (R * group + r < rows)
            for (int c = 0; c < K; ++c)
              Y(row[r], c) = Cplx(re[r][c], im[r][c]);
      });
}

// Y = A X, X and Y n x k (k <= max_block_columns): A read once for all columns, with the column
// count a compile-time constant of the kernel (one kernel per count).
template <class Space, int K = 1>
void complex_block_product(const ComplexMatrix<typename Space::memory_space>& A,
                           const ComplexBlock<typename Space::memory_space>& X,
                           const ComplexBlock<typename Space::memory_space>& Y) {
  if (int(X.extent(1)) == K)
    complex_block_product_of<Space, K>(A, X, Y);
  else if constexpr (K < max_block_columns)
    complex_block_product<Space, K + 1>(A, X, Y);
}

// conj(U(:, c)) . W(:, c) for every column c.
template <class Space>
std::vector<std::complex<Real>> column_dots(const ComplexBlock<typename Space::memory_space>& U,
                                            const ComplexBlock<typename Space::memory_space>& W) {
  const int k = int(U.extent(1));
  ColumnSums sums;
  Kokkos::parallel_reduce(
      "panel::gmres::column_dots", Kokkos::RangePolicy<Space>(0, int(U.extent(0))),
      KOKKOS_LAMBDA(int i, ColumnSums& s) {
        for (int c = 0; c < k; ++c) {
          const Cplx u = U(i, c), w = W(i, c);
          s.re[c] += u.real() * w.real() + u.imag() * w.imag();
          s.im[c] += u.real() * w.imag() - u.imag() * w.real();
        }
      },
      sums);
  std::vector<std::complex<Real>> out(static_cast<std::size_t>(k));
  for (int c = 0; c < k; ++c)
    out[std::size_t(c)] = {sums.re[c], sums.im[c]};
  return out;
}

// W(:, c) = scale_c W(:, c) + a_c U(:, c) for every column c.
template <class Space>
void column_update(const std::vector<std::complex<Real>>& scale,
                   const std::vector<std::complex<Real>>& a,
                   const ComplexBlock<typename Space::memory_space>& U,
                   const ComplexBlock<typename Space::memory_space>& W) {
  const int k = int(W.extent(1));
  ColumnValues s, t;
  for (int c = 0; c < k; ++c) {
    s.value[c] = Cplx(scale[std::size_t(c)].real(), scale[std::size_t(c)].imag());
    t.value[c] = Cplx(a[std::size_t(c)].real(), a[std::size_t(c)].imag());
  }
  Kokkos::parallel_for(
      "panel::gmres::column_update", Kokkos::RangePolicy<Space>(0, int(W.extent(0))),
      KOKKOS_LAMBDA(int i) {
        for (int c = 0; c < k; ++c)
          W(i, c) = s.value[c] * W(i, c) + t.value[c] * U(i, c);
      });
}

// GMRES(restart) on every column of A X = B (X in: the initial guesses), each column to
// |b - A x| <= tolerance |b| with its own Krylov space, Hessenberg matrix and rotations; the
// columns share the products with A. A column that has converged is left as it is. The report
// gives the most iterations any column took and the worst relative residual.
template <class Space>
GmresReport block_gmres(const ComplexMatrix<typename Space::memory_space>& A,
                        const ComplexBlock<typename Space::memory_space>& B,
                        const ComplexBlock<typename Space::memory_space>& X, Real tolerance,
                        int restart, int max_iterations) {
  using Block = ComplexBlock<typename Space::memory_space>;
  using C = std::complex<Real>;
  const int n = int(B.extent(0)), k = int(B.extent(1));
  const std::size_t nk = std::size_t(k), m = std::size_t(restart);
  GmresReport report;
  std::vector<Real> b_norm(nk);
  {
    const auto bb = column_dots<Space>(B, B);
    for (std::size_t c = 0; c < nk; ++c)
      b_norm[c] = std::sqrt(bb[c].real());
  }
  std::vector<Block> basis;
  for (int j = 0; j <= restart; ++j)
    basis.emplace_back(
        Kokkos::view_alloc(std::string("panel::gmres::block_basis"), Kokkos::WithoutInitializing),
        n, k);
  const std::vector<C> zero(nk, C(0)), one(nk, C(1));
  std::vector<bool> done(nk, false);
  std::vector<Real> residual(nk, 0);
  int cycle_start = 0;
  // A zero start (the usual one) needs no product for its first residual: R = B.
  bool start_is_zero = true;
  for (const C& xx : column_dots<Space>(X, X))
    start_is_zero = start_is_zero && xx == C(0);
  while (true) {
    // R = B - A X, each column's first basis vector r / |r|; a zero b has x = 0.
    if (start_is_zero) {
      Kokkos::deep_copy(basis[0], B);
      start_is_zero = false;
    } else {
      complex_block_product<Space>(A, X, basis[0]);
      column_update<Space>(std::vector<C>(nk, C(-1)), one, B, basis[0]);
    }
    const auto rr = column_dots<Space>(basis[0], basis[0]);
    std::vector<Real> beta(nk);
    bool all_done = true;
    for (std::size_t c = 0; c < nk; ++c) {
      beta[c] = std::sqrt(rr[c].real());
      residual[c] = b_norm[c] > 0 ? beta[c] / b_norm[c] : 0;
      done[c] = b_norm[c] == 0 || residual[c] <= tolerance;
      all_done = all_done && done[c];
    }
    if (all_done || report.iterations >= max_iterations)
      break;
    std::vector<C> inverse(nk);
    for (std::size_t c = 0; c < nk; ++c)
      inverse[c] = done[c] || beta[c] == 0 ? C(0) : C(1 / beta[c]);
    column_update<Space>(inverse, zero, basis[0], basis[0]);
    std::vector<std::vector<std::vector<C>>> h(
        nk, std::vector<std::vector<C>>(m + 1, std::vector<C>(m)));
    std::vector<std::vector<C>> cs(nk, std::vector<C>(m)), sn(nk, std::vector<C>(m)),
        g(nk, std::vector<C>(m + 1, C(0)));
    std::vector<int> steps(nk, 0);
    std::vector<bool> active(nk);
    for (std::size_t c = 0; c < nk; ++c) {
      g[c][0] = beta[c];
      active[c] = !done[c];
    }
    int j = 0;
    for (; j < restart && report.iterations < max_iterations; ++j) {
      const std::size_t ju = std::size_t(j);
      complex_block_product<Space>(A, basis[ju], basis[ju + 1]);
      for (int i = 0; i <= j; ++i) {
        const auto hij = column_dots<Space>(basis[std::size_t(i)], basis[ju + 1]);
        std::vector<C> minus(nk);
        for (std::size_t c = 0; c < nk; ++c) {
          h[c][std::size_t(i)][ju] = hij[c];
          minus[c] = -hij[c];
        }
        column_update<Space>(one, minus, basis[std::size_t(i)], basis[ju + 1]);
      }
      const auto next = column_dots<Space>(basis[ju + 1], basis[ju + 1]);
      std::vector<C> scale(nk);
      bool any_active = false;
      for (std::size_t c = 0; c < nk; ++c) {
        const Real norm = std::sqrt(next[c].real());
        scale[c] = active[c] && norm > 0 ? C(1 / norm) : C(0);
        if (!active[c])
          continue;
        h[c][ju + 1][ju] = norm;
        // The previous rotations on the new column, then one to zero its subdiagonal.
        for (std::size_t i = 0; i < ju; ++i) {
          const C a = h[c][i][ju], b = h[c][i + 1][ju];
          h[c][i][ju] = std::conj(cs[c][i]) * a + std::conj(sn[c][i]) * b;
          h[c][i + 1][ju] = -sn[c][i] * a + cs[c][i] * b;
        }
        const C a = h[c][ju][ju], b = h[c][ju + 1][ju];
        const Real r = std::sqrt(std::norm(a) + std::norm(b));
        cs[c][ju] = r > 0 ? a / r : C(1);
        sn[c][ju] = r > 0 ? b / r : C(0);
        h[c][ju][ju] = r;
        h[c][ju + 1][ju] = 0;
        g[c][ju + 1] = -sn[c][ju] * g[c][ju];
        g[c][ju] = std::conj(cs[c][ju]) * g[c][ju];
        steps[c] = j + 1;
        residual[c] = std::abs(g[c][ju + 1]) / b_norm[c];
        if (residual[c] <= tolerance)
          active[c] = false;
        any_active = any_active || active[c];
      }
      column_update<Space>(scale, zero, basis[ju + 1], basis[ju + 1]);
      report.iterations = cycle_start + j + 1;
      if (!any_active) {
        ++j;
        break;
      }
    }
    // x_c += V y_c, H_c y_c = g_c (upper triangular, steps_c columns).
    std::vector<std::vector<C>> y(nk);
    for (std::size_t c = 0; c < nk; ++c) {
      const int s = steps[c];
      y[c].assign(std::size_t(s), C(0));
      for (int i = s - 1; i >= 0; --i) {
        C sum = g[c][std::size_t(i)];
        for (int l = i + 1; l < s; ++l)
          sum -= h[c][std::size_t(i)][std::size_t(l)] * y[c][std::size_t(l)];
        y[c][std::size_t(i)] = sum / h[c][std::size_t(i)][std::size_t(i)];
      }
    }
    for (int i = 0; i < j; ++i) {
      std::vector<C> coefficient(nk, C(0));
      for (std::size_t c = 0; c < nk; ++c)
        if (i < steps[c])
          coefficient[c] = y[c][std::size_t(i)];
      column_update<Space>(one, coefficient, basis[std::size_t(i)], X);
    }
    cycle_start = report.iterations;
  }
  report.relative_residual = 0;
  report.converged = true;
  for (std::size_t c = 0; c < nk; ++c) {
    report.relative_residual = std::max(report.relative_residual, residual[c]);
    report.converged = report.converged && done[c];
  }
  return report;
}

} // namespace shipslosh::panel
