// Static and rigid-body limits of the sloshing core: a completely filled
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

TEMPLATE_TEST_CASE("a filled tank is rigid in translation", "[slosh][filled]",
                   SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  const GridShape g{1, 8, 6, 5, 0.8, 0.6, 0.5};
  const double rho = 1000;
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  SloshSolver<Space> solver(g, {rho, 0}, ps, TimeStepSettings{});
  std::vector<TankKinematics> kin(1);
  kin[0].apparent_gravity = {0.7, -1.3, -9.81}; // gravity minus a constant acceleration
  solver.fill({g.lz}, kin);
  for (int n = 0; n < 20; ++n)
    solver.step(1e-3);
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
template <class Space> double zhukovsky_ratio(int n) {
  const double a = 0.5, L = 0.1, rho = 1000, alpha = 2.0;
  const GridShape g{1, 1, n, n, L, a, a};
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  SloshSolver<Space> solver(g, {rho, 0}, ps, TimeStepSettings{});
  std::vector<TankKinematics> kin(1);
  kin[0].apparent_gravity = {0, 0, 0};
  kin[0].angular_acceleration = {alpha, 0, 0};
  kin[0].origin_from_reference = {0, 0, -0.5 * a}; // rotation about the section's centre
  kin[0].moment_point = {0, 0, 0.5 * a};
  solver.fill({a}, kin);
  solver.step(1e-4);
  const double solid = rho * L * a * a * (a * a + a * a) / 12;
  return -solver.loads()[0].moment[0] / (solid * alpha);
}
} // namespace

TEMPLATE_TEST_CASE("a filled square tank has the Zhukovsky inertia in roll",
                   "[slosh][filled][validation]", SHIPSLOSH_TEST_SPACES) {
  // J_eff / J_solid = 1 - J_t / I_p = 0.1565 for a square (docs/references.md §1).
  const double coarse = zhukovsky_ratio<TestType>(20), fine = zhukovsky_ratio<TestType>(40),
               finer = zhukovsky_ratio<TestType>(80);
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
template <class Space> HeelResult heel(int ny, int nz) {
  const double breadth = 1.0, h = 0.3, H = 0.6, rho = 1000, grav = 9.81, phi = 0.05;
  const GridShape g{1, 1, ny, nz, 0.1, breadth, H};
  PressureSolverSettings ps;
  TimeStepSettings ts;
  ts.max_dt = 2e-3;
  SloshSolver<Space> solver(g, {rho, 0}, ps, ts);
  std::vector<TankKinematics> kin(1);
  // Roll phi (port up): apparent gravity (0, -g sin phi, -g cos phi) in tank axes.
  kin[0].apparent_gravity = {0, -grav * std::sin(phi), -grav * std::cos(phi)};
  std::vector<double> columns(ny);
  for (int j = 1; j <= ny; ++j)
    columns[j - 1] = h - std::tan(phi) * g.yc(j);
  solver.fill_columns(columns, kin);
  auto constant = [&](double, std::vector<TankKinematics>& out) { out = kin; };
  std::vector<ProbeCell> probes;
  for (int j = 1; j <= ny; ++j)
    probes.push_back({0, 1, j, 1});
  solver.set_probes(probes, {});
  double fsum[3] = {0, 0, 0}, msum = 0;
  int samples = 0;
  for (int n = 0; n < 200; ++n) {
    solver.advance(n * 0.005, 0.005, constant);
    const auto l = solver.loads()[0];
    for (int c = 0; c < 3; ++c)
      fsum[c] += l.force[c];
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
} // namespace

TEMPLATE_TEST_CASE("a constant heel keeps the surface level in the apparent-gravity direction",
                   "[slosh][static][validation]", SHIPSLOSH_TEST_SPACES) {
  const HeelResult coarse = heel<TestType>(80, 48), fine = heel<TestType>(160, 96);
  for (const auto& [label, r] : {std::pair{"80x48", coarse}, std::pair{"160x96", fine}})
    std::printf("heel %s: errors relative to the weight: Fy %.2e, Fz %.2e, Mx %.2e (per l/2); "
                "surface departure %.2e m\n",
                label, r.fy_error, r.fz_error, r.mx_error, r.surface_departure);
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

TEMPLATE_TEST_CASE("a slowly applied roll gives the quasi-static moment with the free-surface term",
                   "[slosh][roll][validation]", SHIPSLOSH_TEST_SPACES) {
  // Roll about O, the centre of the still free surface, ramped from 0 to theta0 over 4 first-mode
  // periods and held. The liquid follows quasi-statically; averaged over two periods of the
  // residual first-mode oscillation, the moment about O per unit length is (docs/references.md §1,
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
  SloshSolver<TestType> solver(grid, {rho, 0}, ps, ts);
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
    k.origin_from_reference = {0, 0, -h}; // tank origin relative to O
    k.moment_point = {0, 0, h};           // O in the tank frame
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
              "without the free-surface term %.2f)\n",
              measured, expected, measured / expected - 1, hydrostatic_only);
  CHECK(std::abs(measured / expected - 1) < 0.02);
}

TEMPLATE_TEST_CASE(
    "a tank of one cell across carries a static load along that axis on its two walls",
    "[slosh][static]", SHIPSLOSH_TEST_SPACES) {
  // A y-z tank of one cell along x under an apparent gravity with an x part (a surge
  // acceleration): the liquid cannot move along x, its surface stays level in the plane, and the
  // two x walls hold rho g_x dV of every cell. The force is m g_app and the moment about any
  // point p is m (x_G - p) x g_app, with x_G = (0, 0, h/2) for the level fill h: exact for the
  // discrete state too, since the surface cell's wet share theta + 1/2 is its fraction and its
  // load acts at the wet part's centre. (The centroid the solver reports, sum f x_c dV / V,
  // puts the surface cell's liquid at the cell's centre: 2.6e-4 m too high here.) The fill cuts
  // the surface cells, and the moment point is off every axis.
  const double rho = 1000;
  const GridShape g{1, 1, 40, 24, 0.2, 1.0, 0.6};
  SloshSolver<TestType> solver(g, {rho, 0}, PressureSolverSettings{}, TimeStepSettings{});
  std::vector<TankKinematics> kin(1);
  kin[0].apparent_gravity = {1.7, 0, -9.81};
  kin[0].moment_point = {0.3, -0.2, 0.45};
  const double fill = 0.43 * g.lz;
  solver.fill({fill}, kin);
  for (int n = 0; n < 20; ++n)
    solver.step(2e-3);
  const auto l = solver.loads()[0];
  const double m = rho * l.volume;
  CHECK(std::abs(l.volume - fill * g.lx * g.ly) < 1e-12 * l.volume);
  const double* ga = kin[0].apparent_gravity.data();
  const double* p = kin[0].moment_point.data();
  const double lever[3] = {-p[0], -p[1], 0.5 * fill - p[2]};
  const double moment[3] = {lever[1] * ga[2] - lever[2] * ga[1],
                            lever[2] * ga[0] - lever[0] * ga[2],
                            lever[0] * ga[1] - lever[1] * ga[0]};
  const double weight = m * 9.81, arm = weight * 0.5;
  for (int c = 0; c < 3; ++c) {
    INFO("component " << c << ": force " << l.force[c] << " vs " << m * ga[c] << ", moment "
                      << l.moment[c] << " vs " << m * moment[c]);
    CHECK(std::abs(l.force[c] - m * ga[c]) < 1e-10 * weight);
    CHECK(std::abs(l.moment[c] - m * moment[c]) < 1e-10 * arm);
  }
  CHECK(solver.last_step().max_speed < 1e-9);
}

TEMPLATE_TEST_CASE("a tank of one cell across carries a force varying with height along that axis",
                   "[slosh][static]", SHIPSLOSH_TEST_SPACES) {
  // An angular acceleration about y alone gives the body force f_x = g_x - alpha_y r_z, which
  // varies with height, and leaves the force in the plane vertical: the liquid stays at rest,
  // and the two x walls carry rho f_x dV of every cell. For the fill h at a cell face, per unit
  // of wetted area (r_z = o_z + z, moment point p):
  //   F_x = rho (g_x - alpha_y (o_z + h/2)) h,
  //   M_y = rho int_0^h (z - p_z) f_x dz - rho g_z (0 - p_x) h.
  // Summed cell by cell at the centres (the midpoint rule) F_x is exact, as f_x is linear in z,
  // and M_y falls short by rho alpha_y n h_z^3 / 12 per unit area: the tolerance below.
  const double rho = 1000, gx = 1.1, gz = -9.81, alpha = 0.8, oz = -2.0;
  const int nz = 24, cells = 10;
  const GridShape g{1, 1, 40, nz, 0.2, 1.0, 0.6};
  SloshSolver<TestType> solver(g, {rho, 0}, PressureSolverSettings{}, TimeStepSettings{});
  std::vector<TankKinematics> kin(1);
  kin[0].apparent_gravity = {gx, 0, gz};
  kin[0].angular_acceleration = {0, alpha, 0};
  kin[0].origin_from_reference = {0, 0, oz};
  kin[0].moment_point = {0.3, -0.2, 0.45};
  const double hz = g.lz / nz, h = cells * hz, area = g.lx * g.ly;
  solver.fill({h}, kin);
  for (int n = 0; n < 20; ++n)
    solver.step(2e-3);
  const auto l = solver.loads()[0];
  const double px = kin[0].moment_point[0], pz = kin[0].moment_point[2];
  const double fx = rho * area * (gx - alpha * (oz + 0.5 * h)) * h;
  // int_0^h (z - pz) (gx - alpha (oz + z)) dz
  const double lever_integral =
      (gx - alpha * oz) * (0.5 * h * h - pz * h) - alpha * (h * h * h / 3 - 0.5 * pz * h * h);
  const double my = rho * area * lever_integral + rho * area * h * gz * px;
  const double midpoint_shortfall = rho * area * alpha * cells * hz * hz * hz / 12;
  INFO("F_x " << l.force[0] << " vs " << fx << "; M_y " << l.moment[1] << " vs " << my
              << " (midpoint rule's shortfall " << midpoint_shortfall << ")");
  CHECK(std::abs(l.force[0] - fx) < 1e-10 * std::abs(fx));
  CHECK(std::abs(l.moment[1] - my) < 1.5 * midpoint_shortfall);
  CHECK(solver.last_step().max_speed < 1e-9);
}
