#include "host/jobs/hydro_output.hpp"

#include "host/io/hdf5.hpp"
#include "host/io/run_info.hpp"
#include "host/io/sealed_file.hpp"

#include <cmath>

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

void write_hydro_database(const std::string& path, const config::HydroCase& c,
                          const HydroDatabase& d) {
  const double rho = c.density, g = c.gravity;
  const std::size_t nf = c.frequencies.size(), nh = c.headings.size(), nt = d.irf_times.size();
  io::write_sealed_file(path, [&](hid_t id) {
    io::write_run_attributes(id, "hydro", c.yaml, c.source);
    {
      io::H5Group root = io::require_group(id, "/");
      io::write_string_attribute(root.get(), "cache_key", d.cache_key);
      io::write_real_attribute(root.get(), "irregular_frequency_lid_panels", d.lid_panels);
      io::write_real_attribute(root.get(), "unknowns_per_system", d.unknowns_per_system);
      io::write_string_attribute(root.get(), "linear_solver", d.gmres ? "gmres" : "lu");
      io::write_real_attribute(root.get(), "lu_fallbacks", d.lu_fallbacks);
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
    io::write_dataset(id, b + "/properties/cb", {3}, d.hydrostatics.centre_of_buoyancy.data(), "m",
                      "Centre of buoyancy");
    io::write_dataset(id, b + "/properties/disp_vol", {1}, &d.hydrostatics.volume, "m^3",
                      "Displaced volume");
    io::write_dataset(id, b + "/properties/mass", {1}, &d.mass, "kg", "Mass (shipslosh)");
    std::vector<double> rows(36);
    auto write6x6 = [&](const std::string& path, const Matrix6& mat, double scale,
                        const std::string& units, const std::string& what) {
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          rows[i * 6 + j] = mat(i, j) * scale;
      io::write_dataset(id, path, {6, 6}, rows.data(), units, what);
    };
    write6x6(b + "/hydro_coeffs/linear_restoring_stiffness", d.restoring, 1 / (rho * g),
             "m^2, m^3, m^4", "Hydrostatic restoring stiffness / (rho g)");
    write6x6(b + "/hydro_coeffs/added_mass/inf_freq", d.added_mass_infinite, 1 / rho,
             "m^3, m^4, m^5", "Infinite-frequency added mass / rho");
    write6x6(b + "/properties/mass_matrix", d.mass_matrix, 1, "kg, kg m, kg m^2",
             "Rigid-body mass matrix about the origin (shipslosh)");
    io::write_dataset(id, b + "/hydro_coeffs/added_mass/all", {6, 6, nf},
                      stack(d.tables.added_mass, std::vector<double>(nf, 1 / rho)).data(),
                      "m^3, m^4, m^5", "Added mass / rho");
    std::vector<double> b_scale;
    for (double w : c.frequencies)
      b_scale.push_back(1 / (rho * w));
    io::write_dataset(id, b + "/hydro_coeffs/radiation_damping/all", {6, 6, nf},
                      stack(d.tables.damping, b_scale).data(), "m^3, m^4, m^5",
                      "Radiation damping / (rho omega)");
    io::write_dataset(id, b + "/hydro_coeffs/radiation_damping/impulse_response_fun/K", {6, 6, nt},
                      d.irf.data(), "m^2/s^2 (translation) ...",
                      "Radiation impulse response function / rho");
    io::write_dataset(id, b + "/hydro_coeffs/radiation_damping/impulse_response_fun/t", {nt},
                      d.irf_times.data(), "s", "Time of the impulse response function");
    write_complex(id, b + "/hydro_coeffs/excitation", d.tables.excitation, 1 / (rho * g),
                  "m^2, m^3", "Excitation force / (rho g)");
    write_complex(id, b + "/hydro_coeffs/excitation/froude-krylov", d.tables.froude_krylov,
                  1 / (rho * g), "m^2, m^3", "Froude-Krylov force / (rho g)");
    write_complex(id, b + "/hydro_coeffs/excitation/scattering", d.tables.diffraction,
                  1 / (rho * g), "m^2, m^3", "Scattering (diffraction) force / (rho g)");
    write_complex(id, b + "/rao", d.tables.rao, 1, "m/m, rad/m",
                  "Response amplitude operator (shipslosh)");
    if (!c.field_points.empty())
      write_field_points(id, b, c, d.tables);
  });
}

} // namespace shipslosh::jobs
