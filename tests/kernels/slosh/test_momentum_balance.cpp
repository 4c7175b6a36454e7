// The liquid's momentum in an arbitrary rigid motion of its tank (the body force of the
// accelerating, rotating tank frame, and the wall loads). In earth axes the walls are the only
// force on the liquid besides gravity, so m x_G'' = m g - R F, with F the liquid's force on the
// tank in tank axes and R the earth-from-tank rotation. Integrated twice from rest,
//   m (x_G(t) - x_G(0)) = int_0^t (t - s) (m g - R F(s)) ds,
// which needs no derivative of the centroid. x_G comes from the motion and the liquid's centroid
// in the tank frame alone, so a wrong or missing term of f = T^T(g - a_O) - alpha x r - 2 Omega x u
// - Omega x (Omega x r) in the solver shows as a growing mismatch. In a tank of one cell across,
// the walls of that axis carry the frame's whole force along it, and the balance checks them.
#include "host/tank/motion.hpp"
#include "kernels/slosh/solver.hpp"

#include "test_spaces.hpp"
#include <Eigen/Geometry>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

using namespace shipslosh;
using namespace shipslosh::slosh;

namespace {

enum class FrameTerms { all, no_angular_acceleration, no_angular_velocity };

struct BalanceErrors {
  double horizontal = 0, vertical = 0, along_x = 0;
};

// Largest |m (x_G - x_G(0)) - double integral| over the run, relative to the largest
// |m (x_G - x_G(0))|: of the horizontal components together, and of the vertical one.
template <class Space>
BalanceErrors momentum_balance_error(int scale, FrameTerms terms, bool one_cell_across = false) {
  const double lx = 3.0, ly = 2.5, lz = 2.0, rho = 1000, g = 9.81;
  const GridShape grid{1, one_cell_across ? 1 : 8 * scale, 6 * scale, 6 * scale, lx, ly, lz};
  // The tank well away from the rotation centre, so that the rotations' terms (alpha x r,
  // Omega x (Omega x r)) are a large part of its acceleration.
  const std::array<double, 3> center{0.3, 0.2, 0.8}, tank_origin{1.5, -1.0, 0.5};
  // Every degree of freedom xi_d = A_d (1 - cos w_d t)^2: the tank starts at rest and without
  // acceleration, so the hydrostatic fill is the liquid's state and load at t = 0, and the
  // liquid starts with the tank (x_G'(0) = 0).
  const std::array<double, 6> amplitude{0.04, 0.05, 0.03, 0.02, 0.012, 0.03};
  const std::array<double, 6> omega{1.3, 1.9, 2.3, 1.5, 1.7, 1.5};
  const auto motion_at = [&](double t) {
    tank::MotionSample m;
    for (int d = 0; d < 6; ++d) {
      const double w = omega[d], a = amplitude[d], c = std::cos(w * t), s = std::sin(w * t);
      m.position[d] = a * (1 - c) * (1 - c);
      m.velocity[d] = 2 * a * w * (1 - c) * s;
      m.acceleration[d] = 2 * a * w * w * (s * s + (1 - c) * c);
    }
    return m;
  };
  const auto kinematics_at = [&](double t, std::vector<TankKinematics>& out) {
    TankKinematics k = tank::tank_kinematics(motion_at(t), center, tank_origin, g);
    if (terms == FrameTerms::no_angular_acceleration)
      k.angular_acceleration = {0, 0, 0};
    if (terms == FrameTerms::no_angular_velocity)
      k.angular_velocity = {0, 0, 0};
    out.assign(1, k);
  };
  PressureSolverSettings ps;
  ps.tolerance = 1e-10;
  SloshSolver<Space> solver(grid, {rho, 0}, ps, TimeStepSettings{});
  std::vector<TankKinematics> kin0;
  kinematics_at(0, kin0);
  solver.fill({0.5 * lz}, kin0);

  const Eigen::Vector3d gravity(0, 0, -g), c(center.data()), o(tank_origin.data());
  const auto earth = [&](double t, const TankLoads& l, Eigen::Vector3d& mass_times_position,
                         Eigen::Vector3d& mass_times_acceleration) {
    const tank::MotionSample m = motion_at(t);
    const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(m.position[5], Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(m.position[4], Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(m.position[3], Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    const double mass = rho * l.volume;
    const Eigen::Vector3d centroid(l.centroid.data()), force(l.force.data());
    const Eigen::Vector3d translation(m.position[0], m.position[1], m.position[2]);
    mass_times_position = mass * (translation + rotation * (o + centroid - c));
    mass_times_acceleration = mass * gravity - rotation * force;
  };
  const double dt_out = 0.01, end = 6.0;
  Eigen::Vector3d position0, acceleration_last;
  earth(0, solver.loads()[0], position0, acceleration_last);
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), integral = Eigen::Vector3d::Zero();
  double largest_error[3] = {0, 0, 0}, largest_displacement[3] = {0, 0, 0};
  for (int n = 1; n * dt_out <= end + 1e-12; ++n) {
    solver.advance((n - 1) * dt_out, dt_out, kinematics_at);
    Eigen::Vector3d position, acceleration;
    earth(n * dt_out, solver.loads()[0], position, acceleration);
    // Trapezoidal rule twice: second order in dt_out, as the loads are in time.
    const Eigen::Vector3d velocity_next =
        velocity + 0.5 * dt_out * (acceleration_last + acceleration);
    integral += 0.5 * dt_out * (velocity + velocity_next);
    velocity = velocity_next;
    acceleration_last = acceleration;
    const Eigen::Vector3d displacement = position - position0;
    const Eigen::Vector3d error = displacement - integral;
    largest_displacement[0] = std::max(largest_displacement[0], displacement.head<2>().norm());
    largest_error[0] = std::max(largest_error[0], error.head<2>().norm());
    largest_displacement[1] = std::max(largest_displacement[1], std::abs(displacement.z()));
    largest_error[1] = std::max(largest_error[1], std::abs(error.z()));
    largest_displacement[2] = std::max(largest_displacement[2], std::abs(displacement.x()));
    largest_error[2] = std::max(largest_error[2], std::abs(error.x()));
  }
  return {largest_error[0] / largest_displacement[0], largest_error[1] / largest_displacement[1],
          largest_error[2] / largest_displacement[2]};
}

} // namespace

TEMPLATE_TEST_CASE("the wall loads balance the liquid's momentum in a six-degree-of-freedom motion",
                   "[slosh][validation][frame]", SHIPSLOSH_TEST_SPACES) {
  const BalanceErrors coarse = momentum_balance_error<TestType>(2, FrameTerms::all);
  const BalanceErrors fine = momentum_balance_error<TestType>(4, FrameTerms::all);
  const BalanceErrors no_alpha =
      momentum_balance_error<TestType>(2, FrameTerms::no_angular_acceleration);
  const BalanceErrors no_omega =
      momentum_balance_error<TestType>(2, FrameTerms::no_angular_velocity);
  std::printf(
      "momentum balance, six dofs about an offset centre, horizontal / vertical: %.4f / %.4f "
      "(16x12x12), %.4f / %.4f (32x24x24); without alpha x r %.4f / %.4f, without Omega "
      "%.4f / %.4f\n",
      coarse.horizontal, coarse.vertical, fine.horizontal, fine.vertical, no_alpha.horizontal,
      no_alpha.vertical, no_omega.horizontal, no_omega.vertical);
  // The identity is exact for the continuous problem. The scheme's momentum is not conserved to
  // round-off (advective momentum, the velocity extended into the gas, the ghost-fluid surface),
  // so its error is the discretisation's and must fall with the grid: measured 0.045, 0.030 and
  // 0.015 horizontally and 0.30, 0.11 and 0.051 vertically at 16x12x12, 32x24x24 and 64x48x48
  // (the vertical part is relative to a smaller displacement: mainly the heave). The limits
  // leave half as much again for a change of scheme; each refinement must gain at least 20 %.
  CHECK(coarse.horizontal < 0.07);
  CHECK(fine.horizontal < 0.045);
  CHECK(fine.horizontal < 0.8 * coarse.horizontal);
  CHECK(fine.vertical < 0.16);
  CHECK(fine.vertical < 0.8 * coarse.vertical);
  // The check sees a missing frame term: without the angular acceleration's force, or without
  // the angular velocity's (Coriolis and centripetal), the horizontal mismatch is 15-20 times
  // the coarse grid's.
  CHECK(no_alpha.horizontal > 5 * coarse.horizontal);
  CHECK(no_omega.horizontal > 5 * coarse.horizontal);
}

TEMPLATE_TEST_CASE(
    "a tank of one cell across balances the liquid's momentum with its thin walls' loads",
    "[slosh][validation][frame]", SHIPSLOSH_TEST_SPACES) {
  // The same motion for a y-z tank of one cell along x. The liquid cannot move along x in the
  // tank, so the two x walls hold all of the frame's force along x, Coriolis included: it is
  // the only force along x there, and the balance along x is close to exact.
  const BalanceErrors coarse = momentum_balance_error<TestType>(2, FrameTerms::all, true);
  const BalanceErrors fine = momentum_balance_error<TestType>(4, FrameTerms::all, true);
  std::printf("momentum balance, one cell across, horizontal / vertical / along x: %.4f / %.4f / "
              "%.4f (1x12x12), %.4f / %.4f / %.4f (1x24x24)\n",
              coarse.horizontal, coarse.vertical, coarse.along_x, fine.horizontal, fine.vertical,
              fine.along_x);
  // Measured along x 0.0036 and 0.0031 (the tank's x axis turns by up to 0.03 rad, which mixes
  // in the y balance), and 0.56 when the walls carried the frame's force without its Coriolis
  // part, -2 (Omega x u)_x = 2 (Omega_z v - Omega_y w). In the plane, as the 3-D tank: 0.027
  // and 0.015 horizontally, 0.31 and 0.13 vertically.
  CHECK(coarse.along_x < 0.01);
  CHECK(fine.along_x < 0.01);
  CHECK(fine.horizontal < 0.045);
  CHECK(fine.horizontal < 0.8 * coarse.horizontal);
  CHECK(fine.vertical < 0.2);
  CHECK(fine.vertical < 0.8 * coarse.vertical);
}
