// Sums of several quantities per tank of a batch in one parallel pass.
//
// Kokkos array reductions (value_type = Real[]) need a functor; this one wraps a column lambda
// f(b, i, j, acc) (or a cell lambda f(b, i, j, k, acc)) that adds its contributions into
// acc[0 .. ncomp). Both join overloads are provided because Kokkos 3.4 silently ignores a
// non-volatile-only join.
#pragma once

#include "kernels/slosh/grid.hpp"

#include <stdexcept>
#include <string>

namespace shipslosh::slosh {

template <class ColumnFunctor> struct BatchColumnSum {
  using value_type = Real[];
  using size_type = int;

  int value_count; // nb * ncomp, read by Kokkos
  int ncomp;
  int nx, ny;
  ColumnFunctor column;

  // One interior (b, i, j) column per index; the functor loops over k itself.
  KOKKOS_INLINE_FUNCTION void operator()(const long index, value_type sum) const {
    const long per_tank = long(nx) * ny;
    const int b = int(index / per_tank);
    const long rest = index - b * per_tank;
    column(b, int(rest / ny) + 1, int(rest % ny) + 1, sum + b * ncomp);
  }
  KOKKOS_INLINE_FUNCTION void init(value_type sum) const {
    for (int n = 0; n < value_count; ++n)
      sum[n] = 0;
  }
  KOKKOS_INLINE_FUNCTION void join(value_type dst, const value_type src) const {
    for (int n = 0; n < value_count; ++n)
      dst[n] += src[n];
  }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type dst, const volatile value_type src) const {
    for (int n = 0; n < value_count; ++n)
      dst[n] += src[n];
  }
};

// result(b, c) = the sums that column(b, i, j, acc) adds into acc[0 .. ncomp) over the interior
// columns of tank b; result is (nb, ncomp). For sums that set up something once per column.
template <class Space, class ColumnFunctor>
void batch_column_sum(const char* label, const GridShape& g, int ncomp, const ColumnFunctor& column,
                      const BatchArray<typename Space::memory_space>& result) {
  // The reduction fills nb * ncomp contiguous values: the result must have exactly that shape.
  if (int(result.extent(0)) != g.nb || int(result.extent(1)) != ncomp)
    throw std::invalid_argument(std::string(label) + ": result must be (nb, ncomp)");
  BatchColumnSum<ColumnFunctor> functor{g.nb * ncomp, ncomp, g.nx, g.ny, column};
  const long n = long(g.nb) * g.nx * g.ny;
  Kokkos::View<Real*, typename Space::memory_space, Kokkos::MemoryTraits<Kokkos::Unmanaged>> flat(
      result.data(), result.size());
  Kokkos::parallel_reduce(label, Kokkos::RangePolicy<Space, Kokkos::IndexType<long>>(0, n), functor,
                          flat);
}

namespace detail {

// batch_cell_sum in the GPU's pattern: a team per block of one tank's cells, k fastest, so that
// neighbouring threads read neighbouring cells and a single large tank fills the device; each
// thread adds its cells into sums of its own, the team reduces each component, and one atomic
// per component adds the block's sum to its tank's (an array reduction over the batch would
// need nb * ncomp values per thread in a block's shared memory). Each thread's sums are
// max_components registers.
template <class Space, int max_components = 4, class CellFunctor>
void batch_cell_sum_by_team(const char* label, const GridShape& g, int ncomp,
                            const CellFunctor& cell,
                            const BatchArray<typename Space::memory_space>& result) {
  if (ncomp > max_components || int(result.extent(1)) != ncomp)
    throw std::invalid_argument(std::string(label) + ": at most " + std::to_string(max_components) +
                                " sums per tank, result (nb, " + std::to_string(ncomp) + ")");
  Kokkos::deep_copy(result, Real(0));
  using Policy = Kokkos::TeamPolicy<Space>;
  const bool host =
      Kokkos::SpaceAccessibility<Kokkos::HostSpace, typename Space::memory_space>::accessible;
  const int team_size = host ? 1 : 256;
  // On a GPU a few cells per thread; a CPU (which runs this pattern in tests) takes a team of
  // one thread, and longer blocks.
  const long cells_per_thread = host ? 256 : 8;
  const long per_tank = g.cells_per_tank();
  const long per_block = team_size * cells_per_thread;
  const long blocks = (per_tank + per_block - 1) / per_block;
  const int ny = g.ny, nz = g.nz;
  const auto out = result;
  Kokkos::parallel_for(
      label, Policy(int(g.nb * blocks), team_size),
      KOKKOS_LAMBDA(const typename Policy::member_type& team) {
        const int b = int(team.league_rank() / blocks);
        const long first = (team.league_rank() - b * blocks) * per_block;
        const long last = kmin(first + per_block, per_tank);
        Real acc[max_components] = {};
        for (long n = first + team.team_rank(); n < last; n += team.team_size()) {
          const long column = n / nz;
          const int k = int(n - column * nz) + 1;
          const int i = int(column / ny) + 1, j = int(column % ny) + 1;
          cell(b, i, j, k, acc);
        }
        for (int c = 0; c < ncomp; ++c) {
          Real sum = acc[c];
          team.team_reduce(Kokkos::Sum<Real>(sum));
          if (team.team_rank() == 0 && sum != 0)
            Kokkos::atomic_add(&out(b, c), sum);
        }
      });
}

// batch_cell_sum in the CPU's pattern: a column per thread, into an array reduction.
template <class Space, class CellFunctor>
void batch_cell_sum_by_column(const char* label, const GridShape& g, int ncomp,
                              const CellFunctor& cell,
                              const BatchArray<typename Space::memory_space>& result) {
  const int nz = g.nz;
  batch_column_sum<Space>(
      label, g, ncomp,
      KOKKOS_LAMBDA(int b, int i, int j, Real* acc) {
        for (int k = 1; k <= nz; ++k)
          cell(b, i, j, k, acc);
      },
      result);
}

} // namespace detail

// result(b, c) = sum over the interior cells of tank b of component c; result is (nb, ncomp).
// cell(b, i, j, k, acc) adds its contributions into acc; on a CPU a column's cells run in k
// order, on a GPU in blocks of cells (detail::batch_cell_sum_by_team).
template <class Space, class CellFunctor>
void batch_cell_sum(const char* label, const GridShape& g, int ncomp, const CellFunctor& cell,
                    const BatchArray<typename Space::memory_space>& result) {
  in_loop_pattern<Space>(
      [&](auto) { detail::batch_cell_sum_by_team<Space>(label, g, ncomp, cell, result); },
      [&](auto) { detail::batch_cell_sum_by_column<Space>(label, g, ncomp, cell, result); });
}

// Two sums in one team reduction (Kokkos reduces a type with += and a reduction identity).
struct SumPair {
  Real first = 0, second = 0;
  KOKKOS_INLINE_FUNCTION SumPair() = default;
  KOKKOS_INLINE_FUNCTION SumPair(Real a, Real b) : first(a), second(b) {}
  KOKKOS_INLINE_FUNCTION SumPair& operator+=(const SumPair& o) {
    first += o.first;
    second += o.second;
    return *this;
  }
  KOKKOS_INLINE_FUNCTION void operator+=(const volatile SumPair& o) volatile {
    first += o.first;
    second += o.second;
  }
};

} // namespace shipslosh::slosh

namespace Kokkos {
template <> struct reduction_identity<shipslosh::slosh::SumPair> {
  KOKKOS_FORCEINLINE_FUNCTION static shipslosh::slosh::SumPair sum() { return {}; }
};
} // namespace Kokkos
