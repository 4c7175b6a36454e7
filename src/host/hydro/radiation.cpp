#include "host/hydro/radiation.hpp"

#include "host/hydro/hydrostatics.hpp"
#include "host/hydro/panel_device.hpp"
#include "host/hydro/rankine_solver.hpp"
#include "kernels/panel/rankine_api.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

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
      if (std::abs(dz) < 1e-16)
        break;
    }
    x[i] = z;
    w[i] = 2 / ((1 - z * z) * dp * dp);
  }
}

void wave_part_rule(Vector<MemSpace>& nodes, Vector<MemSpace>& weights) {
  std::vector<double> gx, gw;
  gauss_legendre(48, gx, gw);
  nodes = Vector<MemSpace>("panel::gauss_nodes", gx.size());
  weights = Vector<MemSpace>("panel::gauss_weights", gw.size());
  auto hn = Kokkos::create_mirror_view(nodes);
  auto hw = Kokkos::create_mirror_view(weights);
  for (std::size_t q = 0; q < gx.size(); ++q) {
    hn(q) = gx[q];
    hw(q) = gw[q];
  }
  Kokkos::deep_copy(nodes, hn);
  Kokkos::deep_copy(weights, hw);
}

panel::WaveTable<MemSpace> direct_wave_rule() {
  panel::WaveTable<MemSpace> t;
  wave_part_rule(t.nodes, t.weights);
  return t;
}

const panel::WaveTable<MemSpace>& wave_green_table() {
  // Kept until Kokkos finalizes (its Views must go before that, not at exit).
  static std::unique_ptr<panel::WaveTable<MemSpace>> kept;
  static const panel::WaveTable<MemSpace>& table = []() -> const panel::WaveTable<MemSpace>& {
    kept = std::make_unique<panel::WaveTable<MemSpace>>(direct_wave_rule());
    panel::WaveTable<MemSpace>& t = *kept;
    // The 4-point interpolation errs by ~0.023 h^4 f'''': with f'''' ~ 10 at r ~ 1.4 (the 1/r
    // parts; measured 1.1-1.7e-6 at h = 0.05 there) the polar grid runs to r = 2 with steps of
    // 0.025 r and 0.022 r, the Cartesian one (f'''' a few times smaller past r = 2) at 0.04. The
    // polar grid also takes the rho ln rho of the remainders near the origin.
    const double h = 0.04;
    t.x_step = t.y_step = h;
    t.x_first = -2 * h;
    t.x_count = int(std::lround(50 / h)) + 5;
    t.y_min = -16;
    t.y_count = int(std::lround(16 / h)) + 1;
    t.polar_radius = 2.0;
    t.s_min = std::log(1e-4);
    t.s_step = 0.025;
    t.s_count = int(std::ceil((std::log(2.6) - t.s_min) / t.s_step)) + 1;
    t.a_step = 0.5 * M_PI / 72;
    t.a_first = -2 * t.a_step;
    t.a_count = 72 + 3;
    panel::build_wave_table_grids(t);
    Kokkos::push_finalize_hook([] { kept.reset(); });
    return t;
  }();
  return table;
}

mesh::PanelMesh irregular_frequency_lid(const mesh::PanelMesh& mesh) {
  const mesh::PanelMesh body = unfold(mesh);
  double area = 0;
  for (std::size_t p = 0; p < body.size(); ++p)
    area += mesh::panel_geometry(body, p).area;
  return mesh::waterplane_lid(body, std::sqrt(area / double(body.size())));
}

double wavenumber(double omega, double g, double depth) {
  const double K = omega * omega / g;
  return std::isfinite(depth) ? panel::finite_depth_parameters(depth, K, 0).k0 : K;
}

namespace {

// The correction's depth parameter: 0 in deep water. A body reaching the bottom is an error.
double checked_depth(double depth, double height) {
  if (!std::isfinite(depth))
    return 0;
  if (!(depth > height))
    throw std::invalid_argument("water depth " + std::to_string(depth) +
                                " m does not exceed the body's draft " + std::to_string(height) +
                                " m");
  return depth;
}

// A y-symmetric mesh unfolded in x only (when marked so), still marked symmetric in y: unfolding
// it then puts the y >= 0 half first and each panel's mirror image half the count later.
mesh::PanelMesh mirror_halves_last(const mesh::PanelMesh& mesh) {
  mesh::PanelMesh half = mesh;
  half.symmetric_y = false;
  half = unfold(half);
  half.symmetric_y = true;
  return half;
}

// The mesh as the solver uses it: a full mesh that is its own mirror image in y (and then also
// in x), with no panel across the plane, becomes its half (quarter) marked symmetric: the answer
// is the same, the systems smaller. With a lid (never symmetric) the mesh stays as it is.
mesh::PanelMesh with_symmetry_marked(const mesh::PanelMesh& mesh, bool lid) {
  if (lid || mesh.symmetric_y || mesh.symmetric_x || !mesh::mirror_symmetric(mesh, 1))
    return mesh;
  auto part = [&](bool also_x) -> std::optional<mesh::PanelMesh> {
    try {
      mesh::PanelMesh p = mesh::symmetrize(mesh, also_x);
      if ((also_x ? 4 : 2) * p.size() == mesh.size())
        return p;
    } catch (const mesh::MeshError&) {
      // a panel across a plane of symmetry
    }
    return std::nullopt;
  };
  if (mesh::mirror_symmetric(mesh, 0))
    if (auto quarter = part(true))
      return *quarter;
  if (auto half = part(false))
    return *half;
  return mesh;
}

} // namespace

FrequencySolver::FrequencySolver(const mesh::PanelMesh& mesh, bool lid, bool use_symmetry,
                                 double depth)
    : FrequencySolver(Prepared{}, use_symmetry ? with_symmetry_marked(mesh, lid) : mesh, lid,
                      use_symmetry, depth) {}

FrequencySolver::FrequencySolver(Prepared, const mesh::PanelMesh& mesh, bool lid, bool use_symmetry,
                                 double depth)
    : body_panels_(int(unfold(mesh).size())), images_(lid || !use_symmetry || !mesh.symmetric_y ? 1
                                                      : mesh.symmetric_x                        ? 4
                                                                         : 2) {
  auto device = std::make_shared<Device>();
  // Quarter meshes unfold as [Q, its y-mirror, the x-mirrors of both]: image k of panel a is
  // a + k q. A y-half is unfolded in x first, so that its y-mirror follows the whole half.
  device->panels =
      lid ? make_panel_set(mesh, irregular_frequency_lid(mesh))
          : make_panel_set(mesh.symmetric_y && images_ != 4 ? mirror_halves_last(mesh) : mesh);
  const int n = device->panels.count();
  all_panels_ = n;
  device->rankine_image_s = panel::DenseMatrix<MemSpace>("panel::S_rankine_image", n, n);
  device->rankine_image_d = panel::DenseMatrix<MemSpace>("panel::D_rankine_image", n, n);
  device_ = device;
  const auto& panel_set = device->panels;
  height_ = mesh::draft(mesh);
  depth_ = depth;
  panel::assemble_rankine_image_matrices(panel_set, device->rankine_image_s,
                                         device->rankine_image_d, checked_depth(depth, height_));
  modes_ = rigid_body_normals(panel_set).topRows(body_panels_);
  auto area = Kokkos::create_mirror_view_and_copy(HostSpace(), panel_set.area);
  auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), panel_set.centroid);
  auto nn = Kokkos::create_mirror_view_and_copy(HostSpace(), panel_set.normal);
  for (int i = 0; i < body_panels_; ++i) {
    area_.push_back(area(i));
    centroid_.push_back({c(i, 0), c(i, 1), c(i, 2)});
    normal_.push_back({nn(i, 0), nn(i, 1), nn(i, 2)});
  }
}

namespace {

using Cmat = Eigen::MatrixXcd;

Cmat to_host_matrix(const panel::ComplexMatrix<MemSpace>& a) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), a);
  Cmat out(h.extent(0), h.extent(1));
  for (std::size_t i = 0; i < h.extent(0); ++i)
    for (std::size_t j = 0; j < h.extent(1); ++j)
      out(i, j) = {h(i, j).real(), h(i, j).imag()};
  return out;
}

// Each parity class's system of one frequency on the device (kernels/panel/free_surface_green.hpp):
// all the panels when there is no symmetry (the lid's included), else the first q. Sources on
// the body only: a dipole layer on z = 0 is K times a source layer there (G satisfies the
// free-surface condition), so the lid's rows have no jump term, only the layers' values.
// potential() gives phi on the body for a normal velocity there, by the host LU (a class's
// matrices copied over once, on first use) or by GMRES with them left on the device.
class ParitySystems {
public:
  // lhs and source: one matrix of each per class, the solver's workspace (overwritten whole).
  ParitySystems(const panel::ComplexMatrices<MemSpace>& m, int body_panels, int images, int n,
                const std::vector<panel::ComplexMatrix<MemSpace>>& lhs,
                const std::vector<panel::ComplexMatrix<MemSpace>>& source, double gmres_tolerance,
                bool gmres_fallback, double omega)
      : images_(images), q_(body_panels / images), size_(images > 1 ? q_ : n),
        width_(images > 1 ? q_ : body_panels), body_panels_(body_panels),
        gmres_tolerance_(gmres_tolerance), gmres_fallback_(gmres_fallback), omega_(omega),
        device_lhs_(lhs), device_source_(source), lu_(std::size_t(images)),
        source_(std::size_t(images)) {
    for (int c = 0; c < images; ++c)
      panel::build_parity_system_matrices(m, body_panels, images, c, device_lhs_[std::size_t(c)],
                                          device_source_[std::size_t(c)]);
  }

  // phi for a normal velocity v on the body: v projected on each parity class, the class's
  // potential spread back over the images with their signs (one class of all panels without
  // symmetry).
  Cmat potential(const Cmat& v) {
    Cmat phi = Cmat::Zero(body_panels_, v.cols());
    for (int c = 0; c < images_; ++c) {
      Cmat part = Cmat::Zero(width_, v.cols());
      for (int k = 0; k < images_; ++k)
        part += (panel::image_sign(c, k) / images_) * v.middleRows(k * q_, width_);
      if (part.isZero(0.0))
        continue; // a mode of another parity
      const Cmat p = solve_class(c, part);
      for (int k = 0; k < images_; ++k)
        phi.middleRows(k * q_, width_) += panel::image_sign(c, k) * p.topRows(width_);
    }
    return phi;
  }

  int gmres_iterations() const { return gmres_iterations_; }
  int lu_fallbacks() const { return lu_fallbacks_; }

private:
  // The potential of class c for its projected normal velocity v: L^-1 (-S v).
  Cmat solve_by_lu(int c, const Cmat& v) {
    const std::size_t k = std::size_t(c);
    if (!lu_[k]) {
      lu_[k].emplace(to_host_matrix(device_lhs_[k]));
      source_[k] = to_host_matrix(device_source_[k]);
    }
    return lu_[k]->solve(-source_[k] * v);
  }

  Cmat solve_class(int c, const Cmat& v) {
    if (gmres_tolerance_ <= 0)
      return solve_by_lu(c, v);
    // With the fallback, a class whose GMRES stalls (300 iterations) is solved by the LU instead.
    const int gmres_limit = gmres_fallback_ ? 300 : 2000;
    Cmat out(size_, v.cols());
    // The columns in blocks that share each product with the matrix.
    for (int first = 0; first < v.cols(); first += panel::max_block_columns) {
      const int k = std::min(panel::max_block_columns, int(v.cols()) - first);
      panel::ComplexBlock<MemSpace> in("panel::gmres_v", width_, k),
          rhs("panel::gmres_b", size_, k), x("panel::gmres_x", size_, k);
      auto in_host = Kokkos::create_mirror_view(in);
      for (int i = 0; i < width_; ++i)
        for (int col = 0; col < k; ++col)
          in_host(i, col) = panel::Cplx(-v(i, first + col).real(), -v(i, first + col).imag());
      Kokkos::deep_copy(in, in_host);
      panel::complex_matrix_block(device_source_[std::size_t(c)], in, rhs);
      const panel::GmresReport report = panel::solve_block_gmres(
          device_lhs_[std::size_t(c)], rhs, x, gmres_tolerance_, 100, gmres_limit);
      if (!report.converged) {
        if (gmres_fallback_) {
          ++lu_fallbacks_;
          return solve_by_lu(c, v);
        }
        throw std::runtime_error("GMRES did not converge at omega = " + std::to_string(omega_) +
                                 " rad/s: residual " + std::to_string(report.relative_residual) +
                                 " after " + std::to_string(report.iterations) +
                                 " iterations (solver.gmres_tolerance)");
      }
      gmres_iterations_ = std::max(gmres_iterations_, report.iterations);
      auto x_host = Kokkos::create_mirror_view_and_copy(HostSpace(), x);
      for (int i = 0; i < size_; ++i)
        for (int col = 0; col < k; ++col)
          out(i, first + col) = {x_host(i, col).real(), x_host(i, col).imag()};
    }
    return out;
  }

  int images_, q_, size_, width_, body_panels_;
  double gmres_tolerance_;
  bool gmres_fallback_;
  double omega_;
  const std::vector<panel::ComplexMatrix<MemSpace>>& device_lhs_;
  const std::vector<panel::ComplexMatrix<MemSpace>>& device_source_;
  std::vector<std::optional<Eigen::PartialPivLU<Cmat>>> lu_;
  std::vector<Cmat> source_;
  int gmres_iterations_ = 0, lu_fallbacks_ = 0;
};

// Seconds between laps, each lap taken when the device's work so far is done.
class StageClock {
public:
  double lap() {
    Kokkos::fence();
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return seconds;
  }

private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Incident potential: phi0 = -(i g / omega) Z(z) e^{ik(x cos b + y sin b)}, Z = e^{Kz} in deep
// water, cosh k(z + h) / cosh kh in depth h (k = k0), so that zeta = (i omega / g) phi0 at
// z = 0 has unit amplitude.
struct IncidentWave {
  panel::FiniteDepth fd;
  double K, k, omega, g;

  IncidentWave(const panel::FiniteDepth& depth, double K_, double omega_, double g_)
      : fd(depth), K(K_), k(depth.active() ? depth.k0 : K_), omega(omega_), g(g_) {}

  // Z and dZ/dz, written with decaying exponentials only (no overflow at large kh).
  void vertical(double z, double& Z, double& dZ) const {
    if (!fd.active()) {
      Z = std::exp(K * z);
      dZ = K * Z;
      return;
    }
    const double h = fd.depth, e = std::exp(k * z), b = std::exp(-2 * k * (z + h)),
                 c = 1 + std::exp(-2 * k * h);
    Z = e * (1 + b) / c;
    dZ = k * e * (1 - b) / c;
  }

  // phi0 / Z: the horizontal factor at (x, y) for heading beta.
  std::complex<double> horizontal(double x, double y, double beta) const {
    const std::complex<double> I(0, 1);
    return -(I * g / omega) * std::exp(I * k * (x * std::cos(beta) + y * std::sin(beta)));
  }
};

// The body's solution at one frequency: the radiation potentials (panels x 6), and per heading
// the diffraction potential and the incident wave's normal velocity (panels x headings).
struct BodySolution {
  const Cmat& radiation;
  const Cmat& diffraction;
  const Cmat& incident_normal_velocity;
};

// The potentials at field points, phi(x) = (D phi - S dphi/dn) / (4 pi) from the body's panels,
// plus the incident wave for the wave problem.
void field_potentials(const panel::PanelSet<MemSpace>& panels,
                      const std::vector<std::array<double, 3>>& field_points,
                      const Eigen::MatrixXd& modes, const panel::FiniteDepth& fd,
                      const IncidentWave& wave, const std::vector<double>& headings,
                      const BodySolution& body, FrequencyResult& result) {
  const int nb = int(modes.rows()), np = int(field_points.size()), nh = int(headings.size());
  Kokkos::View<Real* [3], Kokkos::LayoutRight, MemSpace> points("panel::field_points", np);
  auto host_points = Kokkos::create_mirror_view(points);
  for (int p = 0; p < np; ++p)
    for (int c = 0; c < 3; ++c)
      host_points(p, c) = field_points[std::size_t(p)][std::size_t(c)];
  Kokkos::deep_copy(points, host_points);
  panel::ComplexMatrices<MemSpace> f{panel::DenseMatrix<MemSpace>("panel::field_S_re", np, nb),
                                     panel::DenseMatrix<MemSpace>("panel::field_S_im", np, nb),
                                     panel::DenseMatrix<MemSpace>("panel::field_D_re", np, nb),
                                     panel::DenseMatrix<MemSpace>("panel::field_D_im", np, nb)};
  panel::assemble_field_matrices(panels, points, wave.K, fd, wave_green_table(), nb, f);
  auto pull = [&](const panel::DenseMatrix<MemSpace>& re, const panel::DenseMatrix<MemSpace>& im) {
    auto hr = Kokkos::create_mirror_view_and_copy(HostSpace(), re);
    auto hi = Kokkos::create_mirror_view_and_copy(HostSpace(), im);
    Cmat out(np, nb);
    for (int p = 0; p < np; ++p)
      for (int j = 0; j < nb; ++j)
        out(p, j) = {hr(p, j), hi(p, j)};
    return out;
  };
  const Cmat Sx = pull(f.s_re, f.s_im), Dx = pull(f.d_re, f.d_im);
  const double inv4pi = 1 / (4 * M_PI);
  result.field_radiation = inv4pi * (Dx * body.radiation - Sx * modes.cast<std::complex<double>>());
  result.field_wave = inv4pi * (Dx * body.diffraction + Sx * body.incident_normal_velocity);
  for (int p = 0; p < np; ++p) {
    const auto& x = field_points[std::size_t(p)];
    double Z, dZ;
    wave.vertical(x[2], Z, dZ);
    for (int h = 0; h < nh; ++h)
      result.field_wave(p, h) += Z * wave.horizontal(x[0], x[1], headings[std::size_t(h)]);
  }
}

} // namespace

// A frequency's matrices, allocated on the first solve and overwritten whole by each: the Green
// function's S and D (rows x all panels), and each parity class's system and source matrices.
// Uninitialised and kept, they cost no zeroing and no page faults per frequency (at 2028 panels
// without symmetry that was 0.2 s, as much as the solve).
struct FrequencySolver::Workspace {
  panel::ComplexMatrices<MemSpace> green;
  std::vector<panel::ComplexMatrix<MemSpace>> lhs, source;

  Workspace(int rows, int n, int images, int size, int width)
      : green{uninitialised_matrix("panel::S_re", rows, n),
              uninitialised_matrix("panel::S_im", rows, n),
              uninitialised_matrix("panel::D_re", rows, n),
              uninitialised_matrix("panel::D_im", rows, n)} {
    for (int c = 0; c < images; ++c) {
      lhs.emplace_back(
          Kokkos::view_alloc(std::string("panel::system"), Kokkos::WithoutInitializing), size,
          size);
      source.emplace_back(
          Kokkos::view_alloc(std::string("panel::source"), Kokkos::WithoutInitializing), size,
          width);
    }
  }

  static panel::DenseMatrix<MemSpace> uninitialised_matrix(const std::string& label, int rows,
                                                           int columns) {
    return panel::DenseMatrix<MemSpace>(Kokkos::view_alloc(label, Kokkos::WithoutInitializing),
                                        rows, columns);
  }
};

RadiationResult FrequencySolver::radiation_coefficients(double omega, double rho,
                                                        const Eigen::MatrixXcd& phi) const {
  RadiationResult r;
  r.omega = omega;
  for (int k = 0; k < 6; ++k)
    for (int l = 0; l < 6; ++l) {
      std::complex<double> sum = 0;
      for (int i = 0; i < body_panels_; ++i)
        sum += phi(i, l) * modes_(i, k) * area_[std::size_t(i)];
      const std::complex<double> f = -rho * sum; // = A + i B / omega
      r.added_mass(k, l) = f.real();
      r.damping(k, l) = omega * f.imag();
    }
  return r;
}

FrequencyResult FrequencySolver::solve(double omega, const std::vector<double>& headings,
                                       double rho, double g) const {
  StageClock clock;
  const auto& panel_set = device_->panels;
  const int n = panel_set.count(), nb = body_panels_, images = images_, q = nb / images;
  const int rows = images > 1 ? q : n;
  const double K = omega * omega / g;
  const panel::FiniteDepth fd =
      panel::finite_depth_parameters(checked_depth(depth_, height_), K, height_);
  if (!workspace_)
    workspace_ =
        std::make_shared<Workspace>(rows, n, images, images > 1 ? q : n, images > 1 ? q : nb);
  const panel::ComplexMatrices<MemSpace>& m = workspace_->green;
  panel::assemble_free_surface_matrices(panel_set, K, fd, wave_green_table(),
                                        device_->rankine_image_s, device_->rankine_image_d, m, nb,
                                        rows);
  last_timings_ = Timings{};
  last_timings_.assembly = clock.lap();
  ParitySystems systems(m, nb, images, n, workspace_->lhs, workspace_->source, gmres_tolerance_,
                        gmres_fallback_, omega);
  last_timings_.systems = clock.lap();
  // The incident wave on the body, per heading: its potential and normal velocity. The
  // diffraction potential cancels that velocity (dphi_D/dn = -dphi0/dn) and shares the
  // radiation problem's matrix: the six modes and every heading are solved together.
  const IncidentWave wave(fd, K, omega, g);
  const std::complex<double> I(0, 1);
  const int nh = int(headings.size());
  Cmat phi0_all(nb, nh), dphi0_all(nb, nh);
  for (int h = 0; h < nh; ++h) {
    const double beta = headings[std::size_t(h)];
    for (int i = 0; i < nb; ++i) {
      const auto& c = centroid_[std::size_t(i)];
      const auto& nn = normal_[std::size_t(i)];
      double Z, dZ;
      wave.vertical(c[2], Z, dZ);
      const std::complex<double> horizontal = wave.horizontal(c[0], c[1], beta);
      const std::complex<double> incident = Z * horizontal;
      phi0_all(i, h) = incident;
      const std::complex<double> gx = I * wave.k * std::cos(beta) * incident,
                                 gy = I * wave.k * std::sin(beta) * incident, gz = dZ * horizontal;
      dphi0_all(i, h) = gx * nn[0] + gy * nn[1] + gz * nn[2];
    }
  }
  last_timings_.rest += clock.lap();
  Cmat velocities(nb, 6 + nh);
  velocities.leftCols(6) = modes_.cast<std::complex<double>>();
  velocities.rightCols(nh) = -dphi0_all;
  const Cmat potentials = systems.potential(velocities);
  const Cmat phi = potentials.leftCols(6), phid_all = potentials.rightCols(nh);
  last_timings_.potentials += clock.lap();

  FrequencyResult result;
  result.radiation = radiation_coefficients(omega, rho, phi);
  ExcitationResult& e = result.excitation;
  e.headings = headings;
  const std::complex<double> pressure_factor = I * omega * rho; // p = i omega rho phi
  for (int h = 0; h < nh; ++h) {
    Eigen::Matrix<std::complex<double>, 6, 1> fk, diff, hk;
    for (int k = 0; k < 6; ++k) {
      std::complex<double> a = 0, b = 0, hs = 0;
      for (int i = 0; i < nb; ++i) {
        const double w = modes_(i, k) * area_[std::size_t(i)];
        a += phi0_all(i, h) * w;
        b += phid_all(i, h) * w;
        // Haskind: int (phi0 n_k - phi_k dphi0/dn) dS, phi_k the unit-velocity radiation potential.
        hs += (phi0_all(i, h) * modes_(i, k) - phi(i, k) * dphi0_all(i, h)) * area_[std::size_t(i)];
      }
      // F = -int p n dS.
      fk(k) = -pressure_factor * a;
      diff(k) = -pressure_factor * b;
      hk(k) = -pressure_factor * hs;
    }
    e.froude_krylov.push_back(fk);
    e.diffraction.push_back(diff);
    e.total.push_back(fk + diff);
    e.haskind.push_back(hk);
  }
  last_gmres_iterations_ = systems.gmres_iterations();
  lu_fallbacks_ += systems.lu_fallbacks();
  if (!field_points_.empty())
    field_potentials(panel_set, field_points_, modes_, fd, wave, headings,
                     BodySolution{phi, phid_all, dphi0_all}, result);
  last_timings_.rest += clock.lap();
  return result;
}

FrequencyResult solve_frequency(const mesh::PanelMesh& mesh, double omega,
                                const std::vector<double>& headings, double rho, double g, bool lid,
                                double depth) {
  return FrequencySolver(mesh, lid, true, depth).solve(omega, headings, rho, g);
}

Eigen::Matrix<double, 6, 6> infinite_frequency_added_mass(const mesh::PanelMesh& mesh, double rho,
                                                          double depth) {
  const auto panels = make_panel_set(mesh);
  const int n = panels.count();
  const double height = mesh::draft(mesh);
  panel::DenseMatrix<MemSpace> S("panel::S_inf", n, n), D("panel::D_inf", n, n);
  panel::assemble_infinite_frequency_matrices(
      panels, S, D, panel::finite_depth_parameters(checked_depth(depth, height), 0, height));
  return added_mass_from_real_kernel(panels, S, D, rho);
}

RadiationResult radiation(const mesh::PanelMesh& mesh, double omega, double rho, double g,
                          double depth) {
  return solve_frequency(mesh, omega, {}, rho, g, false, depth).radiation;
}

} // namespace shipslosh::hydro
