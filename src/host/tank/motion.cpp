#include "host/tank/motion.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace shipslosh::tank {

PrescribedMotion::PrescribedMotion(const config::MotionSpec& spec) : spec_(spec) {
  // Tabulated motion: velocities and accelerations by second-order finite differences on the
  // (possibly non-uniform) samples, then linear interpolation of all three.
  const auto& t = spec_.table.time;
  const auto& x = spec_.table.motion;
  const std::size_t n = t.size();
  table_velocity_.assign(n, {});
  table_acceleration_.assign(n, {});
  for (std::size_t i = 0; i < n && n >= 3; ++i) {
    const std::size_t a = i == 0 ? 0 : (i == n - 1 ? n - 3 : i - 1);
    const double t0 = t[a], t1 = t[a + 1], t2 = t[a + 2];
    for (int d = 0; d < 6; ++d) {
      const double x0 = x[a][d], x1 = x[a + 1][d], x2 = x[a + 2][d];
      // Derivatives of the quadratic through the three samples, evaluated at t[i].
      const double d01 = (x1 - x0) / (t1 - t0), d12 = (x2 - x1) / (t2 - t1);
      const double second = 2 * (d12 - d01) / (t2 - t0);
      const double ti = t[i];
      table_velocity_[i][d] = d01 + second * (ti - 0.5 * (t0 + t1));
      table_acceleration_[i][d] = second;
    }
  }
}

MotionSample PrescribedMotion::at(double t) const {
  MotionSample m;
  if (!spec_.table.time.empty()) {
    const auto& ts = spec_.table.time;
    const double tc = std::clamp(t, ts.front(), ts.back());
    std::size_t i = std::upper_bound(ts.begin(), ts.end(), tc) - ts.begin();
    i = std::clamp<std::size_t>(i, 1, ts.size() - 1);
    const double w = (tc - ts[i - 1]) / (ts[i] - ts[i - 1]);
    for (int d = 0; d < 6; ++d) {
      m.position[d] = (1 - w) * spec_.table.motion[i - 1][d] + w * spec_.table.motion[i][d];
      m.velocity[d] = (1 - w) * table_velocity_[i - 1][d] + w * table_velocity_[i][d];
      m.acceleration[d] = (1 - w) * table_acceleration_[i - 1][d] + w * table_acceleration_[i][d];
    }
    return m;
  }
  // Ramp r = s - sin(2 pi s) / (2 pi), s = t / T, with its derivatives: the motion, its velocity
  // and its acceleration all start from zero and join the harmonics without a jump. (The
  // half-cosine (1 - cos pi s) / 2 left a step of a (pi / T)^2 / 2 sin(w T + phase) in the
  // acceleration at t = T, so a step in the liquid's force: 2 % of its amplitude in
  // cases/tank/swash_3d.yaml.)
  double r = 1, r1 = 0, r2 = 0;
  const double T = spec_.ramp_time;
  if (T > 0 && t < T) {
    const double w = 2 * M_PI, s = t / T;
    r = s - std::sin(w * s) / w;
    r1 = (1 - std::cos(w * s)) / T;
    r2 = w * std::sin(w * s) / (T * T);
  }
  for (const auto& h : spec_.harmonics) {
    const double s = h.amplitude * std::sin(h.frequency * t + h.phase);
    const double c = h.amplitude * h.frequency * std::cos(h.frequency * t + h.phase);
    const double s2 = -h.frequency * h.frequency * s;
    m.position[h.dof] += r * s;
    m.velocity[h.dof] += r1 * s + r * c;
    m.acceleration[h.dof] += r2 * s + 2 * r1 * c + r * s2;
  }
  return m;
}

slosh::TankKinematics tank_kinematics(const MotionSample& m, const std::array<double, 3>& center,
                                      const std::array<double, 3>& tank_position, double g) {
  const double phi = m.position[3], theta = m.position[4], psi = m.position[5];
  const double dphi = m.velocity[3], dtheta = m.velocity[4], dpsi = m.velocity[5];
  const double ddphi = m.acceleration[3], ddtheta = m.acceleration[4], ddpsi = m.acceleration[5];
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  const Eigen::Vector3d accel(m.acceleration[0], m.acceleration[1], m.acceleration[2]);
  const Eigen::Vector3d gravity(0, 0, -g);
  // Body-axis angular velocity of z-y-x Euler angles, and its time derivative.
  const double sf = std::sin(phi), cf = std::cos(phi), st = std::sin(theta), ct = std::cos(theta);
  const Eigen::Vector3d omega(dphi - dpsi * st, dtheta * cf + dpsi * ct * sf,
                              -dtheta * sf + dpsi * ct * cf);
  const Eigen::Vector3d alpha(ddphi - ddpsi * st - dpsi * ct * dtheta,
                              ddtheta * cf - dtheta * sf * dphi + ddpsi * ct * sf -
                                  dpsi * st * dtheta * sf + dpsi * ct * cf * dphi,
                              -ddtheta * sf - dtheta * cf * dphi + ddpsi * ct * cf -
                                  dpsi * st * dtheta * cf - dpsi * ct * sf * dphi);
  const Eigen::Vector3d apparent = rotation.transpose() * (gravity - accel);
  slosh::TankKinematics k;
  for (int c = 0; c < 3; ++c) {
    k.apparent_gravity[c] = apparent[c];
    k.angular_velocity[c] = omega[c];
    k.angular_acceleration[c] = alpha[c];
    k.origin_from_reference[c] = tank_position[c] - center[c];
    k.moment_point[c] = center[c] - tank_position[c];
  }
  return k;
}

} // namespace shipslosh::tank
