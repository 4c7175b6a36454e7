// Static and rigid-body limits of the sloshing core (issue 3 checks 2 and 6): a completely filled
// tank is rigid in translation and has the Zhukovsky effective inertia in rotation; a constant
// heel gives a surface level in the apparent-gravity direction and the static loads.
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;
using namespace shipslosh::slosh;

TEMPLATE_TEST_CASE("a filled tank is rigid in translation", "[slosh][filled]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  const GridShape g{1, 8, 6, 5, 0.8, 0.6, 0.5};
  const double rho = 1000;
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  SloshSolver<Space> solver(g, {rho, 0}, ps, TimeStepSettings{});
  std::vector<TankKinematics> kin(1);
  kin[0].apparent_gravity = {0.7, -1.3, -9.81};  // gravity minus a constant acceleration
  solver.fill({g.lz}, kin);
  for (int n = 0; n < 20; ++n) solver.step(1e-3);
  const auto l = solver.loads()[0];
  const double m = rho * g.lx * g.ly * g.lz;
  for (int c = 0; c < 3; ++c) {
    INFO("component " << c << ": " << l.force[c] << " vs " << m * kin[0].apparent_gravity[c]);
    CHECK(std::abs(l.force[c] - m * kin[0].apparent_gravity[c]) < 1e-6 * m * 9.81);
  }
  CHECK(solver.last_step().max_speed < 1e-9);
}

namespace {
// Moment about the centre of a filled square 2-D tank (y-z section a x a) under a sudden angular
// acceleration about x, relative to the solid-body inertia rho L a^4 / 6.
double zhukovsky_ratio(int n) {
  const double a = 0.5, L = 0.1, rho = 1000, alpha = 2.0;
  const GridShape g{1, 1, n, n, L, a, a};
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  SloshSolver<ExecSpace> solver(g, {rho, 0}, ps, TimeStepSettings{});
  std::vector<TankKinematics> kin(1);
  kin[0].apparent_gravity = {0, 0, 0};
  kin[0].angular_acceleration = {alpha, 0, 0};
  kin[0].origin_from_reference = {0, 0, -0.5 * a};  // rotation about the section's centre
  kin[0].moment_point = {0, 0, 0.5 * a};
  solver.fill({a}, kin);
  solver.step(1e-4);
  const double solid = rho * L * a * a * (a * a + a * a) / 12;
  return -solver.loads()[0].moment[0] / (solid * alpha);
}
}  // namespace

TEST_CASE("a filled square tank has the Zhukovsky inertia in roll", "[slosh][filled][validation]") {
  // J_eff / J_solid = 1 - J_t / I_p = 0.1565 for a square (REFERENCES.md section 1).
  const double coarse = zhukovsky_ratio(20), fine = zhukovsky_ratio(40), finer = zhukovsky_ratio(80);
  std::printf("Zhukovsky ratio: %.5f (20x20), %.5f (40x40), %.5f (80x80), exact 0.1565\n", coarse,
              fine, finer);
  CHECK(std::abs(fine / 0.1565 - 1) < 0.02);
  CHECK(std::abs(finer / 0.1565 - 1) < std::abs(coarse / 0.1565 - 1));
}

namespace {
struct HeelResult {
  double fy_error, fz_error, mx_error, surface_departure, weight;
};

// A 2-D tank heeled by phi with its surface initially level in the apparent-gravity direction,
// held for 1 s: the mean loads against the static ones, relative to the liquid's weight.
HeelResult heel(int ny, int nz) {
  const double breadth = 1.0, h = 0.3, H = 0.6, rho = 1000, grav = 9.81, phi = 0.05;
  const GridShape g{1, 1, ny, nz, 0.1, breadth, H};
  PressureSolverSettings ps;
  TimeStepSettings ts;
  ts.max_dt = 2e-3;
  SloshSolver<ExecSpace> solver(g, {rho, 0}, ps, ts);
  std::vector<TankKinematics> kin(1);
  // Roll phi (port up): apparent gravity (0, -g sin phi, -g cos phi) in tank axes.
  kin[0].apparent_gravity = {0, -grav * std::sin(phi), -grav * std::cos(phi)};
  std::vector<double> columns(ny);
  for (int j = 1; j <= ny; ++j) columns[j - 1] = h - std::tan(phi) * g.yc(j);
  solver.fill_columns(columns, kin);
  auto constant = [&](double, std::vector<TankKinematics>& out) { out = kin; };
  std::vector<ProbeCell> probes;
  for (int j = 1; j <= ny; ++j) probes.push_back({0, 1, j, 1});
  solver.set_probes(probes, {});
  double fsum[3] = {0, 0, 0}, msum = 0;
  int samples = 0;
  for (int n = 0; n < 200; ++n) {
    solver.advance(n * 0.005, 0.005, constant);
    const auto l = solver.loads()[0];
    for (int c = 0; c < 3; ++c) fsum[c] += l.force[c];
    msum += l.moment[0];
    ++samples;
  }
  const auto end = solver.loads()[0];
  const double m = rho * end.volume;
  const double F[3] = {0, m * kin[0].apparent_gravity[1], m * kin[0].apparent_gravity[2]};
  // Moment about the tank origin of the liquid's weight acting at its centroid.
  const double Mx = end.centroid[1] * F[2] - end.centroid[2] * F[1];
  std::vector<double> wave, pressure;
  solver.read_probes(wave, pressure);
  HeelResult r{};
  for (int j = 1; j <= ny; ++j)
    r.surface_departure = std::max(r.surface_departure, std::abs(wave[j - 1] - columns[j - 1]));
  r.weight = std::abs(F[2]);
  r.fy_error = (fsum[1] / samples - F[1]) / r.weight;
  r.fz_error = (fsum[2] / samples - F[2]) / r.weight;
  r.mx_error = (msum / samples - Mx) / (r.weight * 0.5 * breadth);
  return r;
}
}  // namespace

TEST_CASE("a constant heel keeps the surface level in the apparent-gravity direction",
          "[slosh][static][validation]") {
  const HeelResult coarse = heel(80, 48), fine = heel(160, 96);
  for (const auto& [label, r] : {std::pair{"80x48", coarse}, std::pair{"160x96", fine}})
    std::printf("heel %s: errors relative to the weight: Fy %.2e, Fz %.2e, Mx %.2e (per l/2); "
                "surface departure %.2e m\n", label, r.fy_error, r.fz_error, r.mx_error,
                r.surface_departure);
  // The surface does not move: the discrete hydrostatic state is an equilibrium.
  CHECK(fine.surface_departure < 1e-12);
  CHECK(std::abs(fine.fz_error) < 1e-10);
  // The lateral force comes from the wall faces; with the wall-to-centre difference rho f h / 2
  // carried over the wet height of the cut surface cells too, it is exact (it was 2.6e-5 of the
  // weight at 80x48 when the surface cells' faces carried the vertical profile only). The moment
  // keeps an O(h^2) error from where on the wet height the lateral body force acts (measured
  // 1.6e-8 -> 4.0e-9, order 2).
  CHECK(std::abs(coarse.fy_error) < 1e-12);
  CHECK(std::abs(fine.fy_error) < 1e-12);
  CHECK(std::abs(coarse.mx_error) < 1e-6);
  CHECK(std::abs(fine.mx_error) < 0.35 * std::abs(coarse.mx_error));
}

TEST_CASE("a slowly applied roll gives the quasi-static moment with the free-surface term",
          "[slosh][roll][validation]") {
  // Roll about O, the centre of the still free surface, ramped from 0 to theta0 over 4 first-mode
  // periods and held. The liquid follows quasi-statically; averaged over two periods of the
  // residual first-mode oscillation, the moment about O per unit length is (REFERENCES.md 1,
  // the omega -> 0 limit of the modal moment)
  //   M_O / theta0 = rho g (l^3 / 12 - l h^2 / 2),
  // the free-surface term rho g l^3/12 (the GM loss i_t) against the pendulum term of the weight
  // hanging h/2 below O. With h/l = 0.3 the free-surface term wins: the moment heels further.
  const double l = 1.0, h = 0.3, H = 0.6, rho = 1000, g = 9.81, L = 0.1, theta0 = 0.01;
  const GridShape grid{1, 1, 100, 60, L, l, H};
  const double omega1 = std::sqrt(g * M_PI / l * std::tanh(M_PI * h / l)), T1 = 2 * M_PI / omega1;
  const double ramp = 4 * T1;
  PressureSolverSettings ps;
  TimeStepSettings ts;
  ts.max_dt = T1 / 200;
  SloshSolver<ExecSpace> solver(grid, {rho, 0}, ps, ts);
  // theta = theta0 (1 - cos(pi t / ramp)) / 2 for t < ramp, then theta0.
  auto kinematics = [&](double t, std::vector<TankKinematics>& out) {
    const double w = M_PI / ramp;
    const double th = t < ramp ? 0.5 * theta0 * (1 - std::cos(w * t)) : theta0;
    const double th1 = t < ramp ? 0.5 * theta0 * w * std::sin(w * t) : 0;
    const double th2 = t < ramp ? 0.5 * theta0 * w * w * std::cos(w * t) : 0;
    TankKinematics k;
    k.apparent_gravity = {0, -g * std::sin(th), -g * std::cos(th)};
    k.angular_velocity = {th1, 0, 0};
    k.angular_acceleration = {th2, 0, 0};
    k.origin_from_reference = {0, 0, -h};  // tank origin relative to O
    k.moment_point = {0, 0, h};            // O in the tank frame
    out.assign(1, k);
  };
  std::vector<TankKinematics> kin0;
  kinematics(0, kin0);
  solver.fill({h}, kin0);
  const double dt_out = T1 / 100;
  double t = 0, sum = 0;
  int n = 0;
  while (t < ramp + 2 * T1 - 1e-9) {
    solver.advance(t, dt_out, kinematics);
    t += dt_out;
    if (t > ramp + 1e-9) {
      sum += solver.loads()[0].moment[0];
      ++n;
    }
  }
  const double measured = sum / n / theta0 / L;
  const double expected = rho * g * (l * l * l / 12 - l * h * h / 2);
  const double hydrostatic_only = -rho * g * l * h * h / 2;
  std::printf("quasi-static roll: M_O/theta = %.3f N m/rad per m, expected %.3f (error %.1e; "
              "without the free-surface term %.2f)\n", measured, expected, measured / expected - 1,
              hydrostatic_only);
  CHECK(std::abs(measured / expected - 1) < 0.02);
}
