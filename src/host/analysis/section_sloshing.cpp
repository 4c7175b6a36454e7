#include "host/analysis/section_sloshing.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace shipslosh::analysis {

namespace {

// Half the section's width at height z: linear in z between the chamfers' ends, so that rows of
// nodes at those heights give elements whose sides lie on the walls.
double half_width(const tank::TankSection& s, double z) {
  const double b = s.breadth / 2;
  if (s.lower.height > 0 && z < s.lower.height)
    return b - s.lower.width * (1 - z / s.lower.height);
  const double upper_start = s.height - s.upper.height;
  if (s.upper.height > 0 && z > upper_start)
    return b - s.upper.width * (z - upper_start) / s.upper.height;
  return b;
}

// Row heights from 0 to depth: each stretch between the chamfers' ends gets rows in proportion
// to its length, at least one.
std::vector<double> row_heights(const tank::TankSection& s, double depth, int rows) {
  std::vector<double> breaks{0};
  for (double z : {s.lower.height, s.height - s.upper.height})
    if (z > breaks.back() + 1e-12 * s.height && z < depth - 1e-12 * s.height)
      breaks.push_back(z);
  breaks.push_back(depth);
  std::vector<double> z{0};
  const int stretches = int(breaks.size()) - 1;
  int left = rows;
  for (int n = 0; n < stretches; ++n) {
    const double length = breaks[n + 1] - breaks[n];
    const int here = n + 1 == stretches
                         ? left
                         : std::max(1, std::min(left - (stretches - n - 1),
                                                int(std::lround(rows * length / depth))));
    left -= here;
    for (int r = 1; r <= here; ++r)
      z.push_back(r == here ? breaks[n + 1] : breaks[n] + length * r / here);
  }
  return z;
}

} // namespace

std::vector<SectionMode> section_modes(const tank::TankSection& s, double depth, double g,
                                       int count, SectionMesh mesh, double wavenumber_x) {
  tank::check_section(s);
  if (!(depth > 0 && depth < s.height))
    throw std::invalid_argument("section_modes: the depth must lie in (0, height)");
  if (!(wavenumber_x >= 0 && std::isfinite(wavenumber_x)))
    throw std::invalid_argument("section_modes: the wavenumber along x must be >= 0");
  if (mesh.across < 2 || mesh.across % 2 != 0 || mesh.up < 1)
    throw std::invalid_argument("section_modes: across must be even and >= 2, up >= 1");
  if (half_width(s, depth) <= 0)
    throw std::invalid_argument("section_modes: the free surface has no width");
  const int nc = mesh.across;
  const std::vector<double> z = row_heights(s, depth, std::max(mesh.up, 3));
  const int rows = int(z.size());

  // Nodes row by row; a row of zero width (the apex of a V-shaped bottom) is one node.
  std::vector<int> row_start(rows + 1, 0);
  std::vector<double> ny, nz;
  for (int r = 0; r < rows; ++r) {
    const double w = half_width(s, z[r]);
    const int nodes = w > 1e-12 * s.breadth ? nc + 1 : 1;
    row_start[r + 1] = row_start[r] + nodes;
    for (int c = 0; c < nodes; ++c) {
      ny.push_back(nodes == 1 ? 0 : -w + 2 * w * c / nc);
      nz.push_back(z[r]);
    }
  }
  auto node = [&](int r, int c) {
    return row_start[r + 1] - row_start[r] == 1 ? row_start[r] : row_start[r] + c;
  };
  const int n_nodes = row_start[rows];
  const int surface_first = row_start[rows - 1]; // the top row: the free surface
  const int n_surface = n_nodes - surface_first, n_inner = surface_first;

  // Linear triangles, each quadrilateral split along the diagonal mirrored about y = 0, so that
  // the mesh (and with it every mode) is symmetric.
  std::vector<Eigen::Triplet<double>> stiffness;
  auto triangle = [&](int a, int b, int c) {
    const int v[3] = {a, b, c};
    double by[3], bz[3];
    for (int m = 0; m < 3; ++m) {
      const int p = v[(m + 1) % 3], q = v[(m + 2) % 3];
      by[m] = nz[p] - nz[q];
      bz[m] = ny[q] - ny[p];
    }
    const double twice_area = (ny[b] - ny[a]) * (nz[c] - nz[a]) - (ny[c] - ny[a]) * (nz[b] - nz[a]);
    const double four_area = 2 * std::abs(twice_area);
    if (four_area <= 1e-14 * s.breadth * s.height)
      return; // collapsed at the apex
    // grad psi . grad v, and kx^2 psi v with the triangle's consistent mass (area / 12 off the
    // diagonal, area / 6 on it).
    const double kx2_area = wavenumber_x * wavenumber_x * four_area / 4;
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 3; ++n)
        stiffness.emplace_back(v[m], v[n],
                               (by[m] * by[n] + bz[m] * bz[n]) / four_area +
                                   kx2_area * (m == n ? 1.0 / 6 : 1.0 / 12));
  };
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c < nc; ++c) {
      const int a = node(r, c), b = node(r, c + 1), d = node(r + 1, c + 1), e = node(r + 1, c);
      if (c < nc / 2) {
        triangle(a, b, d);
        triangle(a, d, e);
      } else {
        triangle(a, b, e);
        triangle(b, d, e);
      }
    }
  Eigen::SparseMatrix<double> k(n_nodes, n_nodes);
  k.setFromTriplets(stiffness.begin(), stiffness.end());

  // The free surface's mass (consistent, linear along the top row).
  Eigen::MatrixXd surface_mass = Eigen::MatrixXd::Zero(n_surface, n_surface);
  for (int c = 0; c < nc; ++c) {
    const double length = ny[surface_first + c + 1] - ny[surface_first + c];
    surface_mass(c, c) += length / 3;
    surface_mass(c + 1, c + 1) += length / 3;
    surface_mass(c, c + 1) += length / 6;
    surface_mass(c + 1, c) += length / 6;
  }

  // Condense the interior onto the surface: S = K_ss - K_si K_ii^-1 K_is.
  const Eigen::SparseMatrix<double> k_inner = k.topLeftCorner(n_inner, n_inner);
  const Eigen::MatrixXd k_coupling = Eigen::MatrixXd(k.topRightCorner(n_inner, n_surface));
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> inner(k_inner);
  if (inner.info() != Eigen::Success)
    throw std::runtime_error("section_modes: the interior stiffness did not factorise");
  const Eigen::MatrixXd condensed = Eigen::MatrixXd(k.bottomRightCorner(n_surface, n_surface)) -
                                    k_coupling.transpose() * inner.solve(k_coupling);
  const Eigen::MatrixXd symmetric = (condensed + condensed.transpose()) / 2;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eigen(symmetric, surface_mass);
  if (eigen.info() != Eigen::Success)
    throw std::runtime_error("section_modes: the surface eigenproblem did not converge");

  std::vector<SectionMode> modes;
  for (int m = wavenumber_x > 0 ? 0 : 1; m < n_surface && int(modes.size()) < count; ++m) {
    const double lambda = std::max(0.0, eigen.eigenvalues()(m)); // omega^2 / g
    const Eigen::VectorXd v = eigen.eigenvectors().col(m);
    double even = 0, odd = 0;
    for (int c = 0; c <= nc; ++c) {
      even += std::pow(v(c) + v(nc - c), 2);
      odd += std::pow(v(c) - v(nc - c), 2);
    }
    SectionMode mode;
    mode.frequency = std::sqrt(g * lambda);
    mode.antisymmetric = odd > even;
    // On the surface the elevation is proportional to the potential (eta = -phi_t / g).
    double largest = 0;
    for (int c = 0; c <= nc; ++c)
      largest = std::max(largest, std::abs(v(c)));
    const double reference = std::abs(v(nc)) > 1e-9 * largest ? v(nc) : v(nc / 2);
    const double scale = (reference < 0 ? -1 : 1) / largest;
    for (int c = 0; c <= nc; ++c) {
      mode.surface_y.push_back(ny[surface_first + c]);
      mode.elevation.push_back(scale * v(c));
    }
    modes.push_back(std::move(mode));
  }
  return modes;
}

double SectionMode::elevation_at(double y) const {
  if (surface_y.size() < 2 || y < surface_y.front() || y > surface_y.back())
    return 0;
  const auto above = std::upper_bound(surface_y.begin(), surface_y.end(), y);
  const std::size_t n =
      std::min<std::size_t>(std::size_t(above - surface_y.begin()), surface_y.size() - 1);
  const double t = (y - surface_y[n - 1]) / (surface_y[n] - surface_y[n - 1]);
  return elevation[n - 1] + t * (elevation[n] - elevation[n - 1]);
}

} // namespace shipslosh::analysis
