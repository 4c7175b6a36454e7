// The time-domain ship of a coupled run, assembled from the hull's database (docs/coupling.md):
// the loaded ship's mass and restoring with the computed tanks' liquid taken out (it comes back
// through the tank loads, its frozen inertia kept on the ship's side), the radiation memory and
// the A_inf that matches it, linear roll damping as a fraction of critical, station keeping.
#pragma once

#include "host/ship/cummins.hpp"
#include "host/ship/hydro_database.hpp"
#include "host/ship/radiation_state_space.hpp"

#include <array>
#include <complex>
#include <memory>
#include <vector>

namespace shipslosh::ship {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

// Motions of the origin -> motions of the point r of the body (small rotations): u + theta x r.
// (As skew-matrix products: Eigen's cross() of complex vectors returns the conjugate.)
template <class V> V at_point(const V& x, const Eigen::Vector3d& r) {
  using S = typename V::Scalar;
  V out = x;
  out.template head<3>() -= skew(r).cast<S>() * x.template tail<3>();
  return out;
}

// Force and moment about the origin -> the same about r: M - r x F.
template <class V> V moment_about(const V& f, const Eigen::Vector3d& r) {
  using S = typename V::Scalar;
  V out = f;
  out.template tail<3>() -= skew(r).cast<S>() * f.template head<3>();
  return out;
}

// Ship axes -> earth axes for the rotations x[3..5] (Euler angles, z-y-x order).
Eigen::Matrix3d rotation_of(const Vector6& x);

// Rigid-body mass matrix about the origin of a body of mass m, centre r and inertia I_c about r.
Matrix6 rigid_mass_matrix(double m, const Eigen::Vector3d& r, const Eigen::Matrix3d& inertia_c);

// The gravity terms a weight m g at r adds to the restoring matrix about the origin (WAMIT form).
Matrix6 weight_restoring(double m, const Eigen::Vector3d& r, double g);

// The still liquid of one computed tank: a prism along x of `length`, its section (normal to x)
// the still liquid's polygon in the tank's section (a rectangle, or cut by chamfers) given by its
// area, centroid and second moments of area about the centroid (host/tank/section.hpp).
struct LiquidPrism {
  double length = 0, density = 0;
  double area = 0;                                         // [m^2]
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();      // (y, z) from the tank bottom's centre
  double moment_yy = 0, moment_zz = 0, moment_yz = 0;      // about the centroid [m^4]
  Eigen::Vector3d bottom_centre = Eigen::Vector3d::Zero(); // ship frame [m]
  bool one_cell_along_x = false, one_cell_along_y = false; // the tank's grid
  // A rectangle's sides (0 for another section): its inertia then takes the closed form
  // m (b^2 + h^2) / 12, whose rounding differs from the moments' (and the anti-roll tank's roll
  // peak carries a difference in the last bit of the liquid's inertia to 0.1 % of its roll
  // reduction over 600 s of bores), so that plain tanks give what they gave.
  double breadth = 0, depth = 0;

  // A rectangular tank's liquid: breadth x depth on the bottom.
  static LiquidPrism rectangle(double length, double breadth, double depth, double density);
};

// That liquid, frozen: mass, centre (ship frame), mass matrix about the origin.
struct FrozenLiquid {
  double mass = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Matrix6 mass_matrix = Matrix6::Zero();
  // A tank with one cell along x (or y) is rigid along that axis, but its loads carry the body
  // force at the cell centre only: the liquid's own inertia from that extent (m a^2 / 12 in pitch
  // and yaw for x; rho a int (y - yc)^2 dA in roll and yaw for y) is missing from them and is
  // added here, rigidly.
  Matrix6 single_cell_inertia = Matrix6::Zero();
};
FrozenLiquid frozen_liquid(const LiquidPrism& liquid);

// The infinite-frequency added mass consistent with the database's truncated impulse response.
Matrix6 time_domain_infinite_added_mass(const HydroDatabase& db, const std::vector<Matrix6>& kernel,
                                        double dt);

// What the time-domain ship feels at frequency w: A_inf - (1/w) int K sin(wt) dt and
// int K cos(wt) dt over the truncated impulse response (the database's A(w), B(w) but for the
// truncation; they part at low frequency, where the memory is short of a period).
struct FeltHydrodynamics {
  Matrix6 added_mass, damping;
};
FeltHydrodynamics time_domain_hydrodynamics(const Matrix6& added_mass_infinite,
                                            const std::vector<Matrix6>& kernel, double dt,
                                            double omega);

struct ShipModelSettings {
  double dt = 0.05; // coupling step [s]
  std::array<bool, 6> free_dofs{true, true, true, true, true, true};
  double roll_damping = 0.025;          // linear, fraction of critical
  double station_keeping_period = 0;    // [s], 0: none
  double station_keeping_damping = 0.5; // fraction of critical
  bool state_space_radiation = false;
  StateSpaceFitOptions state_space;
};

class ShipModel {
public:
  // `computed_tanks`: the liquid of the tanks the coupled runs compute (frozen runs keep it rigid).
  ShipModel(const HydroDatabase& db, const ShipModelSettings& settings,
            const std::vector<LiquidPrism>& computed_tanks);

  // Cummins' model of the ship; `tanks_computed`: its liquid's weight leaves the restoring.
  CumminsModel cummins(bool tanks_computed) const;
  // The force on the frozen degrees of freedom removed.
  Vector6 free_only(Vector6 f) const;

  const HydroDatabase& database() const { return db_; }
  const FrozenLiquid& liquid(std::size_t tank) const { return liquid_[tank]; }
  // The restoring the computed tanks' still liquid contributes (its weight), about the origin.
  const Matrix6& liquid_weight_restoring() const { return liquid_weight_restoring_; }
  const Matrix6& added_mass_infinite() const { return added_mass_infinite_; }
  Eigen::Vector3d centre_of_gravity() const;
  double roll_natural_frequency() const { return roll_natural_frequency_; }
  double roll_damping_coefficient() const { return roll_damping_coefficient_; } // B44 [N m s]
  int radiation_order() const;
  double radiation_fit_error() const;

  // The frequency-domain response about the origin of the frozen (loaded, rigid-liquid) ship with
  // the same viscous damping and station keeping, per unit wave amplitude.
  Vector6c frequency_response(double omega, double heading) const;

private:
  void restrict_dofs(Matrix6& m, double diagonal) const;

  HydroDatabase db_;
  ShipModelSettings settings_;
  std::vector<FrozenLiquid> liquid_;
  Matrix6 liquid_weight_restoring_ = Matrix6::Zero();
  std::vector<Matrix6> kernel_;
  std::shared_ptr<const RadiationStateSpace> state_space_;
  Matrix6 added_mass_infinite_ = Matrix6::Zero();
  Matrix6 viscous_ = Matrix6::Zero(), station_keeping_ = Matrix6::Zero();
  double roll_natural_frequency_ = 0, roll_damping_coefficient_ = 0;
};

} // namespace shipslosh::ship
