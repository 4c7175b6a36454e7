// Conservation in a violent case: large-amplitude roll at resonance with
// roof impact, 10^4 steps; liquid volume constant to 1e-12 relative per step and 1e-9 over the
// run, the volume fraction inside [0, 1] to 1e-12. And the same run with the pressure solved only
// to 1e-6: the deflated solve creates no volume whatever its tolerance (pressure.hpp), so the
// volume must still be constant to round-off.
#include "host/tank/motion.hpp"
#include "kernels/slosh/solver.hpp"

#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;
using namespace shipslosh::slosh;

namespace {
struct ViolentRoll {
  long steps = 0;
  double time = 0, drift = 0, worst_step = 0, fmin = 0, fmax = 1, top_fill = 0;
};

template <class Space> ViolentRoll run_violent_roll(double tolerance) {
  const double l = 1.0, H = 0.6, h = 0.3, g = 9.81;
  const GridShape grid{1, 1, 40, 24, 0.1, l, H};
  PressureSolverSettings ps;
  ps.tolerance = tolerance;
  TimeStepSettings ts;
  ts.max_dt = 2e-3;
  SloshSolver<Space> solver(grid, {1000, 0}, ps, ts);
  config::MotionSpec spec;
  spec.center = {0, 0, 0.5 * H}; // roll about the tank centre
  const double omega1 = std::sqrt(g * M_PI / l * std::tanh(M_PI * h / l));
  spec.harmonics = {{3, 0.15, omega1, 0.0}};
  spec.ramp_time = 1.0;
  const tank::PrescribedMotion motion(spec);
  auto at = [&](double t, std::vector<TankKinematics>& out) {
    out.assign(1, tank::tank_kinematics(motion.at(t), spec.center, {0, 0, 0}, g));
  };
  std::vector<TankKinematics> kin0;
  at(0, kin0);
  solver.fill({h}, kin0);
  const double v0 = solver.loads()[0].volume;
  ViolentRoll run;
  double previous = v0;
  while (solver.total_steps() < 10000) {
    solver.step_at(run.time, at);
    run.time += solver.last_step().dt;
    if (solver.total_steps() % 10 == 0) {
      const double vol = solver.loads()[0].volume;
      run.worst_step = std::max(run.worst_step, std::abs(vol - previous) / v0 / 10);
      previous = vol;
      auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().surface.fraction);
      for (int j = 1; j <= grid.ny; ++j) {
        run.top_fill = std::max(run.top_fill, f(0, 1, j, grid.nz));
        for (int k = 1; k <= grid.nz; ++k) {
          run.fmin = std::min(run.fmin, f(0, 1, j, k));
          run.fmax = std::max(run.fmax, f(0, 1, j, k));
        }
      }
    }
  }
  run.steps = solver.total_steps();
  run.drift = std::abs(solver.loads()[0].volume - v0) / v0;
  std::printf(
      "violent roll, tolerance %.0e: %ld steps to t = %.2f s, %.2f PCG iterations per step, drift "
      "%.2e, per step %.2e, fraction [%.2e, 1 + %.2e], largest roof-cell fraction %.2f\n",
      tolerance, run.steps, run.time, double(solver.total_pressure_iterations()) / run.steps,
      run.drift, run.worst_step, run.fmin, run.fmax - 1, run.top_fill);
  return run;
}
} // namespace

TEMPLATE_TEST_CASE("volume is conserved through roof impacts over 10^4 steps",
                   "[slosh][conservation][validation]", SHIPSLOSH_TEST_SPACES) {
  const ViolentRoll run = run_violent_roll<TestType>(1e-13);
  CHECK(run.top_fill > 0.5); // the liquid did reach the roof
  CHECK(run.worst_step < 1e-12);
  CHECK(run.drift < 1e-9);
  CHECK(run.fmin > -1e-12);
  CHECK(run.fmax < 1 + 1e-12);
}

TEMPLATE_TEST_CASE("volume is conserved to round-off with the pressure solved only to 1e-6",
                   "[slosh][conservation][validation]", SHIPSLOSH_TEST_SPACES) {
  // Without the deflation this run's volume drifted by 2.4e-7 at 1e-8 already (3.2e-10 at 1e-10);
  // with it, 8e-15 at 1e-6, 1e-8 and 1e-13 alike: round-off. The bound is 1e-12 over the 10^4
  // steps, a hundred times what was measured.
  const ViolentRoll run = run_violent_roll<TestType>(1e-6);
  CHECK(run.top_fill > 0.5);
  CHECK(run.drift < 1e-12);
  CHECK(run.fmin > -1e-12);
  CHECK(run.fmax < 1 + 1e-12);
}
