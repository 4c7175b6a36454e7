// The panel kernels on every enabled backend: the free-surface influence matrices of a body and
// the GMRES solves of its radiation system (one right-hand side, and a block) equal Serial's to
// round-off (only the order of the
// reductions and, on a GPU, fused multiply-adds differ).
#include "host/hydro/panel_device.hpp"
#include "host/hydro/rankine_solver.hpp"
#include "host/mesh/panel_mesh.hpp"
#include "kernels/panel/dense_gmres.hpp"
#include "kernels/panel/free_surface_green.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace shipslosh;

namespace {

template <class Mem, class View> auto copy_to(const View& v) {
  auto out = Kokkos::create_mirror(Mem(), v);
  Kokkos::deep_copy(out, v);
  return out;
}

template <class Mem> panel::PanelSet<Mem> copy_panels(const panel::PanelSet<MemSpace>& p) {
  return {copy_to<Mem>(p.vertices), copy_to<Mem>(p.centroid), copy_to<Mem>(p.normal),
          copy_to<Mem>(p.area), copy_to<Mem>(p.size)};
}

template <class Mem> panel::WaveTable<Mem> copy_table(const panel::WaveTable<MemSpace>& t) {
  panel::WaveTable<Mem> out;
  out.nodes = copy_to<Mem>(t.nodes);
  out.weights = copy_to<Mem>(t.weights);
  out.cartesian = copy_to<Mem>(t.cartesian);
  out.polar = copy_to<Mem>(t.polar);
  out.x_first = t.x_first, out.x_step = t.x_step, out.y_min = t.y_min, out.y_step = t.y_step;
  out.x_count = t.x_count, out.y_count = t.y_count;
  out.s_min = t.s_min, out.s_step = t.s_step, out.a_first = t.a_first, out.a_step = t.a_step;
  out.s_count = t.s_count, out.a_count = t.a_count;
  out.polar_radius = t.polar_radius;
  return out;
}

struct PanelAnswers {
  std::vector<double> source_re, source_im, dipole_re, dipole_im; // n x n, column-major
  std::vector<std::complex<double>> heave_potential;              // the GMRES solution
  int iterations = 0;
  // Block GMRES on [heave, 0, surge] with restarts every 10 iterations: its heave column against
  // the single-vector solution, its zero column's largest entry, its surge residual |b - A x|/|b|.
  double block_heave_difference = 1, block_zero_column = 1, block_surge_residual = 1;
};

template <class View> std::vector<double> host_values(const View& v) {
  const auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), v);
  return std::vector<double>(h.data(), h.data() + h.size());
}

// A hemisphere of radius 1 at K = 1 (deep water): its S(K), D(K) and the heave radiation
// potential solved by GMRES on Space.
template <class Space> PanelAnswers hemisphere_on() {
  using Mem = typename Space::memory_space;
  const mesh::PanelMesh body = mesh::hemisphere(1.0, 12, 6);
  const auto panels = copy_panels<Mem>(hydro::make_panel_set(body));
  const auto table = copy_table<Mem>(hydro::wave_green_table());
  const int n = panels.count();
  panel::DenseMatrix<Mem> s0("s0", n, n), d0("d0", n, n);
  panel::assemble_rankine_image<Space>(panels, s0, d0, 0.0);
  panel::ComplexMatrices<Mem> m{
      panel::DenseMatrix<Mem>("sr", n, n), panel::DenseMatrix<Mem>("si", n, n),
      panel::DenseMatrix<Mem>("dr", n, n), panel::DenseMatrix<Mem>("di", n, n)};
  panel::assemble_free_surface<Space>(panels, 1.0, panel::FiniteDepth{}, table, s0, d0, m, n, n);
  panel::ComplexMatrix<Mem> A("A", n, n), S("S", n, n);
  panel::build_parity_system<Space>(m, n, 1, 0, A, S);
  // Right-hand side -S n_z (heave), built on the host.
  const auto normal = Kokkos::create_mirror_view_and_copy(HostSpace(), panels.normal);
  const auto s_host = Kokkos::create_mirror_view_and_copy(HostSpace(), S);
  auto b_host = Kokkos::View<panel::Cplx*, HostSpace>("b", n);
  for (int i = 0; i < n; ++i) {
    panel::Cplx sum(0, 0);
    for (int j = 0; j < n; ++j)
      sum += s_host(i, j) * normal(j, 2);
    b_host(i) = -sum;
  }
  panel::ComplexVector<Mem> b("b", n), x("x", n);
  Kokkos::deep_copy(b, b_host);
  const panel::GmresReport report = panel::gmres<Space>(A, b, x, 1e-12, 60, 600);
  REQUIRE(report.converged);
  PanelAnswers out;
  out.source_re = host_values(m.s_re), out.source_im = host_values(m.s_im);
  out.dipole_re = host_values(m.d_re), out.dipole_im = host_values(m.d_im);
  const auto x_host = Kokkos::create_mirror_view_and_copy(HostSpace(), x);
  for (int i = 0; i < n; ++i)
    out.heave_potential.emplace_back(x_host(i).real(), x_host(i).imag());
  out.iterations = report.iterations;

  panel::ComplexBlock<Mem> B("B", n, 3), X("X", n, 3);
  auto B_host = Kokkos::create_mirror_view(B);
  std::vector<panel::Cplx> surge(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    panel::Cplx sum(0, 0);
    for (int j = 0; j < n; ++j)
      sum += s_host(i, j) * normal(j, 0);
    surge[std::size_t(i)] = -sum;
    B_host(i, 0) = b_host(i);
    B_host(i, 1) = panel::Cplx(0, 0);
    B_host(i, 2) = -sum;
  }
  Kokkos::deep_copy(B, B_host);
  const panel::GmresReport block = panel::block_gmres<Space>(A, B, X, 1e-12, 10, 600);
  REQUIRE(block.converged);
  const auto X_host = Kokkos::create_mirror_view_and_copy(HostSpace(), X);
  const auto a_host = Kokkos::create_mirror_view_and_copy(HostSpace(), A);
  double heave_scale = 0, heave_difference = 0, zero_column = 0, residual = 0, surge_norm = 0;
  for (int i = 0; i < n; ++i) {
    heave_scale = std::max(heave_scale, double(Kokkos::abs(x_host(i))));
    heave_difference = std::max(heave_difference, double(Kokkos::abs(X_host(i, 0) - x_host(i))));
    zero_column = std::max(zero_column, double(Kokkos::abs(X_host(i, 1))));
    panel::Cplx ax(0, 0);
    for (int j = 0; j < n; ++j)
      ax += a_host(i, j) * X_host(j, 2);
    residual += Kokkos::abs(surge[std::size_t(i)] - ax) * Kokkos::abs(surge[std::size_t(i)] - ax);
    surge_norm += Kokkos::abs(surge[std::size_t(i)]) * Kokkos::abs(surge[std::size_t(i)]);
  }
  out.block_heave_difference = heave_difference / heave_scale;
  out.block_zero_column = zero_column;
  out.block_surge_residual = std::sqrt(residual / surge_norm);
  return out;
}

double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return d / scale;
}

} // namespace

#if defined(KOKKOS_ENABLE_SERIAL)
TEMPLATE_TEST_CASE("the panel kernels on every backend give Serial's matrices and solution",
                   "[panel][backends]", SHIPSLOSH_TEST_SPACES) {
  const PanelAnswers serial = hemisphere_on<Kokkos::Serial>();
  const PanelAnswers other = hemisphere_on<TestType>();
  // Every matrix entry is one panel pair's integral, computed by the same arithmetic on each
  // backend: they agree to a few ulps of the largest entry.
  CHECK(relative_difference(other.source_re, serial.source_re) < 1e-13);
  CHECK(relative_difference(other.source_im, serial.source_im) < 1e-13);
  CHECK(relative_difference(other.dipole_re, serial.dipole_re) < 1e-13);
  CHECK(relative_difference(other.dipole_im, serial.dipole_im) < 1e-13);
  // GMRES's dot products are reductions, summed in another order: the solutions agree to the
  // solve's tolerance, not to the last bit.
  double d = 0, scale = 0;
  for (std::size_t i = 0; i < serial.heave_potential.size(); ++i) {
    d = std::max(d, std::abs(other.heave_potential[i] - serial.heave_potential[i]));
    scale = std::max(scale, std::abs(serial.heave_potential[i]));
  }
  INFO("GMRES iterations: Serial " << serial.iterations << ", this backend " << other.iterations);
  CHECK(d / scale < 1e-10);
  // Block GMRES (restarted every 10 iterations, to 1e-12) gives each column's own solution:
  // heave as the single-vector solve to the two solves' tolerance, a zero right-hand side a zero
  // solution, and surge to its residual (1e-12, and round-off in the check's own product).
  CHECK(other.block_heave_difference < 1e-10);
  CHECK(other.block_zero_column == 0);
  CHECK(other.block_surge_residual < 1e-11);
}
#endif
