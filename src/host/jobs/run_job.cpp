#include "host/jobs/run_job.hpp"

#include "host/hydro/hydrostatics.hpp"
#include "host/io/files.hpp"
#include "host/io/hdf5.hpp"
#include "host/io/progress.hpp"
#include "host/io/recorder.hpp"
#include "host/io/sealed_file.hpp"
#include "host/io/stop_signal.hpp"
#include "host/jobs/hydro_job.hpp"
#include "host/jobs/motion.hpp"
#include "host/jobs/run_info.hpp"
#include "host/ship/radiation_state_space.hpp"
#include "host/ship/waves.hpp"
#include "kernels/slosh/api.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace shipslosh::jobs {

namespace {

using Solver = slosh::TankBatch;
using ship::Matrix6;
using ship::Vector6;
using ship::Vector6c;
using Clock = std::chrono::steady_clock;
using cplx = std::complex<double>;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// Rigid-body mass matrix about the origin of a body of mass m, centre r and inertia I_c about r.
Matrix6 rigid_mass_matrix(double m, const Eigen::Vector3d& r, const Eigen::Matrix3d& inertia_c) {
  Matrix6 M = Matrix6::Zero();
  M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -m * skew(r);
  M.bottomLeftCorner<3, 3>() = m * skew(r);
  M.bottomRightCorner<3, 3>() = inertia_c + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return M;
}

// The gravity terms a weight m g at r adds to the restoring matrix about the origin (WAMIT form).
Matrix6 weight_restoring(double m, const Eigen::Vector3d& r, double g) {
  Matrix6 C = Matrix6::Zero();
  C(3, 3) = C(4, 4) = -m * g * r.z();
  C(3, 5) = m * g * r.x();
  C(4, 5) = m * g * r.y();
  return C;
}

// Motions of the origin -> motions of the point r of the body (small rotations): u + theta x r.
// (As skew-matrix products: Eigen's cross() of complex vectors returns the conjugate.)
template <class V>
V at_point(const V& x, const Eigen::Vector3d& r) {
  using S = typename V::Scalar;
  V out = x;
  out.template head<3>() -= skew(r).cast<S>() * x.template tail<3>();
  return out;
}

// Force and moment about the origin -> the same about r: M - r x F.
template <class V>
V moment_about(const V& f, const Eigen::Vector3d& r) {
  using S = typename V::Scalar;
  V out = f;
  out.template tail<3>() -= skew(r).cast<S>() * f.template head<3>();
  return out;
}

Eigen::Matrix3d rotation_of(const Vector6& x) {
  return (Eigen::AngleAxisd(x[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(x[4], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(x[3], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The liquid of one computed tank, frozen: mass, centre (ship frame), mass matrix about the origin.
struct FrozenLiquid {
  double mass = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Matrix6 mass_matrix = Matrix6::Zero();
  // A tank with one cell along x (or y) is rigid along that axis, but its loads carry the body
  // force at the cell centre only: the liquid's own inertia m a^2 / 12 from that extent (in pitch
  // and yaw for x, roll and yaw for y) is missing from them and is added here, rigidly.
  Matrix6 single_cell_inertia = Matrix6::Zero();
};

FrozenLiquid frozen_liquid(const config::TankSpec& t, double density) {
  FrozenLiquid f;
  const double h = t.filling * t.height;
  f.mass = density * t.length * t.breadth * h;
  f.centre = Eigen::Vector3d(t.position[0], t.position[1], t.position[2] + 0.5 * h);
  const double a = t.length, b = t.breadth;
  const Eigen::Matrix3d ic =
      f.mass / 12 * Eigen::Vector3d(b * b + h * h, a * a + h * h, a * a + b * b).asDiagonal();
  f.mass_matrix = rigid_mass_matrix(f.mass, f.centre, ic);
  if (t.cells[0] == 1) {
    f.single_cell_inertia(4, 4) += f.mass * a * a / 12;
    f.single_cell_inertia(5, 5) += f.mass * a * a / 12;
  }
  if (t.cells[1] == 1) {
    f.single_cell_inertia(3, 3) += f.mass * b * b / 12;
    f.single_cell_inertia(5, 5) += f.mass * b * b / 12;
  }
  return f;
}

// Least-squares amplitude of x(t) ~ c0 + c1 (t - t_ref) + Re[z e^{-i w t}] (z = c2 + i c3),
// accumulated sample by sample. The mean and trend take up the drift of the unrestrained motions
// (surge, sway, yaw keep the velocity the ramp gave them), which would otherwise leak into z.
struct HarmonicFit {
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  // (normal, rhs, t_ref) as a flat list, for checkpoints.
  void save(std::vector<double>& out) const {
    out.insert(out.end(), normal.data(), normal.data() + 16);
    out.insert(out.end(), rhs.data(), rhs.data() + 24);
    out.push_back(t_ref);
  }
  void load(const std::vector<double>& in, std::size_t& at) {
    if (at + 41 > in.size()) throw std::runtime_error("checkpoint: a fit record is too short");
    for (int k = 0; k < 16; ++k) normal.data()[k] = in[at++];
    for (int k = 0; k < 24; ++k) rhs.data()[k] = in[at++];
    t_ref = in[at++];
  }
  Eigen::Matrix<double, 4, 6> rhs = Eigen::Matrix<double, 4, 6>::Zero();
  double t_ref = -1;
  void add(double t, double w, const Vector6& x) {
    if (t_ref < 0) t_ref = t;
    const Eigen::Vector4d basis(1, t - t_ref, std::cos(w * t), std::sin(w * t));
    normal += basis * basis.transpose();
    rhs += basis * x.transpose();
  }
  long samples() const { return std::lround(normal(0, 0)); }
  Vector6c amplitude() const {
    const Eigen::Matrix<double, 4, 6> c = normal.ldlt().solve(rhs);
    Vector6c z;
    for (int i = 0; i < 6; ++i) z[i] = cplx(c(2, i), c(3, i));
    return z;
  }
};

// One ship of the batch: its model, its state, its waves and what is recorded of it.
struct ShipRun {
  std::string name, prefix;           // prefix: "" or "/runs/<name>"
  config::TankMode mode = config::TankMode::coupled;
  double omega = 0;
  std::unique_ptr<ship::CumminsIntegrator> integrator;
  std::vector<double> excitation_omega;  // per wave component
  std::vector<Vector6c> excitation_coefficient;  // a e^{i eps} X(omega, beta)
  ship::WaveField waves;
  Vector6 tank_remainder = Vector6::Zero();  // the explicit tank loads of the last step (about O)
  Vector6 tank_dynamic = Vector6::Zero();    // the tanks' dynamic loads (about O, earth axes)
  Vector6 excitation_now = Vector6::Zero();
  HarmonicFit fit_motion, fit_tank, fit_excitation;
  // The motion fitted over the steady_periods before the last ones: how far the response still
  // moves between the two windows says whether the amplitudes have settled.
  HarmonicFit fit_motion_before;
  // statistics of the motions of G
  Vector6 sum = Vector6::Zero(), sum2 = Vector6::Zero(), peak = Vector6::Zero();
  long count = 0;
  // output series
  int s_motion = -1, s_velocity = -1, s_acceleration = -1, s_exc = -1, s_rad = -1, s_slosh = -1, s_wave = -1, s_wave_points = -1;
};

// The motion of a run over the coming step, as its tanks see it. First pass: constant
// acceleration from the step's start. The tanks' remainder load is then exchanged one step late;
// an error in it is passed on with gain |M_liquid - M_frozen| / (M + A_inf) < 1, so the exchange
// is stable for any cargo mass. (A linearly extrapolated acceleration multiplies that gain by up
// to 3 for a step-to-step oscillation, and diverged with cargo 3.2 times the dry mass.) A
// coupling iteration takes the step again with the acceleration varying linearly to the trial
// value at the step's end: the exchange becomes implicit (second order) and stays stable, since
// the same gain below one makes the iteration contract.
struct StepPrediction {
  Vector6 x, v, a, jerk;
  double t0 = 0;
  MotionSample at(double t) const {
    const double s = t - t0;
    MotionSample m;
    for (int i = 0; i < 6; ++i) {
      m.position[i] = x[i] + v[i] * s + 0.5 * a[i] * s * s + jerk[i] * s * s * s / 6;
      m.velocity[i] = v[i] + a[i] * s + 0.5 * jerk[i] * s * s;
      m.acceleration[i] = a[i] + jerk[i] * s;
    }
    return m;
  }
};

Vector6 to_vector(const std::array<double, 6>& a) {
  Vector6 v;
  for (int i = 0; i < 6; ++i) v[i] = a[i];
  return v;
}

// A group of same-sized tanks (of any runs) in one batched solver.
struct TankGroup {
  std::vector<int> run, tank;             // per batch entry
  std::unique_ptr<Solver> solver;
  std::vector<slosh::TankLoads> rest;     // loads of the liquid at rest (ship frame = earth)
  std::vector<std::array<int, 2>> series; // force, moment series per entry
};

// A checkpoint: named lists of numbers and the case it belongs to, written whole and sealed
// (io::write_sealed_file), so a kill or a failed write during it leaves the previous one.
using Named = std::map<std::string, std::vector<double>>;

void write_checkpoint(const std::string& path, const std::string& case_yaml, const Named& data) {
  io::write_sealed_file(path, [&](hid_t file) {
    io::H5Group root = io::require_group(file, "/");
    io::write_string_attribute(root.get(), "case", case_yaml);
    std::string records;
    for (const auto& entry : data) records += entry.first + "\n";
    io::write_string_attribute(root.get(), "records", records);
    for (const auto& [name, v] : data) {
      const double none = 0;
      io::write_dataset(file, "/" + name, {hsize_t(v.size())}, v.empty() ? &none : v.data(), "-");
      io::H5Dataset ds(H5Dopen2(file, ("/" + name).c_str(), H5P_DEFAULT), "open " + name);
      io::write_real_attribute(ds.get(), "count", double(v.size()));
    }
  });
}

Named read_checkpoint(const std::string& path, std::string& case_yaml) {
  Named data;
  io::H5File f = io::open_file_read(path);
  io::H5Group root = io::require_group(f.get(), "/");
  case_yaml = io::read_string_attribute(root.get(), "case");
  std::vector<std::string> names;
  {
    std::istringstream list(io::read_string_attribute(root.get(), "records"));
    for (std::string name; std::getline(list, name);)
      if (!name.empty()) names.push_back(name);
  }
  for (const auto& name : names) {
    std::vector<hsize_t> shape;
    auto v = io::read_dataset(f.get(), "/" + name, shape);
    io::H5Dataset ds(H5Dopen2(f.get(), ("/" + name).c_str(), H5P_DEFAULT), "open " + name);
    v.resize(std::size_t(std::lround(io::read_real_attribute(ds.get(), "count"))));
    data[name] = std::move(v);
  }
  return data;
}

template <int N>
void put(std::vector<double>& out, const Eigen::Matrix<double, N, 1>& v) {
  out.insert(out.end(), v.data(), v.data() + N);
}
template <int N>
Eigen::Matrix<double, N, 1> take(const std::vector<double>& in, std::size_t& at) {
  if (at + N > in.size()) throw std::runtime_error("checkpoint: a record is too short");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = in[at++];
  return v;
}

long nsteps_total(const config::RunCase& c) { return c.steps; }

}  // namespace

// Ogilvie: A(w) = A_inf - (1/w) int_0^inf K(t) sin(w t) dt. The impulse response is built from
// B(w) over the database's frequencies only; the missing high-frequency tail changes the integral
// by an amount nearly independent of w well below the last frequency, i.e. it acts as a shift of
// A_inf. The time-domain model therefore takes A_inf from the relation itself, averaged over the
// lower three quarters of the range: then its added mass matches A(w) where the response is
// computed (measured on the anti-roll-tank hull: roll A_inf 2.94e9 from the panels, 3.10e9 from
// the relation; the panel value left the roll RAO 2-4 % low, docs/validation.md).
Matrix6 time_domain_infinite_added_mass(const ship::HydroDatabase& db, const std::vector<Matrix6>& kernel, double dt) {
  Matrix6 sum = Matrix6::Zero();
  int count = 0;
  const double upper = db.omega.front() + 0.75 * (db.omega.back() - db.omega.front());
  for (std::size_t f = 0; f < db.omega.size(); ++f) {
    const double w = db.omega[f];
    if (w > upper && count > 0) break;
    Matrix6 integral = Matrix6::Zero();
    for (std::size_t k = 0; k + 1 < kernel.size(); ++k)
      integral += 0.5 * dt * (kernel[k] * std::sin(w * k * dt) + kernel[k + 1] * std::sin(w * (k + 1) * dt));
    sum += db.added_mass[f] + integral / w;
    ++count;
  }
  if (kernel.size() < 2 || count == 0) return db.added_mass_infinite;
  return sum / count;
}

FeltHydrodynamics time_domain_hydrodynamics(const Matrix6& added_mass_infinite, const std::vector<Matrix6>& kernel,
                                            double dt, double omega) {
  Matrix6 sine = Matrix6::Zero(), cosine = Matrix6::Zero();
  for (std::size_t k = 0; k + 1 < kernel.size(); ++k) {
    const double t0 = k * dt, t1 = (k + 1) * dt;
    sine += 0.5 * dt * (kernel[k] * std::sin(omega * t0) + kernel[k + 1] * std::sin(omega * t1));
    cosine += 0.5 * dt * (kernel[k] * std::cos(omega * t0) + kernel[k + 1] * std::cos(omega * t1));
  }
  return {added_mass_infinite - sine / omega, cosine};
}

CoupledRunSummary run_coupled_job(const config::RunCase& c, const JobOptions& options) {
  const auto job_start = Clock::now();
  CoupledRunSummary summary;
  summary.result_file = options.out_dir + "/results.h5";
  const std::string checkpoint_path = options.out_dir + "/checkpoint.h5";
  Named resume_from;
  // A record of the checkpoint, or a clear refusal when it lacks one (another version wrote it).
  auto checkpoint_record = [&](const std::string& name) -> const std::vector<double>& {
    const auto it = resume_from.find(name);
    if (it == resume_from.end())
      throw config::InputError(checkpoint_path, "",
                               "cannot resume: it has no record '" + name +
                                   "' (written by another version of shipslosh); run again without --resume");
    return it->second;
  };
  if (options.resume) {
    // Everything about resuming is checked before any file is touched.
    require_checkpoint(checkpoint_path, summary.result_file);
    std::string yaml;
    resume_from = read_checkpoint(checkpoint_path, yaml);
    require_resumable(checkpoint_path, summary.result_file, yaml, c.yaml);
  }
  std::filesystem::create_directories(options.out_dir);
  io::write_text_file(options.out_dir + "/case.effective.yaml", c.yaml + "\n");

  // The hull's database: computed once, cached beside the results (keyed by mesh and frequencies).
  const auto hydro_start = Clock::now();
  const HydroRunSummary hydro_run = run_hydro_job(
      c.ship.hydro, options.hydro_dir.empty() ? options.out_dir + "/hydro" : options.hydro_dir, options.progress);
  const ship::HydroDatabase db = [&] {
    ship::HydroDatabase d = ship::read_hydro_database(hydro_run.result_file);
    d.mirror_y = config::hull_mirror_symmetric(c.ship.hydro);
    return d;
  }();
  summary.hydro_seconds = seconds_since(hydro_start);
  if (options.progress)
    std::fprintf(stderr, "hydro database %s (%s)\n", hydro_run.result_file.c_str(),
                 hydro_run.cached ? "cached" : "computed");
  const double g = db.gravity;
  const Eigen::Vector3d cog(db.centre_of_gravity[0], db.centre_of_gravity[1], db.centre_of_gravity[2]);

  // Mass bookkeeping (docs/coupling.md): the hydro case's mass properties are the loaded ship's,
  // its liquid frozen; the computed tanks' liquid leaves the ship's rigid mass and restoring and
  // comes back through the tank loads. The frozen liquid inertia stays on the ship's side of the
  // equation (implicit) and only the remainder of the tank loads is exchanged explicitly.
  const Matrix6 loaded_mass = db.mass_matrix, loaded_restoring = db.restoring;
  std::vector<FrozenLiquid> liquid;
  Matrix6 liquid_weight_restoring = Matrix6::Zero();
  for (const auto& t : c.tanks) {
    liquid.push_back(frozen_liquid(t, c.liquid.density));
    liquid_weight_restoring += weight_restoring(liquid.back().mass, liquid.back().centre, g);
  }
  // Degrees of freedom held at zero: their rows and columns leave the equations.
  auto restrict_dofs = [&](Matrix6& m, double diagonal) {
    for (int i = 0; i < 6; ++i)
      if (!c.ship.free_dofs[i]) {
        m.row(i).setZero();
        m.col(i).setZero();
        m(i, i) = diagonal;
      }
  };
  // The radiation memory at the coupling step, over the hydro case's impulse-response duration,
  // or the state space fitted to it. A_inf comes from Ogilvie's relation applied to the memory the
  // ship will actually feel: the state space carries a tail past the truncation (its poles decay
  // on), and an A_inf from the truncated kernel would not match it (measured: 0.4 % on heave at
  // 2/3 of the database's highest frequency).
  std::vector<Matrix6> kernel = ship::impulse_response(db, c.dt, db.irf_time.back());
  for (auto& k : kernel) restrict_dofs(k, 0.0);
  std::shared_ptr<const ship::RadiationStateSpace> state_space;
  std::vector<Matrix6> felt_kernel;
  if (c.ship.state_space_radiation) {
    auto fit = std::make_shared<ship::RadiationStateSpace>(
        ship::fit_radiation_state_space(kernel, c.dt, {c.ship.state_space_tolerance, c.ship.state_space_order}));
    summary.radiation_order = fit->total_order();
    summary.radiation_fit_error = fit->worst_error();
    felt_kernel = ship::realised_kernel(*fit, kernel.front(), fit->decay_length(kernel.size()));
    state_space = std::move(fit);
  }
  const Matrix6 added_mass_infinite = time_domain_infinite_added_mass(db, state_space ? felt_kernel : kernel, c.dt);
  const Matrix6 inertia = loaded_mass + added_mass_infinite;

  // Linear roll damping, a fraction of critical at the frozen ship's roll natural frequency.
  double wn = db.omega[db.omega.size() / 2];
  if (loaded_restoring(3, 3) <= 0) throw std::runtime_error("the loaded ship has no positive roll restoring (GM <= 0)");
  for (int it = 0; it < 50; ++it) {
    const double wc = std::clamp(wn, db.omega.front(), db.omega.back());
    wn = std::sqrt(loaded_restoring(3, 3) / (loaded_mass(3, 3) + db.added_mass_at(wc)(3, 3)));
  }
  const double wn_clamped = std::clamp(wn, db.omega.front(), db.omega.back());
  const double b44 = 2 * c.ship.roll_damping *
                     std::sqrt(loaded_restoring(3, 3) * (loaded_mass(3, 3) + db.added_mass_at(wn_clamped)(3, 3)));
  summary.roll_natural_frequency = wn;
  summary.roll_damping_coefficient = b44;
  Matrix6 viscous = Matrix6::Zero();
  viscous(3, 3) = b44;
  // Station keeping (docs/coupling.md): a spring and damper on each horizontal mode, sized by the
  // loaded ship's inertia in that mode at the spring's own frequency, as the time-domain model
  // feels it (the database's A(w) is 1.4-1.7 % off the period at 60 s with a 60 s memory), so its
  // natural period is the one asked for.
  Matrix6 station_keeping = Matrix6::Zero();
  if (c.ship.station_keeping_period > 0) {
    const double wm = 2 * M_PI / c.ship.station_keeping_period;
    const Matrix6 low_frequency_inertia =
        loaded_mass + time_domain_hydrodynamics(added_mass_infinite, state_space ? felt_kernel : kernel, c.dt, wm).added_mass;
    for (int i : {0, 1, 5}) {
      station_keeping(i, i) = low_frequency_inertia(i, i) * wm * wm;
      viscous(i, i) += 2 * c.ship.station_keeping_damping * wm * low_frequency_inertia(i, i);
    }
  }

  ship::CumminsModel base_model;
  base_model.inertia = inertia;
  base_model.damping = viscous;
  base_model.dt = c.dt;
  base_model.kernel = kernel;
  base_model.state_space = state_space;
  restrict_dofs(base_model.inertia, 1.0);
  restrict_dofs(base_model.damping, 0.0);
  auto free_only = [&](Vector6 f) {
    for (int i = 0; i < 6; ++i)
      if (!c.ship.free_dofs[i]) f[i] = 0;
    return f;
  };

  // The runs: one per mode and wave frequency.
  std::vector<double> omegas = c.waves.type == "regular" ? c.waves.frequencies : std::vector<double>{0.0};
  std::vector<ShipRun> runs;
  for (const auto mode : c.modes)
    for (std::size_t f = 0; f < omegas.size(); ++f) {
      ShipRun r;
      r.mode = mode;
      r.omega = omegas[f];
      const bool single = c.modes.size() == 1 && omegas.size() == 1;
      r.name = single ? "" : std::string(config::mode_name(mode)) + "_" + std::to_string(f);
      r.prefix = single ? "" : "/runs/" + r.name;
      if (c.waves.type == "regular") {
        r.waves = ship::WaveField::regular(c.waves.amplitude, r.omega, c.waves.heading, g);
      } else if (c.waves.type != "none") {  // jonswap, pierson_moskowitz, ittc
        ship::JonswapSpec js;
        js.hs = c.waves.hs;
        js.tp = c.waves.tp;
        js.gamma = c.waves.gamma;
        js.heading = c.waves.heading;
        js.components = c.waves.components;
        js.seed = std::uint64_t(c.waves.seed);
        js.spreading_exponent = c.waves.spreading_exponent;
        js.directions = c.waves.directions;
        const double wp = 2 * M_PI / js.tp;
        js.omega_min_factor = c.waves.omega_min / wp;
        js.omega_max_factor = c.waves.omega_max / wp;
        r.waves = ship::WaveField::jonswap(js, g);
      }
      r.waves.set_depth(db.depth);
      for (const auto& comp : r.waves.components()) {
        r.excitation_omega.push_back(comp.omega);
        r.excitation_coefficient.push_back(comp.amplitude * std::exp(cplx(0, comp.phase)) *
                                           db.excitation_at(comp.omega, comp.heading));
      }
      runs.push_back(std::move(r));
    }
  const int nruns = int(runs.size());

  auto ramp = [&](double t) {
    const double T = c.waves.ramp_time;
    return (T > 0 && t < T) ? 0.5 * (1 - std::cos(M_PI * t / T)) : 1.0;
  };
  auto excitation = [&](const ShipRun& r, double t) {
    Vector6 f = ramp(t) * to_vector(c.ship.external_force);
    Vector6c sum = Vector6c::Zero();
    for (std::size_t k = 0; k < r.excitation_omega.size(); ++k)
      sum += r.excitation_coefficient[k] * std::exp(cplx(0, -r.excitation_omega[k] * t));
    return Vector6(f + ramp(t) * sum.real());
  };

  // Tank groups: every computed tank of every coupled run, batched by size and grid.
  std::vector<TankGroup> groups;
  {
    std::map<std::string, int> by_shape;
    for (int r = 0; r < nruns; ++r) {
      if (runs[r].mode != config::TankMode::coupled) continue;
      for (std::size_t t = 0; t < c.tanks.size(); ++t) {
        const auto& s = c.tanks[t];
        std::ostringstream key;
        key.precision(17);
        key << s.cells[0] << "x" << s.cells[1] << "x" << s.cells[2] << ":" << s.length << "," << s.breadth << "," << s.height;
        auto [it, added] = by_shape.emplace(key.str(), int(groups.size()));
        if (added) groups.emplace_back();
        groups[it->second].run.push_back(r);
        groups[it->second].tank.push_back(int(t));
      }
    }
  }
  slosh::PressureSolverSettings pressure;
  pressure.tolerance = c.tank_solver.pressure_tolerance;
  pressure.max_iterations = c.tank_solver.pressure_max_iterations;
  pressure.preconditioner = c.tank_solver.pressure_preconditioner == "jacobi" ? slosh::Preconditioner::jacobi
                                                                             : slosh::Preconditioner::multigrid;
  slosh::TimeStepSettings stepping;
  stepping.cfl = c.tank_solver.cfl;
  stepping.gravity_cfl = c.tank_solver.gravity_cfl;
  stepping.max_dt = c.tank_solver.max_dt;
  stepping.min_dt = c.tank_solver.min_dt;
  stepping.advection =
      c.tank_solver.momentum_advection == "upwind" ? slosh::Advection::upwind : slosh::Advection::tvd;
  const std::array<double, 3> origin{0, 0, 0};
  for (auto& grp : groups) {
    const auto& s = c.tanks[grp.tank.front()];
    slosh::GridShape shape;
    shape.nb = int(grp.run.size());
    shape.nx = s.cells[0];
    shape.ny = s.cells[1];
    shape.nz = s.cells[2];
    shape.lx = s.length;
    shape.ly = s.breadth;
    shape.lz = s.height;
    grp.solver = std::make_unique<Solver>(shape, slosh::FluidParameters{c.liquid.density, c.liquid.viscosity},
                                          pressure, stepping);
    std::vector<double> level;
    std::vector<slosh::TankKinematics> kin;
    std::vector<slosh::FacePatch> patches;
    for (int b = 0; b < shape.nb; ++b) {
      const auto& t = c.tanks[grp.tank[b]];
      level.push_back(t.filling * t.height);
      kin.push_back(tank_kinematics(MotionSample{}, origin, t.position, g));
      for (const auto& p : member_patches(t, b)) patches.push_back(p);
    }
    grp.solver->fill(level, kin);
    grp.solver->set_face_patches(patches);
    grp.rest = grp.solver->loads();
  }

  // Each run's initial state; its tanks' liquid starts at rest in the ship frame.
  for (auto& r : runs) {
    ship::CumminsModel model = base_model;
    model.stiffness = station_keeping + (r.mode == config::TankMode::coupled
                                             ? Matrix6(loaded_restoring - liquid_weight_restoring)
                                             : loaded_restoring);
    restrict_dofs(model.stiffness, 0.0);
    const Vector6 x0 = to_vector(c.ship.initial_motion);
    Vector6 f0 = excitation(r, 0);
    if (r.mode == config::TankMode::coupled) f0 -= liquid_weight_restoring * x0;  // the tanks' static share
    r.integrator = std::make_unique<ship::CumminsIntegrator>(model, x0, Vector6::Zero(), free_only(f0));
  }

  // Output.
  const long resume_rows = options.resume ? std::lround(checkpoint_record("job").at(1)) : 0;
  std::unique_ptr<io::ResultFile> result_file = options.resume ? io::ResultFile::resume(summary.result_file, resume_rows)
                                                               : std::make_unique<io::ResultFile>(summary.result_file);
  io::ResultFile& file = *result_file;
  if (!options.resume) {
    write_run_attributes(file.id(), "run", c.yaml, c.source);
    io::H5Group root = io::require_group(file.id(), "/");
    io::write_string_attribute(root.get(), "hydro_database", hydro_run.result_file);
    io::write_real_attribute(root.get(), "roll_natural_frequency", wn);
    io::write_real_attribute(root.get(), "radiation_state_space_order", summary.radiation_order);
    double lo = 1e300, hi = -1e300;
    for (const auto& v : c.ship.hydro.mesh.vertices) lo = std::min(lo, v[0]), hi = std::max(hi, v[0]);
    io::write_real_attribute(root.get(), "ship_length", hi - lo);
    io::write_real_attribute(root.get(), "gravity", g);
    io::write_real_attribute(root.get(), "wave_amplitude", c.waves.amplitude);
    io::write_real_attribute(root.get(), "roll_damping_coefficient", b44);
    io::write_dataset(file.id(), "/ship/added_mass_infinite", {6, 6}, added_mass_infinite.data(), "kg, kg m, kg m^2",
                      "A_inf of the time-domain model (from Ogilvie's relation; symmetric, so either order)");
    io::write_dataset(file.id(), "/ship/added_mass_infinite_panel", {6, 6}, db.added_mass_infinite.data(),
                      "kg, kg m, kg m^2", "A_inf of the panel method");
    io::write_string_attribute(root.get(), "motion_reference",
                               "motions of the centre of gravity G (translations, earth axes) and rotations");
  }
  const int s_time = file.add_series("/time", 1, "s");
  for (auto& r : runs) {
    r.s_motion = file.add_series(r.prefix + "/ship/motion", 6, "m, m, m, rad, rad, rad");
    r.s_velocity = file.add_series(r.prefix + "/ship/velocity", 6, "m/s, rad/s");
    r.s_acceleration = file.add_series(r.prefix + "/ship/acceleration", 6, "m/s^2, rad/s^2");
    r.s_exc = file.add_series(r.prefix + "/ship/force/excitation", 6, "N, N m (about G)");
    r.s_rad = file.add_series(r.prefix + "/ship/force/radiation", 6, "N, N m (about G)");
    r.s_slosh = file.add_series(r.prefix + "/ship/force/slosh", 6, "N, N m (about G)");
    r.s_wave = file.add_series(r.prefix + "/waves/elevation", 1, "m");
    if (!c.wave_points.empty())
      r.s_wave_points = file.add_series(r.prefix + "/waves/elevation_at_points", int(c.wave_points.size()), "m");
    if (options.resume) continue;
    io::H5Group group = io::require_group(file.id(), r.prefix.empty() ? "/" : r.prefix);
    io::write_string_attribute(group.get(), "mode", config::mode_name(r.mode));
    io::write_real_attribute(group.get(), "wave_frequency", r.omega);
  }
  for (auto& grp : groups)
    for (std::size_t b = 0; b < grp.run.size(); ++b) {
      const std::string base = runs[grp.run[b]].prefix + "/tanks/" + c.tanks[grp.tank[b]].name;
      grp.series.push_back({file.add_series(base + "/force", 3, "N (ship axes, dynamic part)"),
                            file.add_series(base + "/moment", 3, "N m (ship axes, about G, dynamic part)")});
      if (options.resume) continue;
      const auto& t = c.tanks[grp.tank[b]];
      io::H5Group group = io::require_group(file.id(), base);
      const std::pair<const char*, double> attributes[] = {
          {"x", t.position[0]}, {"y", t.position[1]}, {"z", t.position[2]}, {"length", t.length},
          {"breadth", t.breadth}, {"height", t.height}, {"still_level", t.filling * t.height}};
      for (const auto& [name, value] : attributes) io::write_real_attribute(group.get(), name, value);
    }

  const long nsteps = nsteps_total(c);
  const long sample_every = std::max(1L, std::lround(c.interval / c.dt));
  const double period = c.waves.type == "regular" ? 2 * M_PI / omegas.front() : 0;
  const double fit_window = c.steady_periods * period;  // the amplitudes' fit: the run's last part
  int snapshot_index = 0;
  double next_snapshot = 0;
  auto record = [&](double t) {
    const auto io_start = Clock::now();
    io::count_sample_for_tests();
    file.append(s_time, t);
    for (auto& r : runs) {
      const Vector6 xg = at_point(r.integrator->position(), cog), vg = at_point(r.integrator->velocity(), cog),
                   ag = at_point(r.integrator->acceleration(), cog);
      file.append(r.s_motion, xg.data());
      file.append(r.s_velocity, vg.data());
      file.append(r.s_acceleration, ag.data());
      const Vector6 exc = moment_about(r.excitation_now, cog), rad = moment_about(r.integrator->radiation_force(), cog),
                   slosh = moment_about(r.tank_dynamic, cog);
      file.append(r.s_exc, exc.data());
      file.append(r.s_rad, rad.data());
      file.append(r.s_slosh, slosh.data());
      file.append(r.s_wave, r.waves.components().empty() ? 0.0 : ramp(t) * r.waves.elevation(t));
      if (r.s_wave_points >= 0) {
        std::vector<double> eta;
        for (const auto& p : c.wave_points)
          eta.push_back(r.waves.components().empty() ? 0.0 : ramp(t) * r.waves.elevation(t, p[0], p[1]));
        file.append(r.s_wave_points, eta.data());
      }
    }
    for (auto& grp : groups) {
      const auto loads = t > 0 ? grp.solver->loads() : grp.rest;
      for (std::size_t b = 0; b < grp.run.size(); ++b) {
        double f[3], m[3];
        const Eigen::Vector3d r_g = cog;  // moment about G in ship axes: M_O - r_G x F
        Eigen::Vector3d F(loads[b].force[0] - grp.rest[b].force[0], loads[b].force[1] - grp.rest[b].force[1],
                          loads[b].force[2] - grp.rest[b].force[2]);
        Eigen::Vector3d M(loads[b].moment[0] - grp.rest[b].moment[0], loads[b].moment[1] - grp.rest[b].moment[1],
                          loads[b].moment[2] - grp.rest[b].moment[2]);
        M -= r_g.cross(F);
        for (int k = 0; k < 3; ++k) {
          f[k] = F[k];
          m[k] = M[k];
        }
        file.append(grp.series[b][0], f);
        file.append(grp.series[b][1], m);
      }
    }
    file.end_row();
    if (c.snapshot_interval > 0 && t >= next_snapshot - 1e-9 * c.dt) {
      for (auto& grp : groups)
        for (std::size_t b = 0; b < grp.run.size(); ++b)
          write_snapshot(file, *grp.solver, int(b), runs[grp.run[b]].prefix + "/tanks/" + c.tanks[grp.tank[b]].name,
                         snapshot_index, t);
      ++snapshot_index;
      next_snapshot += c.snapshot_interval;
    }
    summary.io_seconds += seconds_since(io_start);
  };
  for (auto& r : runs) r.excitation_now = excitation(r, 0);

  // A checkpoint holds the ships' integrators, fits and statistics, every tank's state and where
  // the loop stands; the result file's rows up to it are kept on resuming.
  auto save_checkpoint = [&](long next_step) {
    file.flush();
    Named data;
    data["job"] = {double(next_step), double(file.rows_on_disk()), double(snapshot_index), next_snapshot,
                   double(summary.tank_substeps)};
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const ShipRun& r = runs[k];
      const auto st = r.integrator->state();
      std::vector<double> v;
      put(v, st.x), put(v, st.v), put(v, st.a), put(v, st.memory);
      v.push_back(double(st.steps));
      v.push_back(st.t);
      put(v, r.tank_remainder), put(v, r.tank_dynamic), put(v, r.excitation_now);
      put(v, r.sum), put(v, r.sum2), put(v, r.peak);
      v.push_back(double(r.count));
      r.fit_motion.save(v), r.fit_tank.save(v), r.fit_excitation.save(v);
      r.fit_motion_before.save(v);
      data["run" + std::to_string(k)] = v;
      std::vector<double> h;
      for (const auto& x : st.history) put(h, x);
      data["history" + std::to_string(k)] = h;
      data["radiation" + std::to_string(k)] = st.radiation_states;
    }
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const slosh::SloshState st = groups[k].solver->save_state();
      const std::string g = "group" + std::to_string(k) + "_";
      data[g + "u"] = st.u, data[g + "v"] = st.v, data[g + "w"] = st.w;
      data[g + "fraction"] = st.fraction, data[g + "pressure"] = st.pressure;
      data[g + "pressure_prev"] = st.pressure_prev, data[g + "pressure_prev2"] = st.pressure_prev2;
      data[g + "kinematics"] = st.kinematics, data[g + "load_step"] = st.load_step, data[g + "load_prev"] = st.load_prev;
      data[g + "preconditioner"] = st.preconditioner;
      data[g + "scalars"] = {st.dt_step, st.dt_prev, st.time, double(st.total_steps), double(st.total_iterations),
                             double(st.sweep_parity), st.dt_prev2};
    }
    write_checkpoint(checkpoint_path, c.yaml, data);
  };
  long first_step = 0;
  if (options.resume) {
    const auto& job = checkpoint_record("job");
    first_step = std::lround(job.at(0));
    snapshot_index = int(std::lround(job.at(2)));
    next_snapshot = job.at(3);
    summary.tank_substeps = std::lround(job.at(4));
    for (std::size_t k = 0; k < runs.size(); ++k) {
      ShipRun& r = runs[k];
      const auto& v = checkpoint_record("run" + std::to_string(k));
      std::size_t at = 0;
      ship::CumminsIntegrator::State st;
      st.x = take<6>(v, at), st.v = take<6>(v, at), st.a = take<6>(v, at), st.memory = take<6>(v, at);
      st.steps = std::size_t(std::lround(v.at(at++)));
      st.t = v.at(at++);
      r.tank_remainder = take<6>(v, at), r.tank_dynamic = take<6>(v, at), r.excitation_now = take<6>(v, at);
      r.sum = take<6>(v, at), r.sum2 = take<6>(v, at), r.peak = take<6>(v, at);
      r.count = std::lround(v.at(at++));
      r.fit_motion.load(v, at), r.fit_tank.load(v, at), r.fit_excitation.load(v, at);
      r.fit_motion_before.load(v, at);
      const auto& h = checkpoint_record("history" + std::to_string(k));
      for (std::size_t n = 0; n < h.size();) st.history.push_back(take<6>(h, n));
      // Empty for the memory by convolution.
      st.radiation_states = checkpoint_record("radiation" + std::to_string(k));
      r.integrator->restore(st);
    }
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const std::string g = "group" + std::to_string(k) + "_";
      slosh::SloshState st;
      st.u = checkpoint_record(g + "u"), st.v = checkpoint_record(g + "v"), st.w = checkpoint_record(g + "w");
      st.fraction = checkpoint_record(g + "fraction"), st.pressure = checkpoint_record(g + "pressure");
      st.pressure_prev = checkpoint_record(g + "pressure_prev");
      st.pressure_prev2 = checkpoint_record(g + "pressure_prev2");
      st.kinematics = checkpoint_record(g + "kinematics");
      st.load_step = checkpoint_record(g + "load_step"), st.load_prev = checkpoint_record(g + "load_prev");
      const auto& sc = checkpoint_record(g + "scalars");
      st.dt_step = sc.at(0), st.dt_prev = sc.at(1), st.time = sc.at(2);
      st.total_steps = std::lround(sc.at(3)), st.total_iterations = std::lround(sc.at(4));
      st.sweep_parity = int(std::lround(sc.at(5)));
      st.dt_prev2 = sc.at(6);
      st.preconditioner = checkpoint_record(g + "preconditioner");
      groups[k].solver->restore_state(st);
    }
    // Snapshots written after the checkpoint are computed again.
    for (auto& grp : groups)
      for (std::size_t b = 0; b < grp.run.size(); ++b)
        for (int k = snapshot_index;; ++k) {
          const std::string path =
              runs[grp.run[b]].prefix + "/tanks/" + c.tanks[grp.tank[b]].name + "/snapshots/" + std::to_string(k);
          if (!io::exists(file.id(), path)) break;
          io::check(H5Ldelete(file.id(), path.c_str(), H5P_DEFAULT), "delete " + path);
        }
    if (options.progress)
      std::fprintf(stderr, "resuming at t = %g s (step %ld of %ld)\n", first_step * c.dt, first_step, nsteps_total(c));
  } else {
    record(0);
  }
  // Test hook: SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES=n ends the process abruptly after sample n, as a
  // kill would (no flush, no cleanup), so the resume path can be tested deterministically.
  const char* crash_env = std::getenv("SHIPSLOSH_TEST_CRASH_AFTER_SAMPLES");
  const long crash_after = crash_env ? std::atol(crash_env) : -1;
  auto last_checkpoint = Clock::now();

  io::Progress bar(nruns > 1 ? "run (" + std::to_string(nruns) + " ships)" : "run", c.end_time);
  std::vector<StepPrediction> prediction(runs.size());
  // Every tank group over one coupling step, then each run's tank loads: the dynamic part and
  // the remainder exchanged with the ship (the dynamic part plus the frozen inertia's share).
  auto advance_tanks = [&](double t0, double t1) {
      // Tanks: each advances under its run's predicted motion.
      for (auto& grp : groups) {
        auto kinematics_at = [&](double t, std::vector<slosh::TankKinematics>& out) {
          out.resize(grp.run.size());
          for (std::size_t b = 0; b < grp.run.size(); ++b)
            out[b] = tank_kinematics(prediction[grp.run[b]].at(t), origin, c.tanks[grp.tank[b]].position, g);
        };
        grp.solver->advance(t0, c.dt, kinematics_at);
        summary.tank_substeps += grp.solver->last_substeps();
      }
      for (auto& r : runs) {
        r.tank_remainder.setZero();
        r.tank_dynamic.setZero();
      }
      for (auto& grp : groups) {
        // The last sub-step's loads with the kinematics they were computed for (its start), not
        // extrapolated to the step's end: the sloshing core's extrapolation (second order for a
        // tank under prescribed motion) puts the rigid-body part half a sub-step ahead, and fed back
        // through the ship that lead is a derivative feedback that diverges once the liquid is about
        // a third of the ship's mass (measured: surge of a beam-sea ship with 3.2 x its dry mass).
        const auto loads = grp.solver->substep_loads();
        const double t_loads = t1 - grp.solver->last_step().dt;
        for (std::size_t b = 0; b < grp.run.size(); ++b) {
          ShipRun& r = runs[grp.run[b]];
          const MotionSample m = prediction[grp.run[b]].at(t_loads);
          Vector6 xp, ap;
          for (int i = 0; i < 6; ++i) {
            xp[i] = m.position[i];
            ap[i] = m.acceleration[i];
          }
          const Eigen::Matrix3d R = rotation_of(xp);
          const auto& L = loads[b];
          const auto& L0 = grp.rest[b];
          const Eigen::Vector3d F = R * Eigen::Vector3d(L.force[0], L.force[1], L.force[2]) -
                                    Eigen::Vector3d(L0.force[0], L0.force[1], L0.force[2]);
          const Eigen::Vector3d M = R * Eigen::Vector3d(L.moment[0], L.moment[1], L.moment[2]) -
                                    Eigen::Vector3d(L0.moment[0], L0.moment[1], L0.moment[2]);
          Vector6 dynamic;
          dynamic << F, M;
          const FrozenLiquid& fl = liquid[grp.tank[b]];
          dynamic -= fl.single_cell_inertia * ap;
          r.tank_dynamic += dynamic;
          r.tank_remainder += dynamic + fl.mass_matrix * ap;
        }
      }
  };
  // The force on run r at the end of the step, but for the radiation memory.
  auto ship_force = [&](ShipRun& r, double t1) {
    r.excitation_now = excitation(r, t1);
    Vector6 force = r.excitation_now + r.tank_remainder;
    if (c.ship.quadratic_roll_damping > 0) {
      const double p = r.integrator->velocity()[3] + c.dt * r.integrator->acceleration()[3];
      force[3] -= c.ship.quadratic_roll_damping * std::abs(p) * p;
    }
    return free_only(force);
  };
  for (long n = first_step; n < nsteps; ++n) {
    const double t0 = n * c.dt, t1 = (n + 1) * c.dt;
    for (int r = 0; r < nruns; ++r) {
      auto& p = prediction[r];
      const auto& in = *runs[r].integrator;
      p.t0 = t0;
      p.x = in.position();
      p.v = in.velocity();
      p.a = in.acceleration();
      p.jerk.setZero();
    }
    for (int pass = 0; pass < c.coupling_iterations; ++pass) {
      const auto tank_start = Clock::now();
      if (pass > 0) {
        // Again from the step's start, along the motion of the trial accelerations.
        for (auto& grp : groups) grp.solver->rewind();
        for (int r = 0; r < nruns; ++r) {
          const Vector6 trial = runs[r].integrator->trial_acceleration(ship_force(runs[r], t1));
          prediction[r].jerk = (trial - prediction[r].a) / c.dt;
        }
      } else if (c.coupling_iterations > 1) {
        for (auto& grp : groups) grp.solver->remember();
      }
      advance_tanks(t0, t1);
      summary.tank_seconds += seconds_since(tank_start);
      if (groups.empty()) break;
    }

    const auto ship_start = Clock::now();
    for (auto& r : runs) {
      r.excitation_now = excitation(r, t1);
      Vector6 force = r.excitation_now + r.tank_remainder;
      if (c.ship.quadratic_roll_damping > 0) {
        const double p = r.integrator->velocity()[3] + c.dt * r.integrator->acceleration()[3];
        force[3] -= c.ship.quadratic_roll_damping * std::abs(p) * p;
      }
      r.integrator->step(free_only(force));
      const Vector6 x = r.integrator->position();
      for (int i = 0; i < 6; ++i)
        if (!std::isfinite(x[i])) {
          std::ostringstream msg;
          msg << "the ship motion became non-finite at t = " << t1 << " s (run " << (r.name.empty() ? "single" : r.name)
              << ", " << config::dof_name(i) << ")";
          throw slosh::SolverDiverged(msg.str());
        }
      for (int i = 3; i < 6; ++i)
        if (std::abs(x[i]) > c.max_rotation) {
          // Far outside the small angles of the linear ship model: a diverging run, stopped
          // before it spends hours on nonsense (the last checkpoint stays for inspection).
          std::ostringstream msg;
          msg << config::dof_name(i) << " reached " << x[i] << " rad at t = " << t1 << " s (run "
              << (r.name.empty() ? "single" : r.name) << "), beyond solver.max_rotation = " << c.max_rotation
              << " rad of the linear ship model";
          throw slosh::SolverDiverged(msg.str());
        }
      const Vector6 xg = at_point(x, cog);
      if (period > 0 && t1 >= c.end_time - fit_window - 1e-9) {
        r.fit_motion.add(t1, r.omega, x);
        r.fit_tank.add(t1, r.omega, r.tank_dynamic);
        r.fit_excitation.add(t1, r.omega, r.excitation_now);
      } else if (period > 0 && t1 >= c.end_time - 2 * fit_window - 1e-9) {
        r.fit_motion_before.add(t1, r.omega, x);
      }
      if (t1 >= c.waves.ramp_time) {
        r.sum += xg;
        r.sum2 += xg.cwiseProduct(xg);
        r.peak = r.peak.cwiseMax(xg.cwiseAbs());
        ++r.count;
      }
    }
    summary.ship_seconds += seconds_since(ship_start);
    if ((n + 1) % sample_every == 0) {
      record(t1);
      if (crash_after >= 0 && (n + 1) / sample_every >= crash_after) std::_Exit(9);
      const int stop_signal = io::stop_requested();
      const bool checkpoint_due = c.checkpoint_interval > 0 && seconds_since(last_checkpoint) >= c.checkpoint_interval;
      if (n + 1 < nsteps && (checkpoint_due || stop_signal != 0)) {
        save_checkpoint(n + 1);
        last_checkpoint = Clock::now();
        if (stop_signal != 0) {
          std::ostringstream what;
          what << "stopped by " << io::signal_name(stop_signal) << " at t = " << t1 << " s (step " << n + 1 << " of "
               << nsteps << "): " << checkpoint_path << " and " << file.partial_path() << " hold the run";
          throw io::RunInterrupted(stop_signal, what.str());
        }
      }
    }
    if (options.progress) bar.update(t1, n + 1);
  }
  if (options.progress) bar.finish(c.end_time, nsteps);

  // Steady-state amplitudes and statistics.
  std::vector<double> table;
  for (auto& r : runs) {
    RunResult res;
    res.name = r.name;
    res.mode = r.mode;
    res.omega = r.omega;
    if (period > 0) {
      const double a = c.waves.amplitude;
      res.response = at_point(Vector6c(r.fit_motion.amplitude() / a), cog);
      // An earlier window shorter than half the last (too short a run): no measure (NaN).
      const long before_samples = r.fit_motion_before.samples();
      if (before_samples >= 8 && 2 * before_samples >= r.fit_motion.samples()) {
        const Vector6c before = at_point(Vector6c(r.fit_motion_before.amplitude() / a), cog);
        for (int i = 0; i < 6; ++i) {
          const double z = std::abs(res.response[i]);
          res.response_change[i] = std::abs(res.response[i] - before[i]) / z;
        }
      }
      res.tank_load = moment_about(Vector6c(r.fit_tank.amplitude() / a), cog);
      res.excitation = moment_about(Vector6c(r.fit_excitation.amplitude() / a), cog);
      const Eigen::Matrix<cplx, 6, 6> H =
          (-r.omega * r.omega * (loaded_mass + db.added_mass_at(r.omega))).cast<cplx>() -
          cplx(0, r.omega) * (db.damping_at(r.omega) + viscous).cast<cplx>() +
          (loaded_restoring + station_keeping).cast<cplx>();
      res.reference = at_point(Vector6c(H.partialPivLu().solve(db.excitation_at(r.omega, c.waves.heading))), cog);
    }
    for (int i = 0; i < 6; ++i) {
      const double mean = r.count ? r.sum[i] / r.count : 0;
      res.mean[i] = mean;
      res.std_dev[i] = r.count ? std::sqrt(std::max(0.0, r.sum2[i] / r.count - mean * mean)) : 0;
      res.max_abs[i] = r.peak[i];
    }
    summary.runs.push_back(res);
  }
  {
    const auto io_start = Clock::now();
    const hsize_t nr = hsize_t(runs.size());
    std::vector<double> omega, mode, amp(6 * nr), phase(6 * nr), ref_amp(6 * nr), ref_phase(6 * nr), tank_amp(6 * nr),
        tank_phase(6 * nr), exc_amp(6 * nr), exc_phase(6 * nr), stdev(6 * nr), mean(6 * nr), peak(6 * nr),
        change(6 * nr);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto& res = summary.runs[k];
      omega.push_back(res.omega);
      mode.push_back(res.mode == config::TankMode::coupled ? 1 : 0);
      for (int i = 0; i < 6; ++i) {
        amp[k * 6 + i] = std::abs(res.response[i]);
        phase[k * 6 + i] = std::arg(res.response[i]);
        ref_amp[k * 6 + i] = std::abs(res.reference[i]);
        ref_phase[k * 6 + i] = std::arg(res.reference[i]);
        tank_amp[k * 6 + i] = std::abs(res.tank_load[i]);
        tank_phase[k * 6 + i] = std::arg(res.tank_load[i]);
        exc_amp[k * 6 + i] = std::abs(res.excitation[i]);
        exc_phase[k * 6 + i] = std::arg(res.excitation[i]);
        stdev[k * 6 + i] = res.std_dev[i];
        mean[k * 6 + i] = res.mean[i];
        peak[k * 6 + i] = res.max_abs[i];
        change[k * 6 + i] = res.response_change[i];
      }
    }
    const hid_t id = file.id();
    io::write_dataset(id, "/sweep/parameters/omega", {nr}, omega.data(), "rad/s", "Wave frequency of each run (0: not regular)");
    io::write_dataset(id, "/sweep/parameters/coupled", {nr}, mode.data(), "1", "1: tanks computed and coupled, 0: tanks frozen");
    if (period > 0) {
      const std::string per = "per unit wave amplitude, complex amplitude of e^{-i omega t} over the last steady periods";
      io::write_dataset(id, "/sweep/results/rao_amplitude", {nr, 6}, amp.data(), "m/m, rad/m", "Motion of G " + per);
      io::write_dataset(id, "/sweep/results/rao_phase", {nr, 6}, phase.data(), "rad", "Phase of the motion of G");
      io::write_dataset(id, "/sweep/results/rao_change", {nr, 6}, change.data(), "1",
                        "|z - z_before| / |z|: change of the complex motion amplitude from the "
                        "steady periods before the last ones (NaN: the run is too short for them)");
      io::write_dataset(id, "/sweep/results/reference_amplitude", {nr, 6}, ref_amp.data(), "m/m, rad/m",
                        "Frequency-domain RAO of the frozen ship (same roll damping)");
      io::write_dataset(id, "/sweep/results/reference_phase", {nr, 6}, ref_phase.data(), "rad", "Its phase");
      io::write_dataset(id, "/sweep/results/tank_load_amplitude", {nr, 6}, tank_amp.data(), "N/m, N m/m",
                        "Dynamic tank force and moment about G " + per);
      io::write_dataset(id, "/sweep/results/tank_load_phase", {nr, 6}, tank_phase.data(), "rad", "Its phase");
      io::write_dataset(id, "/sweep/results/excitation_amplitude", {nr, 6}, exc_amp.data(), "N/m, N m/m",
                        "Wave excitation about G " + per);
      io::write_dataset(id, "/sweep/results/excitation_phase", {nr, 6}, exc_phase.data(), "rad", "Its phase");
    }
    io::write_dataset(id, "/sweep/results/motion_mean", {nr, 6}, mean.data(), "m, rad", "Mean motion of G after the ramp");
    io::write_dataset(id, "/sweep/results/motion_std", {nr, 6}, stdev.data(), "m, rad", "Standard deviation after the ramp");
    io::write_dataset(id, "/sweep/results/motion_max", {nr, 6}, peak.data(), "m, rad", "Largest |motion| after the ramp");
    summary.io_seconds += seconds_since(io_start);
  }
  file.commit();
  std::filesystem::remove(checkpoint_path);
  summary.wall_seconds = seconds_since(job_start);
  return summary;
}

}  // namespace shipslosh::jobs
