// Prescribed rigid motion of the ship (or the tank carrier) and the tank-frame kinematics it
// produces: apparent gravity, angular velocity and acceleration in body axes.
#pragma once

#include "host/case/tank_case.hpp"
#include "kernels/slosh/api.hpp"

#include <array>

namespace shipslosh::tank {

// Motions of the rotation centre: xi1..3 translations (earth axes) [m], xi4..6 roll, pitch, yaw
// (Euler angles, z-y-x order) [rad], with their first and second time derivatives.
struct MotionSample {
  std::array<double, 6> position{}, velocity{}, acceleration{};
};

class PrescribedMotion {
public:
  explicit PrescribedMotion(const config::MotionSpec& spec);
  MotionSample at(double t) const;

private:
  config::MotionSpec spec_;
  std::vector<std::array<double, 6>> table_velocity_, table_acceleration_;
};

// Tank-frame kinematics for a tank whose origin is `tank_position` (ship frame) when the ship
// moves by `m` about `center`; gravity g [m/s^2] acts along -z of the earth frame. Moments are
// taken about the rotation centre.
slosh::TankKinematics tank_kinematics(const MotionSample& m, const std::array<double, 3>& center,
                                      const std::array<double, 3>& tank_position, double g);

} // namespace shipslosh::tank
