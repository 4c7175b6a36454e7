#include "host/hydro/radiation.hpp"

#include "host/hydro/rankine_solver.hpp"
#include "kernels/panel/rankine_api.hpp"

#include <Kokkos_Core.hpp>

#include <cmath>
#include <complex>

namespace shipslosh::hydro {

void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * dp * dp);
  }
}

RadiationResult radiation(const mesh::PanelMesh& mesh, double omega, double rho, double g) {
  const auto panels = make_panel_set(mesh);
  const int n = panels.count();
  const double K = omega * omega / g;
  std::vector<double> gx, gw;
  gauss_legendre(96, gx, gw);
  Vector<MemSpace> nodes("panel::gauss_nodes", gx.size()), weights("panel::gauss_weights", gw.size());
  {
    auto hn = Kokkos::create_mirror_view(nodes);
    auto hw = Kokkos::create_mirror_view(weights);
    for (std::size_t q = 0; q < gx.size(); ++q) {
      hn(q) = gx[q];
      hw(q) = gw[q];
    }
    Kokkos::deep_copy(nodes, hn);
    Kokkos::deep_copy(weights, hw);
  }
  panel::ComplexMatrices<MemSpace> m{panel::DenseMatrix<MemSpace>("panel::S_re", n, n),
                                     panel::DenseMatrix<MemSpace>("panel::S_im", n, n),
                                     panel::DenseMatrix<MemSpace>("panel::D_re", n, n),
                                     panel::DenseMatrix<MemSpace>("panel::D_im", n, n)};
  panel::assemble_free_surface_matrices(panels, K, nodes, weights, m);
  auto sr = Kokkos::create_mirror_view_and_copy(HostSpace(), m.s_re);
  auto si = Kokkos::create_mirror_view_and_copy(HostSpace(), m.s_im);
  auto dr = Kokkos::create_mirror_view_and_copy(HostSpace(), m.d_re);
  auto di = Kokkos::create_mirror_view_and_copy(HostSpace(), m.d_im);
  auto area = Kokkos::create_mirror_view_and_copy(HostSpace(), panels.area);
  using Cmat = Eigen::MatrixXcd;
  const std::complex<double> I(0, 1);
  Cmat S(n, n), lhs(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      S(i, j) = sr(i, j) + I * si(i, j);
      lhs(i, j) = (i == j ? 2 * M_PI : 0.0) - (dr(i, j) + I * di(i, j));
    }
  const Cmat modes = rigid_body_normals(panels).cast<std::complex<double>>();
  const Cmat phi = lhs.partialPivLu().solve(-S * modes);
  RadiationResult r;
  r.omega = omega;
  for (int k = 0; k < 6; ++k)
    for (int l = 0; l < 6; ++l) {
      std::complex<double> sum = 0;
      for (int i = 0; i < n; ++i) sum += phi(i, l) * modes(i, k).real() * area(i);
      const std::complex<double> f = -rho * sum;  // = A + i B / omega
      r.added_mass(k, l) = f.real();
      r.damping(k, l) = omega * f.imag();
    }
  return r;
}

}  // namespace shipslosh::hydro
