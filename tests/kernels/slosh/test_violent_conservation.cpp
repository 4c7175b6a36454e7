// Conservation in a violent case (issue 3, check 7): large-amplitude roll at resonance with
// roof impact, 10^4 steps; liquid volume constant to 1e-12 relative per step and 1e-9 over the
// run, the volume fraction inside [0, 1] to 1e-12.
#include "host/jobs/motion.hpp"
#include "kernels/slosh/solver.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;
using namespace shipslosh::slosh;

TEST_CASE("volume is conserved through roof impacts over 10^4 steps", "[slosh][conservation][validation]") {
  const double l = 1.0, H = 0.6, h = 0.3, g = 9.81;
  const GridShape grid{1, 1, 40, 24, 0.1, l, H};
  PressureSolverSettings ps;
  ps.tolerance = 1e-13;
  TimeStepSettings ts;
  ts.max_dt = 2e-3;
  SloshSolver<ExecSpace> solver(grid, {1000, 0}, ps, ts);
  config::MotionSpec spec;
  spec.center = {0, 0, 0.5 * H};  // roll about the tank centre
  const double omega1 = std::sqrt(g * M_PI / l * std::tanh(M_PI * h / l));
  spec.harmonics = {{3, 0.15, omega1, 0.0}};
  spec.ramp_time = 1.0;
  const jobs::PrescribedMotion motion(spec);
  auto at = [&](double t, std::vector<TankKinematics>& out) {
    out.assign(1, jobs::tank_kinematics(motion.at(t), spec.center, {0, 0, 0}, g));
  };
  std::vector<TankKinematics> kin0;
  at(0, kin0);
  solver.fill({h}, kin0);
  const double v0 = solver.loads()[0].volume;
  double worst_step = 0, previous = v0, fmin = 0, fmax = 1, t = 0, top_fill = 0;
  while (solver.total_steps() < 10000) {
    solver.step_at(t, at);
    t += solver.last_step().dt;
    if (solver.total_steps() % 10 == 0) {
      const double vol = solver.loads()[0].volume;
      worst_step = std::max(worst_step, std::abs(vol - previous) / v0 / 10);
      previous = vol;
      auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().fraction);
      for (int j = 1; j <= grid.ny; ++j) {
        top_fill = std::max(top_fill, f(0, 1, j, grid.nz));
        for (int k = 1; k <= grid.nz; ++k) {
          fmin = std::min(fmin, f(0, 1, j, k));
          fmax = std::max(fmax, f(0, 1, j, k));
        }
      }
    }
  }
  const double drift = std::abs(solver.loads()[0].volume - v0) / v0;
  std::printf("violent roll: %ld steps to t = %.2f s, drift %.2e, per step %.2e, fraction [%.2e, 1 + %.2e], "
              "largest roof-cell fraction %.2f\n", solver.total_steps(), t, drift, worst_step, fmin,
              fmax - 1, top_fill);
  CHECK(top_fill > 0.5);  // the liquid did reach the roof
  CHECK(worst_step < 1e-12);
  CHECK(drift < 1e-9);
  CHECK(fmin > -1e-12);
  CHECK(fmax < 1 + 1e-12);
}
