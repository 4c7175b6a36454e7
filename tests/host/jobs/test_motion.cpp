// Prescribed motion and the tank-frame kinematics derived from it.
#include "host/tank/motion.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>

#include <algorithm>
#include <cmath>

using namespace shipslosh;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("a static heel tilts apparent gravity towards the low side", "[motion]") {
  tank::MotionSample m;
  const double phi = 0.1, g = 9.81;
  m.position[3] = phi; // roll: port (+y) up
  const auto k = tank::tank_kinematics(m, {0, 0, 0}, {0, 2, 1}, g);
  CHECK_THAT(k.apparent_gravity[0], WithinAbs(0, 1e-15));
  CHECK_THAT(k.apparent_gravity[1], WithinRel(-g * std::sin(phi), 1e-14));
  CHECK_THAT(k.apparent_gravity[2], WithinRel(-g * std::cos(phi), 1e-14));
  CHECK(k.origin_from_reference == std::array<double, 3>{0, 2, 1});
  CHECK(k.moment_point == std::array<double, 3>{0, -2, -1});
}

TEST_CASE("a sway acceleration appears as an opposite apparent gravity", "[motion]") {
  tank::MotionSample m;
  m.acceleration[1] = 0.7;
  const auto k = tank::tank_kinematics(m, {0, 0, 0}, {0, 0, 0}, 9.81);
  CHECK_THAT(k.apparent_gravity[1], WithinRel(-0.7, 1e-15));
}

TEST_CASE("harmonic motion with a ramp has consistent derivatives", "[motion]") {
  config::MotionSpec spec;
  spec.ramp_time = 1.3;
  spec.harmonics = {
      {1, 0.05, 2.0, 0.3}, {3, 0.1, 1.1, -0.2}, {5, 0.02, 0.7, 1.0}, {4, 0.03, 1.7, 0.0}};
  const tank::PrescribedMotion motion(spec);
  const double h = 1e-5;
  for (double t : {0.2, 0.9, 1.29, 2.5}) {
    const auto a = motion.at(t - h), b = motion.at(t), c = motion.at(t + h);
    for (int d = 0; d < 6; ++d) {
      CHECK_THAT(b.velocity[d], WithinAbs((c.position[d] - a.position[d]) / (2 * h), 1e-8));
      CHECK_THAT(b.acceleration[d], WithinAbs((c.velocity[d] - a.velocity[d]) / (2 * h), 1e-7));
    }
    // Angular acceleration is the time derivative of the body angular velocity.
    const auto ka = tank::tank_kinematics(a, {0, 0, 0}, {0, 0, 0}, 9.81);
    const auto kb = tank::tank_kinematics(b, {0, 0, 0}, {0, 0, 0}, 9.81);
    const auto kc = tank::tank_kinematics(c, {0, 0, 0}, {0, 0, 0}, 9.81);
    for (int d = 0; d < 3; ++d)
      CHECK_THAT(kb.angular_acceleration[d],
                 WithinAbs((kc.angular_velocity[d] - ka.angular_velocity[d]) / (2 * h), 1e-7));
  }
  CHECK(motion.at(0).position[1] == 0); // the ramp starts from rest
}

TEST_CASE("a ramped motion starts at rest and joins its harmonics without a jump", "[motion]") {
  config::MotionSpec spec;
  spec.ramp_time = 2.0;
  spec.harmonics = {{1, 0.2, 1.9, 0.5}, {4, 0.03, 1.7, 0.3}};
  const tank::PrescribedMotion motion(spec);
  // At t = 0 the tank is at rest and unaccelerated, whatever the phases: the liquid, filled at
  // rest, starts in equilibrium with it.
  const auto start = motion.at(0);
  for (int d = 0; d < 6; ++d) {
    CHECK(start.position[d] == 0);
    CHECK(start.velocity[d] == 0);
    CHECK(start.acceleration[d] == 0);
  }
  // At the ramp's end the acceleration is continuous, so the liquid's force has no step (a
  // half-cosine ramp jumps there by a (pi / T)^2 / 2 sin(w T + phase): 0.23 m/s^2 in sway here).
  // Over 2e-9 s each changes by less than 1e-8 unless it jumps.
  const double T = spec.ramp_time, e = 1e-9;
  const auto before = motion.at(T - e), after = motion.at(T + e);
  for (int d = 0; d < 6; ++d) {
    CHECK_THAT(after.position[d], WithinAbs(before.position[d], 1e-8));
    CHECK_THAT(after.velocity[d], WithinAbs(before.velocity[d], 1e-8));
    CHECK_THAT(after.acceleration[d], WithinAbs(before.acceleration[d], 1e-8));
  }
}

TEST_CASE("a tabulated motion reproduces a quadratic exactly", "[motion]") {
  config::MotionSpec spec;
  spec.table.file = "inline";
  for (int n = 0; n <= 20; ++n) {
    const double t = 0.1 * n + 0.01 * (n % 3); // uneven spacing
    spec.table.time.push_back(t);
    spec.table.motion.push_back({0, t * t, 0, 0, 0, 0});
  }
  const tank::PrescribedMotion motion(spec);
  for (double t : {0.0, 0.55, 1.0, spec.table.time.back()}) {
    const auto m = motion.at(t);
    const double tol = 1e-12;
    if (std::find(spec.table.time.begin(), spec.table.time.end(), t) != spec.table.time.end()) {
      CHECK_THAT(m.velocity[1], WithinAbs(2 * t, 1e-10));
    }
    CHECK_THAT(m.acceleration[1], WithinAbs(2.0, 1e-9));
    (void)tol;
  }
}
