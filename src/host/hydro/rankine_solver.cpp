#include "host/hydro/rankine_solver.hpp"

#include "host/hydro/hydrostatics.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>

namespace shipslosh::hydro {

panel::PanelSet<MemSpace> make_panel_set(const mesh::PanelMesh& body, const mesh::PanelMesh& lid) {
  mesh::PanelMesh both = unfold(body);
  const int offset = int(both.vertices.size());
  both.vertices.insert(both.vertices.end(), lid.vertices.begin(), lid.vertices.end());
  for (auto p : lid.panels) {
    for (auto& v : p)
      v += offset;
    both.panels.push_back(p);
  }
  return make_panel_set(both);
}

panel::PanelSet<MemSpace> make_panel_set(const mesh::PanelMesh& input) {
  const mesh::PanelMesh m = unfold(input);
  const int n = int(m.panels.size());
  panel::PanelSet<MemSpace> p;
  p.vertices = decltype(p.vertices)("panel::vertices", n);
  p.centroid = decltype(p.centroid)("panel::centroid", n);
  p.normal = decltype(p.normal)("panel::normal", n);
  p.area = decltype(p.area)("panel::area", n);
  p.size = decltype(p.size)("panel::size", n);
  auto v = Kokkos::create_mirror_view(p.vertices);
  auto c = Kokkos::create_mirror_view(p.centroid);
  auto nn = Kokkos::create_mirror_view(p.normal);
  auto a = Kokkos::create_mirror_view(p.area);
  auto s = Kokkos::create_mirror_view(p.size);
  for (int i = 0; i < n; ++i) {
    const auto g = mesh::panel_geometry(m, i);
    double largest = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& x = m.vertices[m.panels[i][k]];
      double d2 = 0;
      for (int d = 0; d < 3; ++d) {
        v(i, k, d) = x[d];
        d2 += (x[d] - g.centroid[d]) * (x[d] - g.centroid[d]);
      }
      largest = std::max(largest, std::sqrt(d2));
    }
    for (int d = 0; d < 3; ++d) {
      c(i, d) = g.centroid[d];
      nn(i, d) = g.normal[d];
    }
    a(i) = g.area;
    s(i) = largest;
  }
  Kokkos::deep_copy(p.vertices, v);
  Kokkos::deep_copy(p.centroid, c);
  Kokkos::deep_copy(p.normal, nn);
  Kokkos::deep_copy(p.area, a);
  Kokkos::deep_copy(p.size, s);
  return p;
}

Eigen::MatrixXd rigid_body_normals(const panel::PanelSet<MemSpace>& panels) {
  auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), panels.centroid);
  auto nn = Kokkos::create_mirror_view_and_copy(HostSpace(), panels.normal);
  const int n = panels.count();
  Eigen::MatrixXd modes(n, 6);
  for (int i = 0; i < n; ++i) {
    const double x = c(i, 0), y = c(i, 1), z = c(i, 2);
    const double nx = nn(i, 0), ny = nn(i, 1), nz = nn(i, 2);
    modes.row(i) << nx, ny, nz, y * nz - z * ny, z * nx - x * nz, x * ny - y * nx;
  }
  return modes;
}

Eigen::Matrix<double, 6, 6> added_mass_from_real_kernel(const panel::PanelSet<MemSpace>& panels,
                                                        const panel::DenseMatrix<MemSpace>& S,
                                                        const panel::DenseMatrix<MemSpace>& D,
                                                        double rho) {
  const int n = panels.count();
  auto Sh = Kokkos::create_mirror_view_and_copy(HostSpace(), S);
  auto Dh = Kokkos::create_mirror_view_and_copy(HostSpace(), D);
  auto area = Kokkos::create_mirror_view_and_copy(HostSpace(), panels.area);
  const Eigen::Map<const Eigen::MatrixXd> Sm(Sh.data(), n, n), Dm(Dh.data(), n, n);
  // Green's identity at the centroids, fluid outside, n out of the body:
  // 2 pi phi - sum_j D_ij phi_j = -sum_j S_ij (dphi/dn)_j.
  const Eigen::MatrixXd lhs = 2 * M_PI * Eigen::MatrixXd::Identity(n, n) - Dm;
  const Eigen::MatrixXd modes = rigid_body_normals(panels);
  const Eigen::MatrixXd phi = lhs.partialPivLu().solve(-Sm * modes);
  // A_kl = -rho int phi_l n_k dS (the force on the body is -int p n dS, p = -rho dphi/dt).
  const Eigen::Map<const Eigen::VectorXd> dS(area.data(), n);
  return -rho * modes.transpose() * dS.asDiagonal() * phi;
}

Eigen::Matrix<double, 6, 6> infinite_fluid_added_mass(const mesh::PanelMesh& mesh, double rho) {
  const auto panels = make_panel_set(mesh);
  const int n = panels.count();
  panel::DenseMatrix<MemSpace> S("panel::S", n, n), D("panel::D", n, n);
  panel::assemble_rankine_matrices(panels, S, D);
  return added_mass_from_real_kernel(panels, S, D, rho);
}

} // namespace shipslosh::hydro
