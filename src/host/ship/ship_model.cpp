#include "host/ship/ship_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shipslosh::ship {

using cplx = std::complex<double>;

Eigen::Matrix3d rotation_of(const Vector6& x) {
  return (Eigen::AngleAxisd(x[5], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(x[4], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(x[3], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Matrix6 rigid_mass_matrix(double m, const Eigen::Vector3d& r, const Eigen::Matrix3d& inertia_c) {
  Matrix6 M = Matrix6::Zero();
  M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -m * skew(r);
  M.bottomLeftCorner<3, 3>() = m * skew(r);
  M.bottomRightCorner<3, 3>() =
      inertia_c + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return M;
}

Matrix6 weight_restoring(double m, const Eigen::Vector3d& r, double g) {
  Matrix6 C = Matrix6::Zero();
  C(3, 3) = C(4, 4) = -m * g * r.z();
  C(3, 5) = m * g * r.x();
  C(4, 5) = m * g * r.y();
  return C;
}

LiquidPrism LiquidPrism::rectangle(double length, double breadth, double depth, double density) {
  LiquidPrism p;
  p.length = length;
  p.density = density;
  p.area = breadth * depth;
  p.centroid = Eigen::Vector2d(0, 0.5 * depth);
  p.moment_yy = breadth * breadth * breadth * depth / 12;
  p.moment_zz = breadth * depth * depth * depth / 12;
  p.breadth = breadth;
  p.depth = depth;
  return p;
}

FrozenLiquid frozen_liquid(const LiquidPrism& liquid) {
  FrozenLiquid f;
  const double a = liquid.length, rho_a = liquid.density * a;
  Eigen::Matrix3d ic = Eigen::Matrix3d::Zero();
  double along_x = 0, across_y = 0; // the inertia from the extent along x, across y
  if (liquid.breadth > 0) {
    const double b = liquid.breadth, h = liquid.depth;
    f.mass = liquid.density * a * b * h;
    f.centre = liquid.bottom_centre + Eigen::Vector3d(0, 0, 0.5 * h);
    ic = f.mass / 12 * Eigen::Vector3d(b * b + h * h, a * a + h * h, a * a + b * b).asDiagonal();
    along_x = f.mass * a * a / 12;
    across_y = f.mass * b * b / 12;
  } else {
    f.mass = rho_a * liquid.area;
    f.centre = liquid.bottom_centre + Eigen::Vector3d(0, liquid.centroid.x(), liquid.centroid.y());
    // About the centre: rho a int (dy^2 + dz^2) dA about x; m a^2 / 12 from the length about y
    // and z; the product of inertia I_yz = -rho a int dy dz dA (zero for a section symmetric
    // port and starboard).
    along_x = f.mass * a * a / 12;
    across_y = rho_a * liquid.moment_yy;
    ic(0, 0) = rho_a * (liquid.moment_yy + liquid.moment_zz);
    ic(1, 1) = along_x + rho_a * liquid.moment_zz;
    ic(2, 2) = along_x + across_y;
    ic(1, 2) = ic(2, 1) = -rho_a * liquid.moment_yz;
  }
  f.mass_matrix = rigid_mass_matrix(f.mass, f.centre, ic);
  if (liquid.one_cell_along_x) {
    f.single_cell_inertia(4, 4) += along_x;
    f.single_cell_inertia(5, 5) += along_x;
  }
  if (liquid.one_cell_along_y) {
    f.single_cell_inertia(3, 3) += across_y;
    f.single_cell_inertia(5, 5) += across_y;
  }
  return f;
}

// Ogilvie: A(w) = A_inf - (1/w) int_0^inf K(t) sin(w t) dt. The impulse response is built from
// B(w) over the database's frequencies only; the missing high-frequency tail changes the integral
// by an amount nearly independent of w well below the last frequency, i.e. it acts as a shift of
// A_inf. The time-domain model therefore takes A_inf from the relation itself, averaged over the
// lower three quarters of the range: then its added mass matches A(w) where the response is
// computed (measured on the anti-roll-tank hull: roll A_inf 2.94e9 from the panels, 3.10e9 from
// the relation; the panel value left the roll RAO 2-4 % low, docs/validation.md).
Matrix6 time_domain_infinite_added_mass(const HydroDatabase& db, const std::vector<Matrix6>& kernel,
                                        double dt) {
  Matrix6 sum = Matrix6::Zero();
  int count = 0;
  const double upper = db.omega.front() + 0.75 * (db.omega.back() - db.omega.front());
  for (std::size_t f = 0; f < db.omega.size(); ++f) {
    const double w = db.omega[f];
    if (w > upper && count > 0)
      break;
    Matrix6 integral = Matrix6::Zero();
    for (std::size_t k = 0; k + 1 < kernel.size(); ++k)
      integral += 0.5 * dt *
                  (kernel[k] * std::sin(w * k * dt) + kernel[k + 1] * std::sin(w * (k + 1) * dt));
    sum += db.added_mass[f] + integral / w;
    ++count;
  }
  if (kernel.size() < 2 || count == 0)
    return db.added_mass_infinite;
  return sum / count;
}

FeltHydrodynamics time_domain_hydrodynamics(const Matrix6& added_mass_infinite,
                                            const std::vector<Matrix6>& kernel, double dt,
                                            double omega) {
  Matrix6 sine = Matrix6::Zero(), cosine = Matrix6::Zero();
  for (std::size_t k = 0; k + 1 < kernel.size(); ++k) {
    const double t0 = k * dt, t1 = (k + 1) * dt;
    sine += 0.5 * dt * (kernel[k] * std::sin(omega * t0) + kernel[k + 1] * std::sin(omega * t1));
    cosine += 0.5 * dt * (kernel[k] * std::cos(omega * t0) + kernel[k + 1] * std::cos(omega * t1));
  }
  return {added_mass_infinite - sine / omega, cosine};
}

ShipModel::ShipModel(const HydroDatabase& db, const ShipModelSettings& settings,
                     const std::vector<LiquidPrism>& computed_tanks)
    : db_(db), settings_(settings) {
  for (const auto& prism : computed_tanks) {
    liquid_.push_back(frozen_liquid(prism));
    liquid_weight_restoring_ +=
        weight_restoring(liquid_.back().mass, liquid_.back().centre, db_.gravity);
  }
  const Matrix6& loaded_mass = db_.mass_matrix;
  const Matrix6& loaded_restoring = db_.restoring;

  // The radiation memory at the coupling step, over the hydro case's impulse-response duration,
  // or the state space fitted to it. A_inf comes from Ogilvie's relation applied to the memory the
  // ship will actually feel: the state space carries a tail past the truncation (its poles decay
  // on), and an A_inf from the truncated kernel would not match it (measured: 0.4 % on heave at
  // 2/3 of the database's highest frequency).
  kernel_ = impulse_response(db_, settings_.dt, db_.irf_time.back());
  for (auto& k : kernel_)
    restrict_dofs(k, 0.0);
  std::vector<Matrix6> felt_kernel;
  if (settings_.state_space_radiation) {
    auto fit = std::make_shared<RadiationStateSpace>(
        fit_radiation_state_space(kernel_, settings_.dt, settings_.state_space));
    felt_kernel = realised_kernel(*fit, kernel_.front(), fit->decay_length(kernel_.size()));
    state_space_ = std::move(fit);
  }
  const std::vector<Matrix6>& felt = state_space_ ? felt_kernel : kernel_;
  added_mass_infinite_ = time_domain_infinite_added_mass(db_, felt, settings_.dt);

  // Linear roll damping, a fraction of critical at the frozen ship's roll natural frequency.
  if (loaded_restoring(3, 3) <= 0)
    throw std::runtime_error("the loaded ship has no positive roll restoring (GM <= 0)");
  double wn = db_.omega[db_.omega.size() / 2];
  for (int it = 0; it < 50; ++it) {
    const double wc = std::clamp(wn, db_.omega.front(), db_.omega.back());
    wn = std::sqrt(loaded_restoring(3, 3) / (loaded_mass(3, 3) + db_.added_mass_at(wc)(3, 3)));
  }
  roll_natural_frequency_ = wn;
  const double wn_clamped = std::clamp(wn, db_.omega.front(), db_.omega.back());
  roll_damping_coefficient_ =
      2 * settings_.roll_damping *
      std::sqrt(loaded_restoring(3, 3) * (loaded_mass(3, 3) + db_.added_mass_at(wn_clamped)(3, 3)));
  viscous_(3, 3) = roll_damping_coefficient_;

  // Station keeping (docs/coupling.md): a spring and damper on each horizontal mode, sized by the
  // loaded ship's inertia in that mode at the spring's own frequency, as the time-domain model
  // feels it (the database's A(w) is 1.4-1.7 % off the period at 60 s with a 60 s memory), so its
  // natural period is the one asked for.
  if (settings_.station_keeping_period > 0) {
    const double wm = 2 * M_PI / settings_.station_keeping_period;
    const Matrix6 low_frequency_inertia =
        loaded_mass +
        time_domain_hydrodynamics(added_mass_infinite_, felt, settings_.dt, wm).added_mass;
    for (int i : {0, 1, 5}) {
      station_keeping_(i, i) = low_frequency_inertia(i, i) * wm * wm;
      viscous_(i, i) += 2 * settings_.station_keeping_damping * wm * low_frequency_inertia(i, i);
    }
  }
}

// Degrees of freedom held at zero: their rows and columns leave the equations.
void ShipModel::restrict_dofs(Matrix6& m, double diagonal) const {
  for (int i = 0; i < 6; ++i)
    if (!settings_.free_dofs[i]) {
      m.row(i).setZero();
      m.col(i).setZero();
      m(i, i) = diagonal;
    }
}

Vector6 ShipModel::free_only(Vector6 f) const {
  for (int i = 0; i < 6; ++i)
    if (!settings_.free_dofs[i])
      f[i] = 0;
  return f;
}

CumminsModel ShipModel::cummins(bool tanks_computed) const {
  CumminsModel model;
  model.inertia = db_.mass_matrix + added_mass_infinite_;
  model.damping = viscous_;
  model.dt = settings_.dt;
  model.kernel = kernel_;
  model.state_space = state_space_;
  model.stiffness =
      station_keeping_ +
      (tanks_computed ? Matrix6(db_.restoring - liquid_weight_restoring_) : db_.restoring);
  restrict_dofs(model.inertia, 1.0);
  restrict_dofs(model.damping, 0.0);
  restrict_dofs(model.stiffness, 0.0);
  return model;
}

Eigen::Vector3d ShipModel::centre_of_gravity() const {
  return Eigen::Vector3d(db_.centre_of_gravity[0], db_.centre_of_gravity[1],
                         db_.centre_of_gravity[2]);
}

int ShipModel::radiation_order() const { return state_space_ ? state_space_->total_order() : 0; }

double ShipModel::radiation_fit_error() const {
  return state_space_ ? state_space_->worst_error() : 0;
}

Vector6c ShipModel::frequency_response(double omega, double heading) const {
  const Eigen::Matrix<cplx, 6, 6> H =
      (-omega * omega * (db_.mass_matrix + db_.added_mass_at(omega))).cast<cplx>() -
      cplx(0, omega) * (db_.damping_at(omega) + viscous_).cast<cplx>() +
      (db_.restoring + station_keeping_).cast<cplx>();
  return H.partialPivLu().solve(db_.excitation_at(omega, heading));
}

} // namespace shipslosh::ship
