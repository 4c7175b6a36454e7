// The GPU's loop pattern (one thread per face or cell) computes what the CPU's (a thread per
// column) does: run on the CPU spaces with the pattern switched (grid.hpp, cpu_loop_pattern),
// every field of a sloshing run is the same to the bit after hundreds of adaptive sub-steps, and
// the loads on the tanks (sums in another order) to round-off.
// The per-cell kernels compute each value from the same operands in the same order as the
// column kernels (which only carry along k what the next cell would compute again), and the
// one-kernel solve is the same code in both, so any difference is a defect of one of them.
// The launched solve's sums per tank add in another order on a GPU (blocks of cells): they
// agree to round-off.
#include "host/tank/section.hpp"
#include "kernels/slosh/batch_reduce.hpp"
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

using namespace shipslosh;
using namespace shipslosh::slosh;

namespace {

// A run's problem: the grid, the liquid, what is in the tanks, how they move.
struct Setup {
  std::string name;
  GridShape shape;
  FluidParameters fluid{1000, 0};
  Advection advection = Advection::tvd;
  double filling = 0.5;
  bool chamfered = false;
  std::vector<FacePatch> members;
  double duration = 1.0;
  bool one_kernel = true; // the pressure solve's form (PressureSolverSettings::one_kernel)
  double tolerance = PressureSolverSettings{}.tolerance;
  double fixed_dt = 0; // > 0: sub-steps of this length (none of the CFL limit's thresholds)
};

// The state at the end, copied to the host: each field flattened.
struct EndState {
  std::vector<double> u, v, w, fraction, pressure;
  std::vector<TankLoads> loads;
  long steps = 0;
};

template <class View> std::vector<double> flattened(const View& field) {
  const auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), field);
  return std::vector<double>(host.data(), host.data() + host.size());
}

template <class Space> EndState end_state(SloshSolver<Space>& solver) {
  const auto& f = solver.fields();
  return {flattened(f.flow.u),
          flattened(f.flow.v),
          flattened(f.flow.w),
          flattened(f.surface.fraction),
          flattened(f.pressure_solve.pressure),
          solver.loads(),
          solver.total_steps()};
}

// Roll, sway and heave at different frequencies and amplitudes per tank, so that the tanks of
// a batch take different sub-steps and sit launches out.
TankKinematics moving(int tank, double t) {
  const double scale = 1 + 0.5 * tank;
  const double roll_rate = scale * 0.6 * std::cos(4.0 * t), roll = scale * 0.15 * std::sin(4.0 * t);
  TankKinematics k;
  k.apparent_gravity = {1.5 * std::sin(5.0 * t), 9.81 * std::sin(roll) + scale * std::sin(6.0 * t),
                        -9.81 * std::cos(roll) + 0.8 * std::sin(9.0 * t)};
  k.angular_velocity = {roll_rate, 0, 0.1 * std::sin(3.0 * t)};
  k.angular_acceleration = {-4.0 * scale * 0.6 * std::sin(4.0 * t), 0, 0.3 * std::cos(3.0 * t)};
  k.origin_from_reference = {0.2, 0.3 * tank, -0.4};
  return k;
}

template <class Space> EndState run(const Setup& s, CpuLoopPattern pattern) {
  cpu_loop_pattern() = pattern;
  TimeStepSettings ts;
  ts.advection = s.advection;
  PressureSolverSettings ps;
  ps.one_kernel = s.one_kernel;
  ps.tolerance = s.tolerance;
  SloshSolver<Space> solver(s.shape, s.fluid, ps, ts);
  if (s.chamfered) {
    tank::TankSection section;
    section.breadth = s.shape.ly;
    section.height = s.shape.lz;
    section.lower = {0.17 * s.shape.ly, 0.13 * s.shape.lz};
    section.upper = {0.11 * s.shape.ly, 0.19 * s.shape.lz};
    std::vector<CutGeometry> cut;
    for (int b = 0; b < s.shape.nb; ++b)
      cut.push_back(tank::cut_geometry(section, s.shape.ny, s.shape.nz, b));
    solver.set_cut_cells(cut);
  }
  if (!s.members.empty())
    solver.set_face_patches(s.members);
  std::vector<TankKinematics> start(s.shape.nb);
  for (int b = 0; b < s.shape.nb; ++b)
    start[b] = moving(b, 0);
  solver.fill(std::vector<double>(s.shape.nb, s.filling * s.shape.lz), start);
  if (s.fixed_dt > 0) {
    std::vector<TankKinematics> kin(s.shape.nb);
    for (double t = 0; t < s.duration - 1e-9; t += s.fixed_dt) {
      for (int b = 0; b < s.shape.nb; ++b)
        kin[b] = moving(b, t);
      solver.upload_kinematics(kin);
      solver.step(s.fixed_dt);
    }
  } else {
    const double dt_outer = 0.02;
    for (double t = 0; t < s.duration - 1e-9; t += dt_outer)
      solver.advance(t, dt_outer, moving);
  }
  cpu_loop_pattern() = CpuLoopPattern::columns;
  return end_state(solver);
}

// Whether two arrays hold the same bits (NaN included), and where they first differ.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b, long& first) {
  first = -1;
  if (a.size() != b.size())
    return false;
  for (std::size_t n = 0; n < a.size(); ++n)
    if (std::memcmp(&a[n], &b[n], sizeof(double)) != 0) {
      first = long(n);
      return false;
    }
  return true;
}

} // namespace

TEMPLATE_TEST_CASE("the GPU's loop pattern computes what the CPU's does, to the bit",
                   "[slosh][backends][loops]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  if (CellLoop<Space>::thread_per_cell || !cpu_runs_gpu_pattern) {
    SUCCEED("this space runs one pattern only in this build (grid.hpp, cpu_runs_gpu_pattern)");
    return;
  }
  // A batch of two 3-D tanks with a vertical baffle, each tank in its own motion; a 2-D tank
  // along x, viscous, with first-order advection; and chamfered tanks (cut cells, merged small
  // cells), 2-D and 3-D.
  const auto setup = [](const char* name, GridShape shape, double filling, bool chamfered) {
    Setup s;
    s.name = name;
    s.shape = shape;
    s.filling = filling;
    s.chamfered = chamfered;
    return s;
  };
  std::vector<Setup> setups{
      setup("3-D batch with a baffle", {2, 10, 12, 9, 0.8, 1.0, 0.6}, 0.5, false),
      setup("2-D along x, viscous, first-order", {1, 40, 1, 20, 1.0, 0.1, 0.5}, 0.4, false),
      setup("2-D chamfered", {1, 1, 40, 30, 0.05, 1.0, 0.75}, 0.3, true),
      setup("3-D chamfered batch", {2, 5, 16, 12, 0.5, 1.0, 0.75}, 0.7, true)};
  for (int b = 0; b < 2; ++b) {
    FacePatch baffle;
    baffle.tank = b;
    baffle.axis = 1;
    baffle.face = 6; // the y face between cells 6 and 7
    baffle.lo = {1, 6, 1};
    baffle.hi = {10, 6, 4};
    setups[0].members.push_back(baffle);
  }
  setups[1].fluid.viscosity = 1e-3;
  setups[1].advection = Advection::upwind;
  setups[3].duration = 0.6;
  for (const auto& s : setups) {
    INFO(s.name);
    const EndState columns = run<Space>(s, CpuLoopPattern::columns);
    const EndState cells = run<Space>(s, CpuLoopPattern::thread_per_cell);
    CHECK(columns.steps == cells.steps);
    CHECK(columns.steps > 50); // the run did move
    long first = -1;
    CHECK(same_bits(columns.u, cells.u, first));
    INFO("first difference in u at " << first);
    CHECK(same_bits(columns.v, cells.v, first));
    CHECK(same_bits(columns.w, cells.w, first));
    CHECK(same_bits(columns.fraction, cells.fraction, first));
    CHECK(same_bits(columns.pressure, cells.pressure, first));
    // The loads are sums, which the GPU's pattern adds cell by cell in blocks (the column's
    // closed forms along k term by term): equal to round-off of the liquid's weight, and of its
    // weight times the tank's size for the moments (measured: 8e-16 at most; 1e-13 is a few
    // thousand terms' ulps).
    for (int b = 0; b < s.shape.nb; ++b) {
      const TankLoads &by_column = columns.loads[b], &by_cell = cells.loads[b];
      const double weight = s.fluid.density * 9.81 * by_column.volume;
      const double size = std::max({s.shape.lx, s.shape.ly, s.shape.lz});
      INFO("tank " << b << ", weight " << weight << " N");
      CHECK(by_column.volume > 0);
      CHECK(std::abs(by_cell.volume - by_column.volume) <= 1e-13 * by_column.volume);
      for (int c = 0; c < 3; ++c) {
        INFO("component " << c << ": force " << by_column.force[c] << " and " << by_cell.force[c]
                          << " N, moment " << by_column.moment[c] << " and " << by_cell.moment[c]
                          << " N m");
        CHECK(std::abs(by_cell.force[c] - by_column.force[c]) <= 1e-13 * weight);
        CHECK(std::abs(by_cell.moment[c] - by_column.moment[c]) <= 1e-13 * weight * size);
        CHECK(std::abs(by_cell.centroid[c] - by_column.centroid[c]) <= 1e-13 * size);
      }
    }
    // Both patterns moved the liquid: the surface is not where it started.
    double largest_speed = 0;
    for (double x : columns.v)
      largest_speed = std::max(largest_speed, std::abs(x));
    for (double x : columns.u)
      largest_speed = std::max(largest_speed, std::abs(x));
    CHECK(largest_speed > 0.05);
  }
}

TEMPLATE_TEST_CASE("the GPU's sums per tank agree with the CPU's to round-off",
                   "[slosh][backends][loops]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  using Mem = typename Space::memory_space;
  // Five tanks of 7 x 5 x 13 cells: blocks of cells that end inside a column and inside a tank.
  const GridShape g{5, 7, 5, 13, 1.0, 1.0, 1.0};
  GridField<Mem> field("values", g.nb, g.nx + 2, g.ny + 2, g.nz + 2);
  auto host = Kokkos::create_mirror_view(field);
  std::vector<double> expected(std::size_t(g.nb) * 3, 0.0);
  for (int b = 0; b < g.nb; ++b)
    for (int i = 1; i <= g.nx; ++i)
      for (int j = 1; j <= g.ny; ++j)
        for (int k = 1; k <= g.nz; ++k) {
          const double x = std::sin(1.3 * b + 0.7 * i + 1.9 * j + 0.31 * k) + 0.25;
          host(b, i, j, k) = x;
          expected[b * 3 + 0] += x;
          expected[b * 3 + 1] += x * x;
          expected[b * 3 + 2] += 1;
        }
  Kokkos::deep_copy(field, host);
  const auto values = field;
  for (const auto pattern : {CpuLoopPattern::columns, CpuLoopPattern::thread_per_cell}) {
    cpu_loop_pattern() = pattern;
    BatchArray<Mem> sums("sums", g.nb, 3);
    Kokkos::deep_copy(sums, 42.0); // whatever was there before
    batch_cell_sum<Space>(
        "test::sums", g, 3,
        KOKKOS_LAMBDA(int b, int i, int j, int k, Real* acc) {
          const Real x = values(b, i, j, k);
          acc[0] += x;
          acc[1] += x * x;
          acc[2] += 1;
        },
        sums);
    cpu_loop_pattern() = CpuLoopPattern::columns;
    const auto got = Kokkos::create_mirror_view_and_copy(HostSpace(), sums);
    for (int b = 0; b < g.nb; ++b)
      for (int c = 0; c < 3; ++c) {
        INFO("pattern " << int(pattern) << " tank " << b << " sum " << c);
        // 455 terms of order 1: the orders of addition differ by a few ulps of the total.
        CHECK(std::abs(got(b, c) - expected[b * 3 + c]) <= 1e-13 * std::abs(expected[b * 3 + c]));
      }
  }
}

TEMPLATE_TEST_CASE("the launched pressure solve in the GPU's pattern agrees to round-off",
                   "[slosh][backends][loops]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  if (CellLoop<Space>::thread_per_cell || !cpu_runs_gpu_pattern) {
    SUCCEED("this space runs one pattern only in this build (grid.hpp, cpu_runs_gpu_pattern)");
    return;
  }
  // The form a GPU takes for a batch smaller than its multiprocessors (one_kernel_fills):
  // every kernel of the launched multigrid PCG, in both patterns, from one state of a batch in
  // motion, each solve to round-off. Over many sub-steps a round-off difference would not stay
  // one: a fraction within round-off of 1/2 flips a cell's flag, a change of the size of the
  // truncation error. Over five it does.
  const GridShape g{2, 8, 10, 8, 0.8, 1.0, 0.6};
  PressureSolverSettings ps;
  ps.one_kernel = false;
  ps.tolerance = 1e-13;
  SloshSolver<Space> sloshing(g, {1000, 0}, ps, TimeStepSettings{});
  std::vector<TankKinematics> kin(g.nb);
  for (int b = 0; b < g.nb; ++b)
    kin[b] = moving(b, 0);
  sloshing.fill(std::vector<double>(g.nb, 0.5 * g.lz), kin);
  const double t0 = 0.3;
  for (double t = 0; t < t0 - 1e-9; t += 0.02)
    sloshing.advance(t, 0.02, moving);
  const SloshState state = sloshing.save_state();
  EndState end[2];
  for (const auto pattern : {CpuLoopPattern::columns, CpuLoopPattern::thread_per_cell}) {
    SloshSolver<Space> solver(g, {1000, 0}, ps, TimeStepSettings{});
    solver.restore_state(state);
    cpu_loop_pattern() = pattern;
    for (int n = 0; n < 5; ++n) {
      for (int b = 0; b < g.nb; ++b)
        kin[b] = moving(b, t0 + n * 2e-3);
      solver.upload_kinematics(kin);
      solver.step(2e-3);
    }
    cpu_loop_pattern() = CpuLoopPattern::columns;
    end[int(pattern)] = end_state(solver);
  }
  double largest_pressure = 0, pressure_difference = 0, fraction_difference = 0;
  for (std::size_t n = 0; n < end[0].pressure.size(); ++n) {
    largest_pressure = std::max(largest_pressure, std::abs(end[0].pressure[n]));
    pressure_difference =
        std::max(pressure_difference, std::abs(end[0].pressure[n] - end[1].pressure[n]));
    fraction_difference =
        std::max(fraction_difference, std::abs(end[0].fraction[n] - end[1].fraction[n]));
  }
  INFO("largest pressure " << largest_pressure << " Pa, difference " << pressure_difference
                           << " Pa; fraction difference " << fraction_difference);
  CHECK(largest_pressure > 1000);
  // Sums of some 500 terms in another order, through solves of a few dozen iterations.
  CHECK(fraction_difference < 1e-12);
  CHECK(pressure_difference < 1e-11 * largest_pressure);
}
