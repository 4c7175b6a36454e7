// The hydrodynamic database of one floating body, as the time-domain ship model reads it back
// from the `hydro` job's BEMIO file (docs/output-format.md): every quantity unscaled, in SI, about
// the mesh origin, excitation as complex amplitudes of e^{-i omega t} per unit wave amplitude.
#pragma once

#include "host/ship/cummins.hpp"

#include <array>
#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace shipslosh::ship {

using Vector6c = Eigen::Matrix<std::complex<double>, 6, 1>;

struct HydroDatabase {
  double density = 1025, gravity = 9.81;
  double depth = std::numeric_limits<double>::infinity(); // water depth [m]
  std::vector<double> omega;                              // [rad/s], ascending
  std::vector<double> headings;                           // [rad], ascending
  std::vector<Matrix6> added_mass, damping;               // per frequency
  Matrix6 added_mass_infinite = Matrix6::Zero();
  Matrix6 restoring = Matrix6::Zero();   // of the body with the hydro case's mass
  Matrix6 mass_matrix = Matrix6::Zero(); // the hydro case's rigid-body mass, about the origin
  std::vector<std::vector<Vector6c>> excitation; // [frequency][heading]
  std::vector<double> irf_time;                  // [s]
  std::vector<Matrix6> irf;                      // K(t) [kg/s^2 ...], per time
  double volume = 0;
  std::array<double, 3> centre_of_gravity{}, centre_of_buoyancy{};
  bool mirror_y = false; // the hull is symmetric about y = 0: headings -beta mirror beta

  // The heading inside the database's range that gives `heading` (itself, or shifted by 360 deg,
  // or with mirror_y its mirror image -heading, so shifted); `mirrored` says which. False: none.
  bool find_heading(double heading, double& in_range, bool& mirrored) const;

  // Excitation at any frequency inside the database's range and any heading find_heading gives,
  // interpolated linearly in real and imaginary parts (sway, roll, yaw reversed when mirrored).
  Vector6c excitation_at(double omega, double heading) const;
  // Added mass and damping at a frequency inside the range, interpolated linearly.
  Matrix6 added_mass_at(double omega) const;
  Matrix6 damping_at(double omega) const;
};

// The radiation impulse response K(m dt), m = 0 .. duration/dt, from the database's damping:
// K(t) = (2/pi) int B(w) cos(w t) dw by the trapezoidal rule over its frequencies (B taken as
// zero outside them). Computed at the model's own step: resampling a coarser K linearly loses
// its high-frequency content (measured: 0.6-1.5 % on the roll RAO at 0.92 s sampling).
std::vector<Matrix6> impulse_response(const HydroDatabase& db, double dt, double duration);

// A_inf from the Kramers-Kronig (Ogilvie) relation at the database's frequency f:
//   A_inf = A(w) - (2/pi) PV int_0^inf B(w') / (w'^2 - w^2) dw',
// with B linear between the database's frequencies (and from zero at w = 0 to the first one),
// integrated exactly, and zero beyond the last: accurate when B has decayed there
// (docs/validation.md).
Matrix6 kramers_kronig_infinite_added_mass(const HydroDatabase& db, std::size_t f);

// Reads the `hydro` job's file; throws std::runtime_error naming the file and what is missing.
HydroDatabase read_hydro_database(const std::string& path);

} // namespace shipslosh::ship
