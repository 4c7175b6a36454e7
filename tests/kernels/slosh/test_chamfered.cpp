// Chamfered (prismatic) tanks in the sloshing core, with cut cells (docs/architecture.md, "Cut
// cells"; docs/validation.md, "Chamfered tanks"): liquid at rest stays at rest, with the volume
// and the wall loads of the exact section, upright and heeled; violent sloshing over the
// chamfers keeps the volume and the fraction's bounds; and the first mode's period, across the
// section (2-D) and along the tank (3-D), converges to the finite-element reference on the
// exact section (host/analysis/section_sloshing.hpp).
#include "host/analysis/section_sloshing.hpp"
#include "host/tank/section.hpp"
#include "kernels/slosh/solver.hpp"
#include "test_spaces.hpp"

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>
#include <vector>

using namespace shipslosh;
using namespace shipslosh::slosh;

namespace {

constexpr double rho = 1000, grav = 9.81;

// A section whose chamfers are not at 45 degrees and end off every grid line used here.
tank::TankSection odd_section() {
  tank::TankSection s;
  s.breadth = 1.0;
  s.height = 0.6;
  s.lower = {0.17, 0.13};
  s.upper = {0.11, 0.19};
  return s;
}

template <class Space>
SloshSolver<Space> chamfered_solver(const tank::TankSection& section, int nx, double lx, int ny,
                                    int nz, const TimeStepSettings& ts,
                                    PressureSolverSettings ps = {}) {
  const GridShape g{1, nx, ny, nz, lx, section.breadth, section.height};
  SloshSolver<Space> solver(g, {rho, 0}, ps, ts);
  solver.set_cut_cells({tank::cut_geometry(section, ny, nz, 0)});
  return solver;
}

double largest_speed(const SloshFields<typename HostSpace::memory_space>& s, const GridShape& g) {
  double umax = 0;
  for (int i = 0; i <= g.nx; ++i)
    for (int j = 0; j <= g.ny; ++j)
      for (int k = 0; k <= g.nz; ++k) {
        umax = std::max({umax, std::abs(s.flow.u(0, i, j, k)), std::abs(s.flow.v(0, i, j, k)),
                         std::abs(s.flow.w(0, i, j, k))});
      }
  return umax;
}

template <class Space> double largest_speed(const SloshSolver<Space>& solver) {
  const auto& s = solver.fields();
  SloshFields<typename HostSpace::memory_space> h;
  h.flow.u = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.u);
  h.flow.v = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.v);
  h.flow.w = Kokkos::create_mirror_view_and_copy(HostSpace(), s.flow.w);
  return largest_speed(h, solver.shape());
}

} // namespace

TEMPLATE_TEST_CASE("a chamfered tank at rest stays at rest with the exact section's volume and "
                   "weight",
                   "[slosh][chamfers][rest]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  // 2-D and 3-D, the surface among the lower chamfers' cut cells (small merged ones included),
  // on the vertical walls and across the upper chamfers; the odd section on grids whose lines
  // miss the chamfers' ends, and sloshingTank3D's section at 1:40 (45-degree chamfers) on a grid
  // whose cells the chamfers halve and on one they cut anywhere.
  tank::TankSection lng;
  lng.breadth = 1.0;
  lng.height = 0.75;
  lng.lower = {0.125, 0.125};
  lng.upper = {0.25, 0.25};
  struct Setup {
    tank::TankSection section;
    int nx, ny, nz;
    double depth;
  };
  const tank::TankSection odd = odd_section();
  for (const Setup& s :
       {Setup{odd, 1, 50, 36, 0.3}, Setup{odd, 1, 37, 29, 0.08}, Setup{odd, 1, 37, 29, 0.47},
        Setup{odd, 4, 23, 17, 0.3}, Setup{odd, 3, 41, 31, 0.5}, Setup{odd, 1, 61, 43, 0.05},
        Setup{lng, 1, 40, 30, 0.06}, Setup{lng, 1, 53, 41, 0.06}, Setup{lng, 1, 53, 41, 0.62},
        Setup{lng, 2, 40, 30, 0.3}, Setup{odd, 1, 50, 30, 0.505}, Setup{odd, 1, 100, 60, 0.507}}) {
    const tank::TankSection& section = s.section;
    TimeStepSettings ts;
    ts.max_dt = 2e-3;
    PressureSolverSettings ps;
    ps.tolerance = 1e-12;
    const double lx = s.nx == 1 ? 0.1 : 0.4;
    SloshSolver<Space> solver = chamfered_solver<Space>(section, s.nx, lx, s.ny, s.nz, ts, ps);
    std::vector<TankKinematics> kin(1);
    solver.fill({s.depth}, kin);
    const auto start = solver.loads()[0];
    const double exact_area = tank::still_liquid(section, s.depth, 0, -grav).area;
    const double exact_volume = exact_area * lx;
    INFO(s.nx << "x" << s.ny << "x" << s.nz << ", depth " << s.depth << " m: volume "
              << start.volume << " against " << exact_volume);
    CHECK(std::abs(start.volume - exact_volume) < 1e-12 * exact_volume);
    for (int n = 0; n < 300; ++n)
      solver.step(2e-3);
    const auto end = solver.loads()[0];
    const double weight = rho * grav * exact_volume;
    INFO("max |u| " << largest_speed(solver) << " m/s; force (" << end.force[0] << ", "
                    << end.force[1] << ", " << end.force[2] << ") N against -" << weight);
    CHECK(largest_speed(solver) < 1e-10);
    CHECK(std::abs(end.volume - start.volume) < 1e-12 * exact_volume);
    // The walls, the chamfers included, hold exactly the liquid's weight.
    CHECK(std::abs(end.force[2] + weight) < 1e-10 * weight);
    CHECK(std::abs(end.force[1]) < 1e-10 * weight);
    CHECK(std::abs(end.force[0]) < 1e-10 * weight);
    // Symmetric port and starboard: no roll moment about the bottom's centre.
    CHECK(std::abs(end.moment[0]) < 1e-10 * weight * section.breadth);
  }
}

TEMPLATE_TEST_CASE("a heeled chamfered tank holds its liquid's weight and the exact centroid's "
                   "moment",
                   "[slosh][chamfers][static]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  // Held for 1 s under a constant heel with the surface level in the apparent-gravity direction,
  // as the rectangular tank of test_static_and_filled: the mean loads against the exact
  // section's liquid (host/tank/section.hpp, still_liquid), relative to its weight.
  const tank::TankSection section = odd_section();
  // The surface meets only the vertical walls. At this heel and these grids the column-flat
  // fill is an exact discrete equilibrium of a rectangular tank (test_static_and_filled); at
  // others its staircase surface starts small currents in a rectangular tank too.
  const double depth = 0.3, phi = 0.05;
  double previous_error = 0;
  for (const auto& [ny, nz] : {std::pair{80, 48}, std::pair{160, 96}}) {
    TimeStepSettings ts;
    ts.max_dt = 2e-3;
    SloshSolver<Space> solver = chamfered_solver<Space>(section, 1, 0.1, ny, nz, ts);
    const GridShape g = solver.shape();
    std::vector<TankKinematics> kin(1);
    kin[0].apparent_gravity = {0, grav * std::sin(phi), -grav * std::cos(phi)};
    std::vector<double> columns(ny);
    std::vector<ProbeCell> probes;
    for (int j = 1; j <= ny; ++j) {
      columns[j - 1] = depth + std::tan(phi) * g.yc(j);
      probes.push_back({0, 1, j, 1});
    }
    solver.fill_columns(columns, kin);
    solver.set_probes(probes, {});
    auto constant = [&](double, std::vector<TankKinematics>& out) { out = kin; };
    double fsum[3] = {0, 0, 0}, msum = 0;
    const int samples = 200;
    for (int n = 0; n < samples; ++n) {
      solver.advance(n * 0.005, 0.005, constant);
      const auto l = solver.loads()[0];
      for (int c = 0; c < 3; ++c)
        fsum[c] += l.force[c] / samples;
      msum += l.moment[0] / samples;
    }
    std::vector<double> wave, pressure;
    solver.read_probes(wave, pressure);
    double departure = 0;
    for (int j = 0; j < ny; ++j)
      departure = std::max(departure, std::abs(wave[j] - columns[j]));
    const auto l = solver.loads()[0];
    const tank::StillLiquid exact =
        tank::still_liquid(section, depth, kin[0].apparent_gravity[1], kin[0].apparent_gravity[2]);
    const double volume = exact.area * g.lx, weight = rho * grav * volume;
    const double fy = rho * volume * kin[0].apparent_gravity[1];
    const double fz = rho * volume * kin[0].apparent_gravity[2];
    // The moment about the bottom's centre of the weight at the exact centroid.
    const double mx = exact.centroid.y * fz - exact.centroid.z * fy;
    const double moment_error = std::abs(msum - mx) / (weight * 0.5 * section.breadth);
    std::printf("chamfered heel %dx%d: volume %+.2e, Fy %+.2e, Fz %+.2e, Mx %+.2e (per l/2), "
                "surface departure %.1e m\n",
                ny, nz, l.volume / volume - 1, (fsum[1] - fy) / weight, (fsum[2] - fz) / weight,
                moment_error, departure);
    // Column by column the fill is the exact section's liquid (the tilted surface lies in whole
    // cells), and the discrete hydrostatic state is an equilibrium: the surface does not move.
    CHECK(std::abs(l.volume / volume - 1) < 1e-12);
    CHECK(departure < 1e-12);
    CHECK(std::abs(fsum[1] - fy) < 1e-10 * weight);
    CHECK(std::abs(fsum[2] - fz) < 1e-10 * weight);
    // The moment keeps the surface cells' O(h^2) error of where their liquid sits, as in a
    // rectangular tank (test_static_and_filled), and converges at that order.
    CHECK(moment_error < 1e-5);
    if (previous_error > 0)
      CHECK(moment_error < 0.35 * previous_error);
    previous_error = moment_error;
  }
}

namespace {

// The period of a free decay from a mode's own surface shape, the elevation projected on that
// shape: eta = amplitude cos(kx x) psi(y), x from the tank's end wall (kx = 0: the section's own
// mode, uniform along x), on nx x ny x nz cells of a tank of length lx. The mean zero up-crossing
// interval over 3.3 periods.
template <class Space>
double decay_period(const tank::TankSection& section, const analysis::SectionMode& mode,
                    double depth, double amplitude, int nx, double lx, int ny, int nz, double kx) {
  const double period1 = 2 * M_PI / mode.frequency;
  TimeStepSettings ts;
  ts.max_dt = period1 / 400;
  SloshSolver<Space> solver = chamfered_solver<Space>(section, nx, lx, ny, nz, ts);
  const GridShape g = solver.shape();
  std::vector<double> columns(nx * ny), weight(nx * ny);
  std::vector<ProbeCell> probes;
  for (int i = 1; i <= nx; ++i) {
    // The cell's mean of cos(kx x), exactly.
    const double x0 = (i - 1) * g.dx(), x1 = i * g.dx();
    const double along = kx > 0 ? (std::sin(kx * x1) - std::sin(kx * x0)) / (kx * g.dx()) : 1.0;
    for (int j = 1; j <= ny; ++j) {
      // The column's mean of the mode shape (Simpson over the column).
      const double y0 = g.yf(j - 1), y1 = g.yf(j);
      const double across =
          (mode.elevation_at(y0) + 4 * mode.elevation_at(0.5 * (y0 + y1)) + mode.elevation_at(y1)) /
          6;
      const int c = (i - 1) * ny + (j - 1);
      columns[c] = depth + amplitude * along * across;
      weight[c] = along * across * g.dx() * g.dy();
      probes.push_back({0, i, j, 1});
    }
  }
  std::vector<TankKinematics> kin(1);
  solver.fill_columns(columns, kin);
  solver.set_probes(probes, {});
  auto still = [](double, std::vector<TankKinematics>& out) { out.assign(1, TankKinematics{}); };
  const double dt_out = period1 / 200;
  std::vector<double> wave, pressure, ups;
  double previous = amplitude, t = 0;
  while (t < 3.3 * period1) {
    solver.advance(t, dt_out, still);
    t += dt_out;
    solver.read_probes(wave, pressure);
    double eta = 0;
    for (std::size_t c = 0; c < columns.size(); ++c)
      eta += weight[c] * (wave[c] - depth);
    if (previous < 0 && eta >= 0)
      ups.push_back(t - dt_out * eta / (eta - previous));
    previous = eta;
  }
  REQUIRE(ups.size() >= 3);
  return (ups.back() - ups.front()) / double(ups.size() - 1);
}

} // namespace

TEMPLATE_TEST_CASE("a chamfered tank's first mode has the period of the exact section's",
                   "[slosh][chamfers][validation]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  // Free decay from the mode's own surface shape (the finite-element mode on the exact section,
  // 256 elements across: its frequency within 1e-5), the elevation projected on that shape; the
  // surface meets the vertical walls, the flow fills the lower chamfers' cut cells.
  const tank::TankSection section = odd_section();
  const double depth = 0.3, amplitude = 0.002;
  const auto modes = analysis::section_modes(section, depth, grav, 1, {256, 128});
  REQUIRE(modes.size() == 1);
  const double period1 = 2 * M_PI / modes[0].frequency;
  std::vector<double> errors;
  for (const auto& [ny, nz] : {std::pair{50, 30}, std::pair{100, 60}}) {
    const double period =
        decay_period<Space>(section, modes[0], depth, amplitude, 1, 0.1, ny, nz, 0);
    errors.push_back(period / period1 - 1);
    std::printf(
        "chamfered free decay %dx%d: period %.5f s, finite elements %.5f s, error %+.3f %%\n", ny,
        nz, period, period1, 100 * errors.back());
    CHECK(std::abs(errors.back()) < 0.01);
  }
  CHECK(std::abs(errors[1]) < 0.5 * std::abs(errors[0]));
}

TEMPLATE_TEST_CASE("a chamfered tank's first longitudinal mode has the period of the exact "
                   "prism's",
                   "[slosh][chamfers][validation]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  // The 3-D tank: the odd section along a length of 1.2 m, its first mode along the length,
  // phi = cos(pi x / L) psi(y, z), from the finite elements on the exact section with the
  // wavenumber pi / L (host/analysis/section_sloshing.hpp). The flow runs along x through the
  // lower chamfers' cut cells and across the section, where a rectangle's would not.
  const tank::TankSection section = odd_section();
  const double depth = 0.3, amplitude = 0.002, length = 1.2, kx = M_PI / length;
  const auto modes = analysis::section_modes(section, depth, grav, 1, {256, 128}, kx);
  REQUIRE(modes.size() == 1);
  REQUIRE_FALSE(modes[0].antisymmetric);
  const double period1 = 2 * M_PI / modes[0].frequency;
  std::vector<double> errors;
  for (const auto& [nx, ny, nz] : {std::tuple{12, 25, 15}, std::tuple{24, 50, 30}}) {
    const double period =
        decay_period<Space>(section, modes[0], depth, amplitude, nx, length, ny, nz, kx);
    errors.push_back(period / period1 - 1);
    std::printf("chamfered longitudinal free decay %dx%dx%d: period %.5f s, finite elements "
                "%.5f s, error %+.3f %%\n",
                nx, ny, nz, period, period1, 100 * errors.back());
    CHECK(std::abs(errors.back()) < 0.01);
  }
  CHECK(std::abs(errors[1]) < 0.5 * std::abs(errors[0]));
}

TEMPLATE_TEST_CASE("violent sloshing over the chamfers keeps the volume and the fraction's bounds",
                   "[slosh][chamfers][conservation]", SHIPSLOSH_TEST_SPACES) {
  using Space = TestType;
  // Swayed at its first mode with the surface among the lower chamfers' cut cells, small ones
  // included (which move their liquid with a neighbour): the run keeps its liquid to round-off
  // and keeps every cell's fraction in [0, 1] to round-off, merged groups included: a group's
  // faces on one side share its depth of gas or liquid, so that together they pass at most
  // what it holds (docs/validation.md, "Chamfered tanks"). Two steps, so that the bound does
  // not hold by the chance of one.
  const tank::TankSection section = odd_section();
  const double depth = 0.1;
  const auto modes = analysis::section_modes(section, depth, grav, 1, {128, 64});
  const double omega = modes.at(0).frequency, amplitude = 0.01;
  for (int run = 0; run < 2; ++run) {
    TimeStepSettings ts;
    ts.max_dt = run == 0 ? 5e-3 : 2e-3;
    PressureSolverSettings ps;
    ps.tolerance = 1e-12;
    SloshSolver<Space> solver = chamfered_solver<Space>(section, 1, 0.05, 50, 30, ts, ps);
    auto at = [&](double t, std::vector<TankKinematics>& out) {
      out.assign(1, TankKinematics{});
      out[0].apparent_gravity[1] = amplitude * omega * omega * std::sin(omega * t);
    };
    std::vector<TankKinematics> kin0;
    at(0, kin0);
    solver.fill({depth}, kin0);
    const double v0 = solver.loads()[0].volume;
    double t = 0, fmin = 0, fmax = 1, largest_rate = 0;
    while (t < 3 * 2 * M_PI / omega) {
      solver.advance(t, 0.005, at);
      t += 0.005;
      largest_rate = std::max(largest_rate, solver.last_step().max_speed);
      auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), solver.fields().surface.fraction);
      for (int j = 1; j <= 50; ++j)
        for (int k = 1; k <= 30; ++k) {
          fmin = std::min(fmin, f(0, 1, j, k));
          fmax = std::max(fmax, f(0, 1, j, k));
        }
    }
    const double drift = std::abs(solver.loads()[0].volume - v0) / v0;
    std::printf("chamfered violent sway, max_dt %.0e s: %ld steps, volume drift %.1e, fraction in "
                "[%.1e, 1 %+.1e], largest |u|/h %.1f 1/s\n",
                ts.max_dt, solver.total_steps(), drift, fmin, fmax - 1, largest_rate);
    CHECK(drift < 1e-9);
    CHECK(fmin > -1e-12);
    CHECK(fmax < 1 + 1e-12);
    // The liquid did run over the cut cells: speeds of several cells per second.
    CHECK(largest_rate > 5);
  }
}
