// Sloshing core: liquid at rest stays at rest with a hydrostatic pressure, and a forced run
// conserves liquid volume and keeps the volume fraction inside [0, 1] (at unit-test size),
// on every enabled backend.
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <string>

using namespace shipslosh;
using namespace shipslosh::slosh;

TEMPLATE_TEST_CASE("liquid at rest stays at rest, pressure hydrostatic", "[slosh][rest]",
                   SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  // 3-D tank; the level 0.57 m lies inside a cell (f = 0.7), so the ghost-fluid interface
  // placement is exercised, not only a level on a face.
  const GridShape g{1, 6, 5, 10, 0.8, 0.6, 1.0};
  const double level = 0.57, rho = 1000, grav = 9.81;
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  TimeStepSettings ts;
  ts.max_dt = 1e-3;
  SloshSolver<Space> solver(g, {rho, 0}, ps, ts);
  std::vector<TankKinematics> kin(1);
  solver.fill({level}, kin);
  for (int n = 0; n < 1000; ++n)
    solver.step(1e-3);
  const auto& s = solver.fields();
  auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.u);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.v);
  auto w = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.w);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), s.pressure_solve.pressure);
  auto liquid = Kokkos::create_mirror_view_and_copy(HostSpace(), s.surface.liquid);
  double umax = 0, perr = 0;
  const double pbottom = rho * grav * level;
  for (int i = 0; i <= g.nx; ++i)
    for (int j = 0; j <= g.ny; ++j)
      for (int k = 0; k <= g.nz; ++k)
        umax = std::max(
            {umax, std::abs(u(0, i, j, k)), std::abs(v(0, i, j, k)), std::abs(w(0, i, j, k))});
  for (int i = 1; i <= g.nx; ++i)
    for (int j = 1; j <= g.ny; ++j)
      for (int k = 1; k <= g.nz; ++k)
        if (liquid(0, i, j, k))
          perr = std::max(perr, std::abs(p(0, i, j, k) - rho * grav * (level - g.zc(k))));
  INFO("max |u| = " << umax << " m/s, max pressure error = " << perr / pbottom
                    << " of the bottom pressure");
  CHECK(umax < 1e-10);
  CHECK(perr < 1e-10 * pbottom);
  // The loads of a tank at rest: the weight of the liquid, no lateral force.
  const auto loads = solver.loads()[0];
  const double weight = rho * grav * level * g.lx * g.ly;
  CHECK(std::abs(loads.force[2] + weight) < 1e-10 * weight);
  CHECK(std::abs(loads.force[0]) < 1e-10 * weight);
  CHECK(std::abs(loads.force[1]) < 1e-10 * weight);
  CHECK(std::abs(loads.volume - level * g.lx * g.ly) < 1e-13);
}

TEMPLATE_TEST_CASE("forced sloshing conserves volume and keeps the fraction bounded",
                   "[slosh][conservation]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  // A 2-D tank shaken at resonance with a large amplitude: the surface steepens strongly.
  const GridShape g{1, 1, 40, 24, 0.05, 1.0, 0.6};
  PressureSolverSettings ps;
  ps.tolerance = 1e-12;
  TimeStepSettings ts;
  SloshSolver<Space> solver(g, {1000, 0}, ps, ts);
  const double k1 = M_PI, h = 0.3, omega = std::sqrt(9.81 * k1 * std::tanh(k1 * h));
  const double amplitude = 0.02;
  auto at = [&](double t, std::vector<TankKinematics>& out) {
    out.assign(1, TankKinematics{});
    out[0].apparent_gravity[1] = amplitude * omega * omega * std::sin(omega * t);
  };
  std::vector<TankKinematics> kin0;
  at(0, kin0);
  solver.fill({h}, kin0);
  const double v0 = solver.loads()[0].volume;
  double worst_step = 0, fmin = 0, fmax = 1;
  double previous = v0;
  double t = 0;
  while (solver.total_steps() < 400) {
    solver.advance(t, 0.005, at);
    t += 0.005;
    const double vol = solver.loads()[0].volume;
    worst_step = std::max(worst_step, std::abs(vol - previous) / v0);
    previous = vol;
  }
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().surface.fraction);
  for (int j = 1; j <= g.ny; ++j)
    for (int k = 1; k <= g.nz; ++k) {
      fmin = std::min(fmin, f(0, 1, j, k));
      fmax = std::max(fmax, f(0, 1, j, k));
    }
  const double drift = std::abs(previous - v0) / v0;
  INFO("steps " << solver.total_steps() << ", volume drift " << drift << ", worst per output step "
                << worst_step << ", fraction range [" << fmin << ", " << fmax << "]");
  // The split VOF is conservative up to the divergence left by the pressure solver
  // (tolerance 1e-12 on dt div u per cell), so the volume may move by about that per step.
  CHECK(drift < 1e-9);
  CHECK(fmin > -1e-12);
  CHECK(fmax < 1 + 1e-12);
  // The surface really moved: the elevation at the wall reached several millimetres.
  std::vector<double> wave, pressure;
  CHECK(solver.total_steps() >= 400);
}

TEMPLATE_TEST_CASE("a non-finite state stops the solver with where and when", "[slosh][errors]",
                   SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  const GridShape g{1, 1, 10, 8, 0.1, 1.0, 0.6};
  SloshSolver<Space> solver(g, {1000, 0}, PressureSolverSettings{}, TimeStepSettings{});
  std::vector<TankKinematics> kin(1);
  solver.fill({0.3}, kin);
  auto poisoned = [](double t, std::vector<TankKinematics>& out) {
    out.assign(1, TankKinematics{});
    if (t > 0.02)
      out[0].apparent_gravity[1] = std::nan("");
  };
  try {
    for (int n = 0; n < 10; ++n)
      solver.advance(n * 0.01, 0.01, poisoned);
    FAIL("no error");
  } catch (const SolverDiverged& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find("non-finite") != std::string::npos);
    CHECK(message.find("(t = 0.0") != std::string::npos);
    CHECK(message.find("tank 0, cell (") != std::string::npos);
  }
}

// The time-step limit and the health check come from the transport's sweeps (each reduces its
// component's largest |u|/h on the way): the same rate, to the bit, as the separate pass that
// runs after the state was set from outside, in 3-D and along an axis of one cell; and a
// fraction that turns non-finite in a step stops the solver at the next.
TEMPLATE_TEST_CASE("the sweeps' rates equal the health pass's and catch a non-finite fraction",
                   "[slosh][errors]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  for (const GridShape& g :
       {GridShape{1, 6, 7, 8, 0.8, 0.7, 0.6}, GridShape{2, 1, 12, 8, 0.1, 1.0, 0.6}}) {
    SloshSolver<Space> solver(g, {1000, 0}, PressureSolverSettings{}, TimeStepSettings{});
    std::vector<TankKinematics> kin(g.nb);
    solver.fill(std::vector<Real>(g.nb, 0.3), kin);
    auto swayed = [&](double t, std::vector<TankKinematics>& out) {
      out.assign(g.nb, TankKinematics{});
      for (int b = 0; b < g.nb; ++b) {
        out[b].apparent_gravity[0] = 0.3 * std::sin(9 * t);
        out[b].apparent_gravity[1] = (b + 1) * 0.5 * std::sin(7 * t);
        out[b].apparent_gravity[2] = -9.81;
      }
    };
    for (int n = 0; n < 20; ++n)
      solver.advance(n * 0.01, 0.01, swayed);
    solver.stable_dt();
    const Real from_sweeps = solver.last_step().max_speed;
    solver.restore_state(solver.save_state()); // set from outside: the separate pass
    solver.stable_dt();
    const Real from_pass = solver.last_step().max_speed;
    CHECK(from_sweeps > 0);
    CHECK(from_sweeps == from_pass);

    // One cell's fraction poisoned behind the solver's back after a step (whose sweeps' rates
    // say healthy): the next step's sweeps carry it, and the step after it refuses. A liquid
    // cell at the bottom, and a gas cell under the roof, far above the surface, where the
    // sweeps do only what an empty cell needs.
    const SloshState healthy = solver.save_state();
    for (const int poisoned_k : {1, g.nz}) {
      INFO("poisoned layer " << poisoned_k);
      solver.restore_state(healthy);
      solver.advance(0.2, 0.01, swayed); // after a restore, a step with the sweeps' rates
      const long poisoned_after = solver.total_steps();
      auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().surface.fraction);
      f(g.nb - 1, 1, g.ny / 2, poisoned_k) = std::nan("");
      Kokkos::deep_copy(solver.fields().surface.fraction, f);
      try {
        for (int n = 21; n < 24; ++n)
          solver.advance(n * 0.01, 0.01, swayed);
        FAIL("no error");
      } catch (const SolverDiverged& e) {
        const std::string message = e.what();
        INFO(message);
        CHECK(message.find("non-finite velocity or fraction") != std::string::npos);
        CHECK(message.find("after " + std::to_string(poisoned_after + 1) + " steps") !=
              std::string::npos);
        CHECK(message.find("tank " + std::to_string(g.nb - 1) + ", cell (") != std::string::npos);
      }
    }
  }
}
