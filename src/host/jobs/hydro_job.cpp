#include "host/jobs/hydro_job.hpp"

#include "host/hydro/hydrostatics.hpp"
#include "host/hydro/radiation.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/progress.hpp"
#include "host/io/sealed_file.hpp"
#include "host/jobs/hydro_output.hpp"
#include "host/ship/ship_model.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace shipslosh::jobs {

namespace {

// Rigid-body mass matrix about the origin; radii of gyration about G default to the usual ship
// estimates 0.35 B (roll) and 0.25 L (pitch, yaw) from the mesh's extents.
Matrix6 hull_mass_matrix(const config::HydroCase& c, double m) {
  const mesh::PanelMesh full = hydro::unfold(c.mesh);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& v : full.vertices)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], v[d]);
      hi[d] = std::max(hi[d], v[d]);
    }
  std::array<double, 3> k = c.radii_of_gyration;
  if (k[0] <= 0)
    k[0] = 0.35 * (hi[1] - lo[1]);
  if (k[1] <= 0)
    k[1] = 0.25 * (hi[0] - lo[0]);
  if (k[2] <= 0)
    k[2] = 0.25 * (hi[0] - lo[0]);
  const Eigen::Vector3d rg(c.centre_of_gravity[0], c.centre_of_gravity[1], c.centre_of_gravity[2]);
  const Eigen::Matrix3d inertia_g =
      m * Eigen::Vector3d(k[0] * k[0], k[1] * k[1], k[2] * k[2]).asDiagonal();
  return ship::rigid_mass_matrix(m, rg, inertia_g);
}

FrequencyTables solve_frequencies(const config::HydroCase& c, hydro::FrequencySolver& solver,
                                  const Matrix6& M, const Matrix6& C, bool progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t nf = c.frequencies.size(), nh = c.headings.size();
  FrequencyTables t;
  t.added_mass.resize(nf);
  t.damping.resize(nf);
  t.excitation.resize(nf);
  t.froude_krylov.resize(nf);
  t.diffraction.resize(nf);
  t.rao.resize(nf);
  t.field_radiation.resize(nf);
  t.field_wave.resize(nf);
  io::Progress bar("hydro " + c.body_name, double(nf), stderr, 10.0, "frequencies", "solved");
  for (std::size_t f = 0; f < nf; ++f) {
    const double w = c.frequencies[f];
    const hydro::FrequencyResult r = solver.solve(w, c.headings, c.density, c.gravity);
    t.added_mass[f] = r.radiation.added_mass;
    t.damping[f] = r.radiation.damping;
    t.excitation[f] = r.excitation.total;
    t.froude_krylov[f] = r.excitation.froude_krylov;
    t.diffraction[f] = r.excitation.diffraction;
    t.field_radiation[f] = r.field_radiation;
    t.field_wave[f] = r.field_wave;
    // RAO = [-w^2 (M + A) - i w (B + B_roll) + C]^-1 X  (e^{-i omega t}); the roll damping is a
    // fraction of the critical value with this frequency's added inertia.
    const Matrix6& A = t.added_mass[f];
    Matrix6 Bv = Matrix6::Zero();
    if (C(3, 3) > 0)
      Bv(3, 3) = 2 * c.roll_damping * std::sqrt(C(3, 3) * (M(3, 3) + A(3, 3)));
    const Eigen::Matrix<std::complex<double>, 6, 6> H =
        (-w * w * (M + A)).cast<std::complex<double>>() -
        std::complex<double>(0, w) * (t.damping[f] + Bv) + C.cast<std::complex<double>>();
    const auto lu = H.partialPivLu();
    for (std::size_t h = 0; h < nh; ++h)
      t.rao[f].push_back(lu.solve(t.excitation[f][h]));
    if (progress)
      bar.update(double(f + 1), long(f + 1));
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.seconds_per_frequency = nf ? seconds / nf : 0;
  if (progress)
    bar.finish(double(nf), long(nf));
  return t;
}

// Radiation impulse response K(t) = (2/pi) int B(w) cos(w t) dw over the computed range, over rho,
// as (6, 6, nt) in C order, at twenty samples per period of the highest frequency (fine enough to
// interpolate linearly).
void impulse_response_table(const config::HydroCase& c, const std::vector<Matrix6>& B,
                            std::vector<double>& times, std::vector<double>& irf) {
  const std::size_t nf = c.frequencies.size();
  const double duration =
      c.irf_duration > 0 ? c.irf_duration : 20 * 2 * M_PI / c.frequencies.front();
  const double dt = M_PI / (10 * c.frequencies.back());
  const std::size_t nt = std::size_t(duration / dt) + 1;
  times.assign(nt, 0.0);
  irf.assign(36 * nt, 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    times[t] = t * dt;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        double sum = 0;
        for (std::size_t f = 0; f + 1 < nf; ++f) {
          const double w0 = c.frequencies[f], w1 = c.frequencies[f + 1];
          sum += 0.5 * (w1 - w0) *
                 (B[f](i, j) * std::cos(w0 * times[t]) + B[f + 1](i, j) * std::cos(w1 * times[t]));
        }
        irf[(i * 6 + j) * nt + t] = 2 / M_PI * sum / c.density;
      }
  }
}

} // namespace

std::string hydro_cache_key(const config::HydroCase& c) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, std::size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k)
      h = (h ^ p[k]) * 1099511628211ull;
  };
  const mesh::PanelMesh full = hydro::unfold(c.mesh);
  for (const auto& panel : full.panels)
    for (int k = 0; k < 4; ++k)
      mix(full.vertices[panel[k]].data(), 3 * sizeof(double));
  mix(c.frequencies.data(), c.frequencies.size() * sizeof(double));
  mix(c.headings.data(), c.headings.size() * sizeof(double));
  const double params[3] = {c.density, c.gravity, std::isfinite(c.depth) ? c.depth : -1.0};
  mix(params, sizeof params);
  // Everything else the file holds depends on: the mass properties (restoring, RAOs), the RAOs'
  // roll damping, the impulse response's length, the field points.
  const double body[9] = {c.mass,
                          c.centre_of_gravity[0],
                          c.centre_of_gravity[1],
                          c.centre_of_gravity[2],
                          c.radii_of_gyration[0],
                          c.radii_of_gyration[1],
                          c.radii_of_gyration[2],
                          c.roll_damping,
                          c.irf_duration};
  mix(body, sizeof body);
  for (const auto& x : c.field_points)
    mix(x.data(), 3 * sizeof(double));
  std::ostringstream s;
  // The revision of the panel method: a database written by an older one is computed again
  // (2: the tabulated wave part and the warped quads' centroid, 2026-12-15).
  s << std::hex << h << (std::isfinite(c.depth) ? "-finite" : "-deep")
    << (c.irregular_frequency_lid ? "-lid" : "") << "-r2";
  return s.str();
}

HydroRunSummary run_hydro_job(const config::HydroCase& c, const std::string& out_dir,
                              bool progress) {
  HydroRunSummary summary;
  summary.result_file = out_dir + "/hydro.h5";
  summary.frequencies = int(c.frequencies.size());
  const std::string key = hydro_cache_key(c);
  if (std::filesystem::exists(summary.result_file)) {
    // Used only when whole and of the same problem; anything else is computed again.
    const std::string problem = io::seal_problem(summary.result_file);
    if (problem.empty()) {
      io::H5File old = io::open_file_read(summary.result_file);
      io::H5Group root = io::require_group(old.get(), "/");
      if (H5Aexists(root.get(), "cache_key") > 0 &&
          io::read_string_attribute(root.get(), "cache_key") == key) {
        summary.cached = true;
        return summary;
      }
    } else if (progress) {
      std::fprintf(stderr, "hydro: %s: %s: computed again\n", summary.result_file.c_str(),
                   problem.c_str());
    }
  }
  std::filesystem::create_directories(out_dir);
  const double rho = c.density, g = c.gravity;
  const hydro::Hydrostatics hs = hydro::compute_hydrostatics(c.mesh);
  hydro::MassProperties mass;
  mass.mass = c.mass > 0 ? c.mass : rho * hs.volume;
  mass.centre_of_gravity = c.centre_of_gravity;
  const Matrix6 C = hydro::restoring_matrix(hs, mass, rho, g);
  const double m = mass.mass;
  const Matrix6 M = hull_mass_matrix(c, m);

  const Matrix6 a_inf = hydro::infinite_frequency_added_mass(c.mesh, rho, c.depth);
  // The Rankine-image part, once for all frequencies.
  hydro::FrequencySolver solver(c.mesh, c.irregular_frequency_lid, true, c.depth);
  solver.set_field_points(c.field_points);
  if (c.linear_solver == "gmres")
    solver.use_gmres(c.gmres_tolerance);
  if (c.linear_solver == "auto")
    solver.use_gmres_when_large(c.gmres_tolerance);
  const FrequencyTables t = solve_frequencies(c, solver, M, C, progress);
  summary.seconds_per_frequency = t.seconds_per_frequency;
  std::vector<double> times, irf;
  impulse_response_table(c, t.damping, times, irf);

  HydroDatabase database{key,
                         solver.lid_panels(),
                         solver.system_size(),
                         solver.uses_gmres(),
                         solver.lu_fallbacks(),
                         hs,
                         m,
                         M,
                         C,
                         a_inf,
                         t,
                         times,
                         irf};
  write_hydro_database(summary.result_file, c, database);
  return summary;
}

} // namespace shipslosh::jobs
