// The pressure solver: multigrid-preconditioned CG converges in a number of iterations that does
// not grow with the grid, and gives the same pressure as the Jacobi-PCG baseline.
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>

using namespace shipslosh;
using namespace shipslosh::slosh;

namespace {
constexpr double impulsive_dt = 2e-3;

// A half-full tank, at rest, suddenly accelerated sideways and tilted: one step's pressure solve
// then has a non-trivial solution everywhere.
template <class Space> void impulsive_step(SloshSolver<Space>& solver, const GridShape& g) {
  std::vector<TankKinematics> kin(g.nb);
  solver.fill(std::vector<double>(g.nb, 0.53 * g.lz), kin);
  for (auto& k : kin) {
    k.apparent_gravity = {0.4, -2.0, -9.81};
    k.angular_acceleration = {0.5, 0.1, 0.2};
  }
  solver.upload_kinematics(kin);
  solver.step(impulsive_dt);
}

// That step's iteration count and pressure.
template <class Space>
std::pair<int, std::vector<double>> impulsive_solve(const GridShape& g, Preconditioner pc,
                                                    long tail_cells = 1024,
                                                    bool one_kernel = true) {
  PressureSolverSettings ps;
  ps.multigrid.tail_cells = tail_cells;
  ps.one_kernel = one_kernel;
  ps.tolerance = 1e-10;
  ps.check_every = 1;
  ps.preconditioner = pc;
  SloshSolver<Space> solver(g, {1000, 0}, ps, TimeStepSettings{});
  impulsive_step(solver, g);
  auto p =
      Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().pressure_solve.pressure);
  return {solver.last_step().pressure_iterations,
          std::vector<double>(p.data(), p.data() + p.size())};
}
} // namespace

TEMPLATE_TEST_CASE("multigrid PCG iterations do not grow with the grid", "[slosh][pressure]",
                   SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  SECTION("2-D") {
    const int coarse =
        impulsive_solve<Space>({1, 1, 40, 24, 0.1, 1.0, 0.6}, Preconditioner::multigrid).first;
    const int fine =
        impulsive_solve<Space>({1, 1, 160, 96, 0.1, 1.0, 0.6}, Preconditioner::multigrid).first;
    const int jacobi_coarse =
        impulsive_solve<Space>({1, 1, 40, 24, 0.1, 1.0, 0.6}, Preconditioner::jacobi).first;
    const int jacobi_fine =
        impulsive_solve<Space>({1, 1, 160, 96, 0.1, 1.0, 0.6}, Preconditioner::jacobi).first;
    INFO("multigrid: " << coarse << " -> " << fine << " iterations; Jacobi: " << jacobi_coarse
                       << " -> " << jacobi_fine);
    CHECK(fine <= coarse + 2);
    CHECK(fine <= 12);
    CHECK(jacobi_fine > 2 * jacobi_coarse); // the baseline does grow (about linearly in 1/h)
  }
  SECTION("3-D") {
    const int coarse =
        impulsive_solve<Space>({1, 8, 8, 6, 1.0, 1.0, 0.6}, Preconditioner::multigrid).first;
    const int fine =
        impulsive_solve<Space>({1, 32, 32, 24, 1.0, 1.0, 0.6}, Preconditioner::multigrid).first;
    INFO("multigrid: " << coarse << " -> " << fine << " iterations");
    CHECK(fine <= coarse + 2);
    CHECK(fine <= 12);
  }
}

TEMPLATE_TEST_CASE("multigrid and Jacobi preconditioning give the same pressure",
                   "[slosh][pressure]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  const GridShape g{2, 10, 12, 9, 1.0, 0.8, 0.6};
  const auto [n_mg, p_mg] = impulsive_solve<Space>(g, Preconditioner::multigrid);
  const auto [n_j, p_j] = impulsive_solve<Space>(g, Preconditioner::jacobi);
  double pmax = 0, diff = 0;
  for (std::size_t n = 0; n < p_mg.size(); ++n) {
    pmax = std::max(pmax, std::abs(p_j[n]));
    diff = std::max(diff, std::abs(p_mg[n] - p_j[n]));
  }
  INFO("iterations: multigrid " << n_mg << ", Jacobi " << n_j << "; max difference "
                                << diff / pmax);
  // Both stop at an RMS of dt div u of tol = 1e-10. The pressure error that leaves is about
  // rho L^2 tol / (pi^2 dt^2) (the inverse Laplacian's norm ~ L^2/pi^2): 9e-4 Pa here, 3e-7 of
  // the largest pressure; the bound below is that estimate with a factor ~3 margin.
  CHECK(diff < 1e-6 * pmax);
  CHECK(n_mg < n_j);
}

TEMPLATE_TEST_CASE("the V-cycle's small levels in one launch compute what their launches do",
                   "[slosh][pressure]", SHIPSLOSH_TEST_SPACES) {
  // mg::tail_cycle runs the levels of at most tail_cells cells per tank serially per tank:
  // red-black cells of one colour are independent and the rest is pointwise, so the pressure and
  // the iteration count must be bit for bit those of the separate launches (tail_cells 0), for a
  // batch of 2-D and of 3-D tanks, and with the whole hierarchy in the tail.
  using Space = TestType;
  for (const GridShape& g :
       {GridShape{3, 1, 60, 36, 0.1, 1.0, 0.6}, GridShape{2, 16, 12, 10, 1.0, 0.8, 0.6}}) {
    const auto launched = impulsive_solve<Space>(g, Preconditioner::multigrid, 0, false);
    for (long tail : {1024L, 100000L}) {
      const auto in_one = impulsive_solve<Space>(g, Preconditioner::multigrid, tail, false);
      CHECK(in_one.first == launched.first);
      CHECK(in_one.second == launched.second);
    }
  }
}

TEMPLATE_TEST_CASE("the one-kernel multigrid PCG solves what the launched one does",
                   "[slosh][pressure]", SHIPSLOSH_TEST_SPACES) {
  // The same iteration in one team kernel per solve: only the order of the dot products' sums
  // differs, so the iteration count is the same and the pressure agrees to round-off (measured
  // at most 3e-16 of the largest pressure; bound 1e-12, the size of a few ulps amplified by the
  // 8 iterations), for a batch of 2-D and of 3-D tanks and any tail size.
  using Space = TestType;
  for (const GridShape& g :
       {GridShape{3, 1, 60, 36, 0.1, 1.0, 0.6}, GridShape{2, 16, 12, 10, 1.0, 0.8, 0.6}}) {
    const auto launched = impulsive_solve<Space>(g, Preconditioner::multigrid, 1024, false);
    for (long tail : {0L, 1024L, 100000L}) {
      const auto fused = impulsive_solve<Space>(g, Preconditioner::multigrid, tail, true);
      double pmax = 0, diff = 0;
      for (std::size_t n = 0; n < fused.second.size(); ++n) {
        pmax = std::max(pmax, std::abs(launched.second[n]));
        diff = std::max(diff, std::abs(fused.second[n] - launched.second[n]));
      }
      INFO("tail " << tail << ": iterations " << fused.first << " (launched " << launched.first
                   << "), largest difference " << diff / pmax << " of the largest pressure");
      CHECK(fused.first == launched.first);
      CHECK(diff <= 1e-12 * pmax);
    }
  }
}

TEMPLATE_TEST_CASE("the deflated solve creates no volume, whatever its tolerance",
                   "[slosh][pressure]", SHIPSLOSH_TEST_SPACES) {
  // The split transport changes the liquid volume by dt times the divergence summed over the
  // liquid cells. The solve is deflated by the liquid indicator, so that sum is zero to round-off
  // whatever the tolerance leaves of the divergence itself. Stopped at a loose tolerance (1e-5 on
  // the RMS of dt div u), the RMS is up to that and the sum, relative to the cells' count, must
  // be some ten orders smaller (bound 1e-14: a few ulps of the summands, which are O(1) in the
  // units of r = -div u); for each preconditioner and both forms of the multigrid solve, a
  // batch of 2-D and of 3-D tanks.
  using Space = TestType;
  struct Variant {
    Preconditioner pc;
    bool one_kernel;
  };
  for (const GridShape& g :
       {GridShape{2, 1, 60, 36, 0.1, 1.0, 0.6}, GridShape{2, 16, 12, 10, 1.0, 0.8, 0.6}}) {
    for (const Variant v :
         {Variant{Preconditioner::multigrid, true}, Variant{Preconditioner::multigrid, false},
          Variant{Preconditioner::jacobi, false}}) {
      PressureSolverSettings ps;
      ps.tolerance = 1e-5;
      ps.check_every = 1;
      ps.preconditioner = v.pc;
      ps.one_kernel = v.one_kernel;
      SloshSolver<Space> solver(g, {1000, 0}, ps, TimeStepSettings{});
      impulsive_step(solver, g);
      const double dt = impulsive_dt;
      const auto& s = solver.fields();
      auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.u);
      auto w = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.w);
      auto vv = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.v);
      auto liquid = Kokkos::create_mirror_view_and_copy(HostSpace(), s.surface.liquid);
      for (int b = 0; b < g.nb; ++b) {
        double sum = 0, sum2 = 0;
        long n = 0;
        for (int i = 1; i <= g.nx; ++i)
          for (int j = 1; j <= g.ny; ++j)
            for (int k = 1; k <= g.nz; ++k) {
              if (!liquid(b, i, j, k))
                continue;
              const double div = (u(b, i, j, k) - u(b, i - 1, j, k)) / g.dx() +
                                 (vv(b, i, j, k) - vv(b, i, j - 1, k)) / g.dy() +
                                 (w(b, i, j, k) - w(b, i, j, k - 1)) / g.dz();
              sum += dt * div;
              sum2 += dt * dt * div * div;
              ++n;
            }
        const double rms = std::sqrt(sum2 / n), mean = sum / n;
        INFO("tank " << b << " of " << g.nx << "x" << g.ny << "x" << g.nz << ", preconditioner "
                     << (v.pc == Preconditioner::multigrid ? "multigrid" : "Jacobi")
                     << (v.one_kernel ? " (one kernel)" : "") << ": "
                     << solver.last_step().pressure_iterations << " iterations, RMS dt div u "
                     << rms << ", mean " << mean);
        CHECK(rms <= ps.tolerance);
        CHECK(rms > 1e-9); // the tolerance did leave a divergence (the test is not vacuous)
        CHECK(std::abs(mean) < 1e-14);
      }
    }
  }
}

TEST_CASE("the solve's start extrapolates the last pressures exactly to their order",
          "[slosh][pressure]") {
  // Lagrange weights through the last three pressures at unequal intervals: exact for a quadratic
  // in time (and so for lower orders); with the oldest interval unknown, exact for a line; with
  // no interval, the last pressure. The weights of a start always sum to one (a constant stays).
  const double t1 = 2.0e-3, t0 = 1.3e-3, ahead = 2.6e-3;
  auto p = [](double t) { return 4.0 - 3.0 * t + 5.0e5 * t * t; };
  const PressureStart q = PressureStart::extrapolated(ahead, t1, t0);
  CHECK(std::abs(q.last * p(0) + q.before * p(-t1) + q.before2 * p(-t1 - t0) - p(ahead)) < 1e-13);
  CHECK(std::abs(q.last + q.before + q.before2 - 1) < 1e-14);
  auto line = [](double t) { return 4.0 - 3.0e2 * t; };
  CHECK(std::abs(q.linear_last * line(0) + q.linear_before * line(-t1) - line(ahead)) < 1e-13);
  const PressureStart l = PressureStart::extrapolated(ahead, t1, 0);
  CHECK(l.before2 == 0);
  CHECK(std::abs(l.last * line(0) + l.before * line(-t1) - line(ahead)) < 1e-13);
  const PressureStart none = PressureStart::extrapolated(ahead, 0, t0);
  CHECK((none.last == 1 && none.before == 0 && none.before2 == 0 && none.linear_last == 1 &&
         none.linear_before == 0));
  const PressureStart uniform = PressureStart::extrapolated(1.0, 1.0, 1.0);
  CHECK((uniform.last == 3 && uniform.before == -3 && uniform.before2 == 1));
}

namespace {
// A batch sloshing under a lateral forcing near its first mode (as bench_slosh_core's tanks),
// with the multigrid coarse levels rebuilt every `rebuild_every` solves.
template <class Space> struct ForcedBatch {
  GridShape g;
  SloshSolver<Space> solver;
  double t = 0;

  ForcedBatch(const GridShape& shape, int rebuild_every)
      : g(shape), solver(shape, {1000, 0}, settings(rebuild_every), TimeStepSettings{}) {
    solver.fill(std::vector<double>(g.nb, 0.5 * g.lz), std::vector<TankKinematics>(g.nb));
  }
  static PressureSolverSettings settings(int rebuild_every) {
    PressureSolverSettings ps;
    ps.tolerance = 1e-10;
    ps.multigrid.rebuild_every = rebuild_every;
    return ps;
  }
  // Outer steps of 5 ms; each tank forced at its own amplitude.
  void advance(int steps) {
    const double k1 = M_PI / g.ly, omega = std::sqrt(9.81 * k1 * std::tanh(k1 * 0.5 * g.lz));
    const auto kinematics = [&](double time, std::vector<TankKinematics>& out) {
      out.assign(g.nb, TankKinematics{});
      for (int b = 0; b < g.nb; ++b)
        out[b].apparent_gravity[1] = -0.05 * (1 + b) * 9.81 * std::sin(omega * time);
    };
    for (int n = 0; n < steps; ++n, t += 5e-3)
      solver.advance(t, 5e-3, kinematics);
  }
  std::vector<double> pressure() const {
    auto p =
        Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().pressure_solve.pressure);
    return std::vector<double>(p.data(), p.data() + p.size());
  }
};
} // namespace

TEMPLATE_TEST_CASE(
    "coarse levels kept over several solves reach the same tolerance in no more iterations",
    "[slosh][pressure]", SHIPSLOSH_TEST_SPACES) {
  // Between rebuilds the V-cycle's coarse levels are those of an earlier operator: a fixed
  // symmetric positive definite preconditioner still, so every solve stops at the tolerance
  // (advance throws otherwise) and the flow is the same to what that tolerance leaves. Rebuilt
  // every 8 solves, a batch of 2-D and of 3-D tanks sloshing near resonance takes no more
  // iterations in all than when rebuilt for every solve (measured over 60 solves: 296 against
  // 307 in 2-D, 193 against 193 in 3-D; bound 5 % more), builds its hierarchy for at most a
  // quarter of the solves (measured 9 of 60), and its pressure agrees with the other run's to
  // 1e-6 of the largest (the bound of the Jacobi comparison above, as both stop at the same
  // tolerance; measured 2-3e-9).
  using Space = TestType;
  for (const GridShape& g :
       {GridShape{2, 1, 60, 36, 0.1, 1.0, 0.6}, GridShape{2, 16, 12, 10, 1.0, 0.8, 0.6}}) {
    ForcedBatch<Space> every(g, 1), kept(g, 8);
    every.advance(60);
    kept.advance(60);
    const long solves = kept.solver.total_steps();
    REQUIRE(every.solver.total_steps() == solves);
    const long iterations_every = every.solver.total_pressure_iterations();
    const long iterations_kept = kept.solver.total_pressure_iterations();
    const std::vector<double> p_every = every.pressure(), p_kept = kept.pressure();
    double pmax = 0, diff = 0;
    for (std::size_t n = 0; n < p_every.size(); ++n) {
      pmax = std::max(pmax, std::abs(p_every[n]));
      diff = std::max(diff, std::abs(p_kept[n] - p_every[n]));
    }
    INFO(g.nx << "x" << g.ny << "x" << g.nz << ": " << solves << " solves; iterations "
              << iterations_every << " rebuilt every solve, " << iterations_kept << " kept ("
              << kept.solver.preconditioner_rebuilds() << " rebuilds); pressure difference "
              << diff / pmax << " of the largest");
    CHECK(every.solver.preconditioner_rebuilds() == solves);
    CHECK(kept.solver.preconditioner_rebuilds() <= solves / 4);
    CHECK(double(iterations_kept) <= 1.05 * double(iterations_every));
    CHECK(diff <= 1e-6 * pmax);
  }
}

TEMPLATE_TEST_CASE(
    "a saved state carries the coarse levels so that a restored run continues bit for bit",
    "[slosh][pressure][resume]", SHIPSLOSH_TEST_SPACES) {
  // save_state keeps the multigrid hierarchy and its place in the rebuild cycle, so a solver
  // restored from it preconditions every later solve as the saved one does: the same pressures
  // to the bit. A state without them (a checkpoint from before) rebuilds at its next solve.
  using Space = TestType;
  for (const GridShape& g :
       {GridShape{2, 1, 60, 36, 0.1, 1.0, 0.6}, GridShape{2, 16, 12, 10, 1.0, 0.8, 0.6}}) {
    ForcedBatch<Space> original(g, 8), resumed(g, 8), without(g, 8);
    original.advance(13); // in the middle of a rebuild cycle
    const SloshState saved = original.solver.save_state();
    REQUIRE(!saved.preconditioner.empty());
    resumed.solver.restore_state(saved);
    resumed.t = original.t;
    SloshState bare = saved;
    bare.preconditioner.clear();
    without.solver.restore_state(bare);
    without.t = original.t;
    original.advance(10);
    resumed.advance(10);
    without.advance(10);
    CHECK(resumed.pressure() == original.pressure());
    CHECK(resumed.solver.total_pressure_iterations() ==
          original.solver.total_pressure_iterations());
    // Rebuilt at once, the other differs, within what the tolerance leaves.
    const std::vector<double> p = original.pressure(), q = without.pressure();
    double pmax = 0, diff = 0;
    for (std::size_t n = 0; n < p.size(); ++n) {
      pmax = std::max(pmax, std::abs(p[n]));
      diff = std::max(diff, std::abs(q[n] - p[n]));
    }
    INFO("rebuilt on restore: pressure difference " << diff / pmax << " of the largest");
    CHECK(diff > 0);
    CHECK(diff <= 1e-6 * pmax);
    // The hierarchy of another grid is refused.
    ForcedBatch<Space> other(GridShape{g.nb, g.nx, g.ny + 2, g.nz, g.lx, g.ly, g.lz}, 8);
    other.advance(1);
    SloshState mixed = other.solver.save_state();
    mixed.preconditioner = saved.preconditioner;
    CHECK_THROWS_AS(other.solver.restore_state(mixed), std::invalid_argument);
  }
}
