#include "host/jobs/hydro_job.hpp"

#include "host/hydro/hydrostatics.hpp"
#include "host/hydro/radiation.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/progress.hpp"
#include "host/io/run_info.hpp"
#include "host/io/sealed_file.hpp"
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

// (6, 6, nf) in C order from per-frequency 6x6 matrices, scaled.
std::vector<double> stack(const std::vector<Eigen::Matrix<double, 6, 6>>& m,
                          const std::vector<double>& scale) {
  const std::size_t nf = m.size();
  std::vector<double> out(36 * nf);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (std::size_t f = 0; f < nf; ++f)
        out[(i * 6 + j) * nf + f] = m[f](i, j) * scale[f];
  return out;
}

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6c = Eigen::Matrix<std::complex<double>, 6, 1>;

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

// What the panel method gives at every frequency, and the RAOs of the body it makes.
struct FrequencyTables {
  std::vector<Matrix6> added_mass, damping;
  std::vector<std::vector<Vector6c>> excitation, froude_krylov, diffraction,
      rao; // [frequency][heading]
  std::vector<Eigen::MatrixXcd> field_radiation, field_wave;
  double seconds_per_frequency = 0;
};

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

// The body's complex per-mode, per-heading, per-frequency values in BEMIO's (6, nh, nf) layout.
void write_complex(hid_t id, const std::string& base, const std::vector<std::vector<Vector6c>>& v,
                   double scale, const std::string& units, const std::string& what) {
  const std::size_t nf = v.size(), nh = nf ? v.front().size() : 0;
  std::vector<double> re(6 * nh * nf), im(re.size()), mag(re.size()), ph(re.size());
  for (int i = 0; i < 6; ++i)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t f = 0; f < nf; ++f) {
        // BEMIO's e^{+i omega t} convention: the conjugate of ours.
        const std::complex<double> z = std::conj(v[f][h](i) * scale);
        const std::size_t at = (i * nh + h) * nf + f;
        re[at] = z.real();
        im[at] = z.imag();
        mag[at] = std::abs(z);
        ph[at] = std::arg(z);
      }
  io::write_dataset(id, base + "/re", {6, nh, nf}, re.data(), units, what + ", real part");
  io::write_dataset(id, base + "/im", {6, nh, nf}, im.data(), units, what + ", imaginary part");
  io::write_dataset(id, base + "/mag", {6, nh, nf}, mag.data(), units, what + ", magnitude");
  io::write_dataset(id, base + "/phase", {6, nh, nf}, ph.data(), "rad", what + ", phase");
}

// The dynamic pressure p = i omega rho phi over rho g (on z = 0 the elevation) at the field
// points, e^{+i omega t} like the excitation: per unit velocity of each mode, and per unit
// incident amplitude.
void write_field_points(hid_t id, const std::string& body, const config::HydroCase& c,
                        const FrequencyTables& t) {
  const std::size_t np = c.field_points.size(), nf = c.frequencies.size(), nh = c.headings.size();
  std::vector<double> xyz;
  for (const auto& x : c.field_points)
    xyz.insert(xyz.end(), x.begin(), x.end());
  const std::string fb = body + "/shipslosh_field";
  io::write_dataset(id, fb + "/points", {np, 3}, xyz.data(), "m",
                    "Field points (output.field_points)");
  auto write_field = [&](const std::string& name, const std::vector<Eigen::MatrixXcd>& v,
                         std::size_t columns, const std::string& units, const std::string& what) {
    std::vector<double> re(columns * np * nf), im(re.size());
    for (std::size_t m = 0; m < columns; ++m)
      for (std::size_t p = 0; p < np; ++p)
        for (std::size_t f = 0; f < nf; ++f) {
          const std::complex<double> z =
              std::conj(std::complex<double>(0, c.frequencies[f] / c.gravity) *
                        v[f](Eigen::Index(p), Eigen::Index(m)));
          re[(m * np + p) * nf + f] = z.real();
          im[(m * np + p) * nf + f] = z.imag();
        }
    io::write_dataset(id, fb + "/" + name + "/re", {columns, np, nf}, re.data(), units,
                      what + ", real part");
    io::write_dataset(id, fb + "/" + name + "/im", {columns, np, nf}, im.data(), units,
                      what + ", imaginary part");
  };
  write_field("radiation", t.field_radiation, 6, "m/(m/s), m/(rad/s)",
              "Dynamic pressure / (rho g) per unit velocity of each mode (on z = 0 the elevation)");
  write_field("wave", t.field_wave, nh, "m/m",
              "Dynamic pressure / (rho g) of the incident and diffracted wave per unit amplitude "
              "(on z = 0 the elevation)");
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

  const std::size_t nf = c.frequencies.size(), nh = c.headings.size(), nt = times.size();
  io::write_sealed_file(summary.result_file, [&](hid_t id) {
    io::write_run_attributes(id, "hydro", c.yaml, c.source);
    {
      io::H5Group root = io::require_group(id, "/");
      io::write_string_attribute(root.get(), "cache_key", key);
      io::write_real_attribute(root.get(), "irregular_frequency_lid_panels", solver.lid_panels());
      io::write_real_attribute(root.get(), "unknowns_per_system", solver.system_size());
      io::write_string_attribute(root.get(), "linear_solver", solver.uses_gmres() ? "gmres" : "lu");
      io::write_real_attribute(root.get(), "lu_fallbacks", solver.lu_fallbacks());
      io::write_string_attribute(root.get(), "convention",
                                 "BEMIO: excitation for e^{+i omega t}; A/rho, B/(rho omega), "
                                 "X/(rho g), C/(rho g), K/rho");
    }
    std::vector<double> periods, headings_deg;
    for (double w : c.frequencies)
      periods.push_back(2 * M_PI / w);
    for (double h : c.headings)
      headings_deg.push_back(h * 180 / M_PI);
    io::write_dataset(id, "/simulation_parameters/w", {nf}, c.frequencies.data(), "rad/s",
                      "Wave frequencies");
    io::write_dataset(id, "/simulation_parameters/T", {nf}, periods.data(), "s", "Wave periods");
    io::write_dataset(id, "/simulation_parameters/wave_dir", {nh}, headings_deg.data(), "deg",
                      "Wave headings");
    if (std::isfinite(c.depth))
      io::write_dataset(id, "/simulation_parameters/water_depth", {1}, &c.depth, "m",
                        "Water depth");
    else
      io::write_string_dataset(id, "/simulation_parameters/water_depth", "infinite", "Water depth");
    io::write_dataset(id, "/simulation_parameters/rho", {1}, &rho, "kg/m^3", "Water density");
    io::write_dataset(id, "/simulation_parameters/g", {1}, &g, "m/s^2",
                      "Gravitational acceleration");
    const double scaled = 0;
    io::write_dataset(id, "/simulation_parameters/scaled", {1}, &scaled, "", "Data is not scaled");
    const std::string b = "/body1";
    io::write_string_dataset(id, b + "/properties/name", c.body_name, "Body name");
    const double number = 1;
    io::write_dataset(id, b + "/properties/body_number", {1}, &number, "", "Body number");
    io::write_dataset(id, b + "/properties/cg", {3}, c.centre_of_gravity.data(), "m",
                      "Centre of gravity");
    io::write_dataset(id, b + "/properties/cb", {3}, hs.centre_of_buoyancy.data(), "m",
                      "Centre of buoyancy");
    io::write_dataset(id, b + "/properties/disp_vol", {1}, &hs.volume, "m^3", "Displaced volume");
    io::write_dataset(id, b + "/properties/mass", {1}, &m, "kg", "Mass (shipslosh)");
    std::vector<double> rows(36);
    auto write6x6 = [&](const std::string& path, const Matrix6& mat, double scale,
                        const std::string& units, const std::string& what) {
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          rows[i * 6 + j] = mat(i, j) * scale;
      io::write_dataset(id, path, {6, 6}, rows.data(), units, what);
    };
    write6x6(b + "/hydro_coeffs/linear_restoring_stiffness", C, 1 / (rho * g), "m^2, m^3, m^4",
             "Hydrostatic restoring stiffness / (rho g)");
    write6x6(b + "/hydro_coeffs/added_mass/inf_freq", a_inf, 1 / rho, "m^3, m^4, m^5",
             "Infinite-frequency added mass / rho");
    write6x6(b + "/properties/mass_matrix", M, 1, "kg, kg m, kg m^2",
             "Rigid-body mass matrix about the origin (shipslosh)");
    io::write_dataset(id, b + "/hydro_coeffs/added_mass/all", {6, 6, nf},
                      stack(t.added_mass, std::vector<double>(nf, 1 / rho)).data(), "m^3, m^4, m^5",
                      "Added mass / rho");
    std::vector<double> b_scale;
    for (double w : c.frequencies)
      b_scale.push_back(1 / (rho * w));
    io::write_dataset(id, b + "/hydro_coeffs/radiation_damping/all", {6, 6, nf},
                      stack(t.damping, b_scale).data(), "m^3, m^4, m^5",
                      "Radiation damping / (rho omega)");
    io::write_dataset(id, b + "/hydro_coeffs/radiation_damping/impulse_response_fun/K", {6, 6, nt},
                      irf.data(), "m^2/s^2 (translation) ...",
                      "Radiation impulse response function / rho");
    io::write_dataset(id, b + "/hydro_coeffs/radiation_damping/impulse_response_fun/t", {nt},
                      times.data(), "s", "Time of the impulse response function");
    write_complex(id, b + "/hydro_coeffs/excitation", t.excitation, 1 / (rho * g), "m^2, m^3",
                  "Excitation force / (rho g)");
    write_complex(id, b + "/hydro_coeffs/excitation/froude-krylov", t.froude_krylov, 1 / (rho * g),
                  "m^2, m^3", "Froude-Krylov force / (rho g)");
    write_complex(id, b + "/hydro_coeffs/excitation/scattering", t.diffraction, 1 / (rho * g),
                  "m^2, m^3", "Scattering (diffraction) force / (rho g)");
    write_complex(id, b + "/rao", t.rao, 1, "m/m, rad/m",
                  "Response amplitude operator (shipslosh)");
    if (!c.field_points.empty())
      write_field_points(id, b, c, t);
  });
  return summary;
}

} // namespace shipslosh::jobs
