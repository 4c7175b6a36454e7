#include "host/case/run_case.hpp"

#include "host/hydro/hydrostatics.hpp"
#include "host/ship/hydro_database.hpp"
#include "host/ship/waves.hpp"
#include "host/tank/section.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

namespace shipslosh::config {

const char* mode_name(TankMode m) { return m == TankMode::coupled ? "coupled" : "frozen"; }

const char* enum_name(WaveType w) {
  switch (w) {
  case WaveType::regular:
    return "regular";
  case WaveType::jonswap:
    return "jonswap";
  case WaveType::pierson_moskowitz:
    return "pierson_moskowitz";
  case WaveType::ittc:
    return "ittc";
  case WaveType::none:
    break;
  }
  return "none";
}

namespace {

std::array<double, 6> vec6(Section& s, const std::string& key) {
  if (!s.has(key))
    return {};
  const std::vector<double> v = s.reals(key, 6, Range());
  std::array<double, 6> out{};
  for (int c = 0; c < 6; ++c)
    out[c] = v[c];
  return out;
}

} // namespace

bool hull_mirror_symmetric(const HydroCase& hull) {
  return std::abs(hull.centre_of_gravity[1]) <= 1e-9 && mesh::mirror_symmetric_y(hull.mesh);
}

// The `ship` section: the hull's hydro case (read here) and the ship model's settings.
static void parse_ship(Section& ship, const CaseDocument& doc, ShipSpec& spec) {
  const std::string name = ship.text("hydro_case");
  spec.hydro_case_file = (!name.empty() && name[0] == '/') ? name : doc.directory() + "/" + name;
  if (!std::filesystem::exists(spec.hydro_case_file))
    ship.fail("hydro_case", "no such file: " + spec.hydro_case_file);
  spec.hydro = load_hydro_case(spec.hydro_case_file);
  spec.roll_damping = ship.real("roll_damping", Range::closed(0, 1), 0.025);
  spec.quadratic_roll_damping = ship.real("quadratic_roll_damping", Range::non_negative(), 0.0);
  if (ship.has("dofs")) {
    spec.free_dofs.fill(false);
    for (const std::string& d :
         ship.texts("dofs", {"surge", "sway", "heave", "roll", "pitch", "yaw"}))
      for (int k = 0; k < 6; ++k)
        if (d == dof_name(k))
          spec.free_dofs[k] = true;
  }
  spec.initial_motion = vec6(ship, "initial_motion");
  for (int k = 0; k < 6; ++k)
    if (!spec.free_dofs[k] && spec.initial_motion[k] != 0)
      ship.fail("initial_motion",
                std::string("sets ") + dof_name(k) + ", which ship.dofs holds at zero");
  spec.external_force = vec6(ship, "external_force");
  spec.state_space_radiation = ship.text("radiation", std::string("convolution"),
                                         {"convolution", "state_space"}) == "state_space";
  spec.state_space_tolerance = ship.real("state_space_tolerance", Range::open(0, 1), 1e-3);
  spec.state_space_order = ship.integer("state_space_order", Range::closed(1, 200), 40);
  spec.station_keeping_period = ship.real("station_keeping_period", Range::non_negative(), 0.0);
  spec.station_keeping_damping = ship.real("station_keeping_damping", Range::closed(0, 10), 0.5);
  ship.finish();
}

// The `waves` section, checked against the headings and frequencies of the hull's database.
static void parse_waves(Section& waves, const HydroCase& hull, WaveSpec& w) {
  w.type = choice(waves, "type", all_wave_types);
  // Headings the database has, directly, shifted by 360 deg, or mirrored (symmetric hulls).
  ship::HydroDatabase heading_table;
  heading_table.headings = hull.headings;
  heading_table.mirror_y = hull_mirror_symmetric(hull);
  const std::string covered = [&] {
    const auto& h = hull.headings;
    return "the hull's hydro case has headings " + std::to_string(h.front() * 180 / M_PI) + " to " +
           std::to_string(h.back() * 180 / M_PI) + " deg" +
           (heading_table.mirror_y ? " (and their mirror images: the hull is symmetric)"
                                   : " (the hull is not symmetric about y = 0)");
  }();
  auto available = [&](double beta) {
    double in_range = 0;
    bool mirrored = false;
    return heading_table.find_heading(beta, in_range, mirrored);
  };
  w.heading = waves.real("heading", Range::closed(-360, 360), 90.0) * M_PI / 180;
  if (!available(w.heading))
    waves.fail("heading", covered);
  w.ramp_time = waves.real("ramp_time", Range::non_negative(), 0.0);
  const auto& db_w = hull.frequencies;
  const Range in_database = Range::closed(db_w.front(), db_w.back());
  if (w.type == WaveType::regular) {
    w.amplitude = waves.real("amplitude", Range::positive());
    if (waves.has("frequency") == waves.has("frequencies"))
      waves.fail("frequency", "give either frequency or frequencies {min, max, count}");
    if (waves.has("frequency"))
      w.frequencies = {waves.real("frequency", in_database)};
    else
      w.frequencies = read_range(waves, "frequencies", in_database);
  } else if (w.irregular()) {
    // JONSWAP (DNV-RP-C205); Pierson-Moskowitz is its gamma = 1; the ITTC two-parameter spectrum
    // (A / w^5) exp(-B / w^4), A = 173 Hs^2 / T1^4, B = 691 / T1^4, is Pierson-Moskowitz with
    // 1.25 wp^4 = B, i.e. Tp = 2 pi T1 / (691 / 1.25)^(1/4) = 1.2957 T1.
    w.hs = waves.real("hs", Range::positive());
    if (w.type == WaveType::ittc)
      w.tp = 2 * M_PI / std::pow(691.0 / 1.25, 0.25) * waves.real("t1", Range::positive());
    else
      w.tp = waves.real("tp", Range::positive());
    w.gamma = w.type == WaveType::jonswap ? waves.real("gamma", Range::closed(1, 10), 3.3) : 1.0;
    w.components = waves.integer("components", Range::closed(1, 100000), 200);
    w.seed = waves.integer("seed", Range::closed(0, 2147483647), 1);
    if (waves.has("spreading_exponent")) {
      w.spreading_exponent = waves.real("spreading_exponent", Range::closed(1, 100));
      w.directions = waves.integer("directions", Range::closed(3, 181), 15);
      for (const double offset :
           ship::cosine_power_spreading(w.spreading_exponent, w.directions).offset)
        if (!available(w.heading + offset))
          waves.fail("spreading_exponent", "spreads the waves to heading " +
                                               std::to_string((w.heading + offset) * 180 / M_PI) +
                                               " deg, but " + covered);
    } else if (waves.has("directions")) {
      waves.fail("directions", "needs waves.spreading_exponent");
    }
    const double wp = 2 * M_PI / w.tp;
    w.omega_min = waves.real("omega_min", in_database, std::max(db_w.front(), 0.5 * wp));
    w.omega_max = waves.real("omega_max", in_database, std::min(db_w.back(), 3.0 * wp));
    if (w.omega_max <= w.omega_min)
      waves.fail("omega_max", "must be above omega_min");
  }
  waves.finish();
}

RunCase load_run_case(const std::string& path, const std::vector<std::string>& overrides) {
  CaseDocument doc = CaseDocument::load(path);
  for (const auto& o : overrides)
    doc.apply_override(o);
  RunCase c;
  c.source = path;
  Section root(doc, doc.root(), "");
  root.text("job", std::string("run"), {"run"});
  c.title = root.text("title", std::string("run"));

  Section ship = root.section("ship", true);
  parse_ship(ship, doc, c.ship);
  const double g = c.ship.hydro.gravity;

  Section waves = root.section("waves", true);
  parse_waves(waves, c.ship.hydro, c.waves);

  Section liquid = root.section("liquid");
  c.liquid.density = liquid.real("density", Range::positive(), 1000.0);
  c.liquid.viscosity = liquid.real("viscosity", Range::non_negative(), 0.0);
  c.liquid.gravity = g;
  liquid.finish();

  double liquid_mass = 0;
  for (Section& t : root.list("tanks")) {
    c.tanks.push_back(parse_tank_spec(t, true));
    const TankSpec& s = c.tanks.back();
    for (std::size_t k = 0; k + 1 < c.tanks.size(); ++k)
      if (c.tanks[k].name == s.name)
        t.fail("name", "two tanks are called '" + s.name + "'");
    const tank::TankSection section{s.breadth,
                                    s.height,
                                    {s.lower_chamfer.width, s.lower_chamfer.height},
                                    {s.upper_chamfer.width, s.upper_chamfer.height}};
    liquid_mass += c.liquid.density * s.length *
                   tank::area(tank::clip(tank::outline(section), {0, 1}, s.filling * s.height));
  }
  const double displacement =
      c.ship.hydro.mass > 0
          ? c.ship.hydro.mass
          : c.ship.hydro.density * hydro::compute_hydrostatics(c.ship.hydro.mesh).volume;
  if (liquid_mass >= displacement)
    root.fail("tanks", "the tanks' liquid (" + std::to_string(liquid_mass) +
                           " kg) is not lighter than the loaded ship (" +
                           std::to_string(displacement) +
                           " kg): the hydro case's mass is the loaded ship's");

  if (root.has("modes")) {
    c.modes.clear();
    for (const std::string& m : root.texts("modes", {"coupled", "frozen"}))
      c.modes.push_back(m == "coupled" ? TankMode::coupled : TankMode::frozen);
    if (c.modes.empty())
      root.fail("modes", "needs at least one of coupled, frozen");
  }

  Section solver = root.section("solver", true);
  c.end_time = solver.real("end_time", Range::positive());
  c.dt = solver.real("dt", Range::positive(), 0.05);
  if (c.dt > 0.5 * c.end_time)
    solver.fail("dt", "is longer than half of solver.end_time");
  c.coupling_iterations = solver.integer("coupling_iterations", Range::closed(1, 10), 1);
  c.max_rotation = solver.real("max_rotation", Range::closed(0.01, 2 * M_PI), 0.5 * M_PI);
  parse_step_settings(solver, c.tank_solver);
  solver.finish();

  Section output = root.section("output");
  c.interval = output.real("interval", Range::positive(), std::max(c.dt, 0.1));
  if (c.interval < c.dt * (1 - 1e-9))
    output.fail("interval", "is shorter than the coupling step solver.dt");
  c.snapshot_interval = output.real("snapshot_interval", Range::non_negative(), 0.0);
  c.steps =
      solver.count("end_time", c.end_time / c.dt, "coupling steps (solver.end_time / solver.dt)");
  if (c.snapshot_interval > 0) {
    // One snapshot at most per step; the snapshots are numbered with an int.
    const double snapshots =
        std::min(double(c.steps), std::floor(c.end_time / c.snapshot_interval)) + 1;
    if (snapshots > std::numeric_limits<int>::max())
      output.fail("snapshot_interval",
                  "gives " + std::to_string(snapshots) + " snapshots, more than 2^31 - 1");
  }
  c.steady_periods = output.real("steady_periods", Range::positive(), 5.0);
  c.probe_sampling =
      choice(output, "probe_sampling", all_probe_samplings, {ProbeSampling::instantaneous});
  if (output.has("probe_interval")) {
    c.probe_interval = output.real("probe_interval", Range{0, c.dt, true, false});
    const double parts = c.dt / c.probe_interval;
    output.count("probe_interval", parts * double(c.steps),
                 "probe samples (solver.end_time / output.probe_interval)");
    c.probe_parts = std::lround(parts);
    if (std::abs(parts - double(c.probe_parts)) > 1e-6 * parts)
      output.fail("probe_interval", "must divide the coupling step solver.dt a whole number of "
                                    "times (" +
                                        std::to_string(parts) + " here)");
  }
  c.checkpoint_interval = output.real("checkpoint_interval", Range::non_negative(), 60.0);
  for (Section& p : output.list("wave_points")) {
    c.wave_points.push_back({p.real("x", Range()), p.real("y", Range())});
    p.finish();
  }
  output.finish();
  root.finish();
  c.yaml = YAML::Dump(doc.root());
  return c;
}

} // namespace shipslosh::config
