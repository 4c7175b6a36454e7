#include "host/ship/hydro_database.hpp"

#include "host/io/hdf5.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shipslosh::ship {

namespace {

// The bracketing index i (x[i] <= v <= x[i+1]) and weight of v in the ascending table x.
std::pair<std::size_t, double> bracket(const std::vector<double>& x, double v, const char* what) {
  if (x.size() == 1) {
    if (std::abs(v - x[0]) > 1e-9 * std::max(1.0, std::abs(x[0])))
      throw std::out_of_range(std::string("the hydro database has one ") + what + " only");
    return {0, 0.0};
  }
  const double tol = 1e-9 * (x.back() - x.front());
  if (v < x.front() - tol || v > x.back() + tol)
    throw std::out_of_range(std::string(what) + " " + std::to_string(v) +
                            " lies outside the hydro database's range [" +
                            std::to_string(x.front()) + ", " + std::to_string(x.back()) + "]");
  const auto it = std::upper_bound(x.begin(), x.end(), v);
  const std::size_t i = std::clamp<std::size_t>(std::size_t(it - x.begin()), 1, x.size() - 1) - 1;
  return {i, std::clamp((v - x[i]) / (x[i + 1] - x[i]), 0.0, 1.0)};
}

template <class T> T interpolate(const std::vector<T>& table, std::pair<std::size_t, double> at) {
  if (table.size() == 1)
    return table[0];
  return (1 - at.second) * table[at.first] + at.second * table[at.first + 1];
}

} // namespace

bool HydroDatabase::find_heading(double heading, double& in_range, bool& mirrored) const {
  const double tol = 1e-9;
  for (const bool mirror : {false, true}) {
    if (mirror && !mirror_y)
      break;
    const double base = mirror ? -heading : heading;
    for (int turn = -2; turn <= 2; ++turn) {
      const double b = base + 2 * M_PI * turn;
      if (b >= headings.front() - tol && b <= headings.back() + tol) {
        in_range = std::clamp(b, headings.front(), headings.back());
        mirrored = mirror;
        return true;
      }
    }
  }
  return false;
}

Vector6c HydroDatabase::excitation_at(double w, double heading) const {
  const auto f = bracket(omega, w, "wave frequency [rad/s]");
  double beta = heading;
  bool mirrored = false;
  if (!find_heading(heading, beta, mirrored))
    throw std::out_of_range(
        "wave heading " + std::to_string(heading * 180 / M_PI) +
        " deg is not in the hydro database's headings" +
        (mirror_y ? " (nor is its mirror image)" : " (and the hull is not symmetric about y = 0)"));
  if (mirrored) {
    Vector6c x = excitation_at(w, beta);
    for (int j : {1, 3, 5})
      x[j] = -x[j];
    return x;
  }
  const auto h = bracket(headings, beta, "wave heading [rad]");
  auto at_heading = [&](std::size_t k) {
    std::vector<Vector6c> column;
    for (const auto& per_heading : excitation)
      column.push_back(per_heading[k]);
    return interpolate(column, f);
  };
  if (headings.size() == 1)
    return at_heading(0);
  return (1 - h.second) * at_heading(h.first) + h.second * at_heading(h.first + 1);
}

Matrix6 HydroDatabase::added_mass_at(double w) const {
  return interpolate(added_mass, bracket(omega, w, "frequency"));
}
Matrix6 HydroDatabase::damping_at(double w) const {
  return interpolate(damping, bracket(omega, w, "frequency"));
}

std::vector<Matrix6> impulse_response(const HydroDatabase& db, double dt, double duration) {
  const std::size_t nt = std::size_t(std::floor(duration / dt + 1e-9)) + 1;
  std::vector<Matrix6> k(nt, Matrix6::Zero());
  for (std::size_t n = 0; n < nt; ++n) {
    const double t = n * dt;
    for (std::size_t f = 0; f + 1 < db.omega.size(); ++f) {
      const double w0 = db.omega[f], w1 = db.omega[f + 1];
      k[n] += 0.5 * (w1 - w0) *
              (db.damping[f] * std::cos(w0 * t) + db.damping[f + 1] * std::cos(w1 * t));
    }
    k[n] *= 2 / M_PI;
  }
  return k;
}

Matrix6 kramers_kronig_infinite_added_mass(const HydroDatabase& db, std::size_t f) {
  if (f >= db.omega.size())
    throw std::out_of_range("kramers_kronig_infinite_added_mass: no such frequency");
  const double w = db.omega[f];
  // Segment [w0, w1] with B = a + b w': int (a + b w')/(w'^2 - w^2) dw' =
  //   [(a/(2w)) (ln|w' - w| - ln(w' + w)) + (b/2) (ln|w' - w| + ln(w' + w))] from w0 to w1.
  // The ln|w' - w| terms at w' = w carry the coefficient B(w)/(2w) from both neighbouring
  // segments with opposite signs: the principal value drops them.
  auto antiderivative = [&](double x, double a, double b) {
    const double near = std::abs(x - w) <= 1e-12 * w ? 0.0 : std::log(std::abs(x - w));
    return a / (2 * w) * (near - std::log(x + w)) + b / 2 * (near + std::log(x + w));
  };
  Matrix6 integral = Matrix6::Zero();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double sum = 0, w0 = 0, b0 = 0;
      for (std::size_t k = 0; k < db.omega.size(); ++k) {
        const double w1 = db.omega[k], b1 = db.damping[k](i, j);
        if (w1 > w0) {
          const double slope = (b1 - b0) / (w1 - w0), intercept = b0 - slope * w0;
          sum += antiderivative(w1, intercept, slope) - antiderivative(w0, intercept, slope);
        }
        w0 = w1, b0 = b1;
      }
      integral(i, j) = sum;
    }
  return db.added_mass[f] - (2 / M_PI) * integral;
}

HydroDatabase read_hydro_database(const std::string& path) {
  HydroDatabase db;
  try {
    io::H5File file = io::open_file_read(path);
    const hid_t id = file.get();
    std::vector<hsize_t> shape;
    auto scalar = [&](const std::string& name) { return io::read_dataset(id, name, shape).at(0); };
    db.density = scalar("/simulation_parameters/rho");
    db.gravity = scalar("/simulation_parameters/g");
    // BEMIO: the string "infinite" in deep water, else the depth in metres.
    if (!io::is_string_dataset(id, "/simulation_parameters/water_depth"))
      db.depth = scalar("/simulation_parameters/water_depth");
    db.omega = io::read_dataset(id, "/simulation_parameters/w", shape);
    for (double d : io::read_dataset(id, "/simulation_parameters/wave_dir", shape))
      db.headings.push_back(d * M_PI / 180);
    const std::size_t nf = db.omega.size(), nh = db.headings.size();
    const double rho = db.density, g = db.gravity;
    const std::string b = "/body1";
    auto matrix = [&](const std::string& name, double scale) {
      const auto v = io::read_dataset(id, name, shape);
      if (v.size() != 36)
        throw std::runtime_error(name + " is not 6 x 6");
      Matrix6 m;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          m(i, j) = v[i * 6 + j] * scale;
      return m;
    };
    db.added_mass_infinite = matrix(b + "/hydro_coeffs/added_mass/inf_freq", rho);
    db.restoring = matrix(b + "/hydro_coeffs/linear_restoring_stiffness", rho * g);
    db.mass_matrix = matrix(b + "/properties/mass_matrix", 1);
    const auto a = io::read_dataset(id, b + "/hydro_coeffs/added_mass/all", shape);
    const auto bd = io::read_dataset(id, b + "/hydro_coeffs/radiation_damping/all", shape);
    if (a.size() != 36 * nf || bd.size() != 36 * nf)
      throw std::runtime_error("added mass or damping has the wrong shape");
    db.added_mass.assign(nf, Matrix6::Zero());
    db.damping.assign(nf, Matrix6::Zero());
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (std::size_t f = 0; f < nf; ++f) {
          db.added_mass[f](i, j) = a[(i * 6 + j) * nf + f] * rho;
          db.damping[f](i, j) = bd[(i * 6 + j) * nf + f] * rho * db.omega[f];
        }
    // Stored for e^{+i omega t}: the conjugate is the amplitude of e^{-i omega t}.
    const auto re = io::read_dataset(id, b + "/hydro_coeffs/excitation/re", shape);
    const auto im = io::read_dataset(id, b + "/hydro_coeffs/excitation/im", shape);
    if (re.size() != 6 * nh * nf || im.size() != re.size())
      throw std::runtime_error("excitation has the wrong shape");
    db.excitation.assign(nf, std::vector<Vector6c>(nh, Vector6c::Zero()));
    for (int i = 0; i < 6; ++i)
      for (std::size_t h = 0; h < nh; ++h)
        for (std::size_t f = 0; f < nf; ++f) {
          const std::size_t at = (i * nh + h) * nf + f;
          db.excitation[f][h](i) = std::complex<double>(re[at], -im[at]) * rho * g;
        }
    db.irf_time =
        io::read_dataset(id, b + "/hydro_coeffs/radiation_damping/impulse_response_fun/t", shape);
    const auto k =
        io::read_dataset(id, b + "/hydro_coeffs/radiation_damping/impulse_response_fun/K", shape);
    const std::size_t nt = db.irf_time.size();
    if (k.size() != 36 * nt)
      throw std::runtime_error("the impulse response has the wrong shape");
    db.irf.assign(nt, Matrix6::Zero());
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (std::size_t t = 0; t < nt; ++t)
          db.irf[t](i, j) = k[(i * 6 + j) * nt + t] * rho;
    db.volume = scalar(b + "/properties/disp_vol");
    const auto cg = io::read_dataset(id, b + "/properties/cg", shape);
    const auto cb = io::read_dataset(id, b + "/properties/cb", shape);
    for (int c = 0; c < 3; ++c) {
      db.centre_of_gravity[c] = cg.at(c);
      db.centre_of_buoyancy[c] = cb.at(c);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a readable hydro database (" + e.what() + ")");
  }
  return db;
}

} // namespace shipslosh::ship
