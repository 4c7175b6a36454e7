#include "host/case/tank_case.hpp"

#include "host/tank/section.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace shipslosh::config {

namespace {
const std::vector<std::string> dof_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// CSV: a header line, then rows "t, surge, sway, heave, roll, pitch, yaw" in s, m and rad.
MotionTable read_motion_table(Section& motion, const std::string& key) {
  MotionTable table;
  const std::string name = motion.text(key);
  const std::string& dir = motion.document().directory();
  table.file = (!name.empty() && name[0] == '/') ? name : dir + "/" + name;
  std::ifstream in(table.file);
  if (!in)
    motion.fail(key, "cannot open the motion table '" + table.file + "'");
  std::string line;
  int line_no = 0;
  auto bad = [&](const std::string& what) {
    motion.fail(key, table.file + ":" + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#')
      continue;
    if (line_no == 1 || (table.time.empty() &&
                         line.find_first_of("abcdefghijklmnopqrstuvwxyz") != std::string::npos)) {
      continue; // header
    }
    std::istringstream row(line);
    std::string cell;
    std::vector<double> values;
    while (std::getline(row, cell, ',')) {
      try {
        std::size_t used = 0;
        const double v = std::stod(cell, &used);
        if (cell.find_first_not_of(" \t\r", used) != std::string::npos)
          bad("not a number: '" + cell + "'");
        if (!std::isfinite(v))
          bad("non-finite value");
        values.push_back(v);
      } catch (const std::logic_error&) {
        bad("not a number: '" + cell + "'");
      }
    }
    if (values.size() != 7)
      bad("expected 7 columns (t, surge, sway, heave, roll, pitch, yaw)");
    if (!table.time.empty() && values[0] <= table.time.back())
      bad("time must increase");
    table.time.push_back(values[0]);
    table.motion.push_back({values[1], values[2], values[3], values[4], values[5], values[6]});
  }
  if (table.time.size() < 3)
    motion.fail(key, "the motion table '" + table.file + "' needs at least 3 rows");
  return table;
}
tank::TankSection section_of_spec(const TankSpec& t) {
  tank::TankSection section;
  section.breadth = t.breadth;
  section.height = t.height;
  section.lower = {t.lower_chamfer.width, t.lower_chamfer.height};
  section.upper = {t.upper_chamfer.width, t.upper_chamfer.height};
  return section;
}

// A sensor on a chamfer: its position on the chamfer's plane (to a millionth of the tank, away
// from its ends), and its rectangle within it. False if it is on none.
bool locate_on_chamfer(const TankSpec& t, PressureProbeSpec& s, Section& p, double tolerance) {
  const std::vector<tank::ChamferWall> walls = tank::chamfer_walls(section_of_spec(t));
  for (std::size_t c = 0; c < walls.size(); ++c) {
    const tank::ChamferWall& w = walls[c];
    const double ly = w.to.y - w.from.y, lz = w.to.z - w.from.z, length = std::hypot(ly, lz);
    const double dy = s.position[1] - w.from.y, dz = s.position[2] - w.from.z;
    const double along = (dy * ly + dz * lz) / length;
    if (std::abs(dy * lz - dz * ly) / length > tolerance || along <= tolerance ||
        along >= length - tolerance)
      continue;
    s.chamfer = int(c);
    s.position[1] = w.from.y + along * ly / length;
    s.position[2] = w.from.z + along * lz / length;
    if (std::abs(s.position[0]) + 0.5 * s.size[0] > 0.5 * t.length + tolerance ||
        along - 0.5 * s.size[1] < -tolerance || along + 0.5 * s.size[1] > length + tolerance)
      p.fail("size", std::string("the sensor's rectangle reaches beyond its wall (the ") + w.name +
                         " chamfer, " + std::to_string(length) + " m along its slope)");
    return true;
  }
  return false;
}

// A sensor's wall: the tank's wall plane or chamfer its position lies on (to a millionth of the
// tank), and its rectangle within that wall.
void locate_sensor(const TankSpec& t, PressureProbeSpec& s, Section& p) {
  const std::array<double, 3> lo{-0.5 * t.length, -0.5 * t.breadth, 0};
  const std::array<double, 3> hi{0.5 * t.length, 0.5 * t.breadth, t.height};
  const double tolerance = 1e-6 * std::max({t.length, t.breadth, t.height});
  if (t.chamfered() && locate_on_chamfer(t, s, p, tolerance))
    return;
  for (int a = 0; a < 3 && s.wall_axis < 0; ++a)
    for (const int side : {-1, 1})
      if (std::abs(s.position[a] - (side < 0 ? lo[a] : hi[a])) <= tolerance) {
        s.wall_axis = a;
        s.wall_side = side;
        s.position[a] = side < 0 ? lo[a] : hi[a];
        break;
      }
  if (s.wall_axis < 0)
    p.fail("position", "a sensor (a probe with `size`) lies on a wall: its position must be on "
                       "one of the tank's six walls or on a chamfer");
  int n = 0;
  for (int a = 0; a < 3; ++a) {
    if (a == s.wall_axis)
      continue;
    const double half = 0.5 * s.size[n++];
    if (s.position[a] - half < lo[a] - tolerance || s.position[a] + half > hi[a] + tolerance)
      p.fail("size", "the sensor's rectangle reaches beyond its wall");
  }
}

// Whether a probe's point (or a sensor's rectangle, by its corners) lies in the chamfered
// section: a sensor on a side wall, the bottom or the roof must keep to its flat part.
bool inside_section(const TankSpec& t, const PressureProbeSpec& s) {
  if (s.chamfer >= 0)
    return true; // on its chamfer, checked by locate_on_chamfer
  const tank::Polygon outline = tank::outline(section_of_spec(t));
  const double tolerance = 1e-9 * std::max(t.breadth, t.height);
  auto inside = [&](double y, double z) {
    for (std::size_t e = 0; e < outline.size(); ++e) {
      const tank::Point2 a = outline[e], b = outline[(e + 1) % outline.size()];
      const double length = std::hypot(b.y - a.y, b.z - a.z);
      if ((b.y - a.y) * (z - a.z) - (b.z - a.z) * (y - a.y) < -tolerance * length)
        return false;
    }
    return true;
  };
  if (!s.sensor())
    return inside(s.position[1], s.position[2]);
  // The rectangle's half extents along the wall's two axes (sizes in axis order).
  std::array<double, 3> half{0, 0, 0};
  for (int a = 0, n = 0; a < 3; ++a)
    if (a != s.wall_axis)
      half[a] = 0.5 * s.size[n++];
  for (const int sy : {-1, 1})
    for (const int sz : {-1, 1})
      if (!inside(s.position[1] + sy * half[1], s.position[2] + sz * half[2]))
        return false;
  return true;
}

} // namespace

const char* dof_name(int dof) { return dof_names.at(dof).c_str(); }

const char* enum_name(PressurePreconditioner p) {
  return p == PressurePreconditioner::jacobi ? "jacobi" : "multigrid";
}

const char* enum_name(ProbeSampling s) {
  return s == ProbeSampling::mean ? "mean" : "instantaneous";
}

const char* enum_name(MomentumAdvection a) {
  return a == MomentumAdvection::upwind ? "upwind" : "tvd";
}

TankSpec parse_tank_spec(Section& tank, bool allow_full) {
  TankSpec t;
  t.name = tank.text("name", std::string("tank"));
  if (t.name.empty() || t.name.find_first_of("/ \t") != std::string::npos)
    tank.fail("name", "must be a non-empty name without '/' or spaces");
  t.length = tank.real("length", Range::positive());
  t.breadth = tank.real("breadth", Range::positive());
  t.height = tank.real("height", Range::positive());
  t.position = tank.vec3("position", Range(), std::array<double, 3>{0, 0, 0});
  if (tank.has("chamfers")) {
    Section chamfers = tank.section("chamfers", true);
    auto read_chamfer = [&](const char* key, double most_width, double most_height) {
      ChamferSpec c;
      if (!chamfers.has(key))
        return c;
      Section one = chamfers.section(key, true);
      c.width = one.real("width", Range{0, most_width, true, false});
      c.height = one.real("height", Range::open(0, most_height));
      one.finish();
      return c;
    };
    t.lower_chamfer = read_chamfer("lower", 0.5 * t.breadth, t.height);
    t.upper_chamfer = read_chamfer("upper", 0.5 * t.breadth, t.height);
    if (t.lower_chamfer.height + t.upper_chamfer.height >= t.height)
      chamfers.fail("upper", "the lower and upper chamfers together are as high as the tank");
    chamfers.finish();
  }
  t.filling = tank.real("filling", allow_full ? Range{0, 1, true, false} : Range::open(0, 1));
  t.cells = tank.int3("cells", Range::closed(1, 4096));
  const double cell_count = double(t.cells[0]) * t.cells[1] * t.cells[2];
  if (cell_count > 2e8)
    tank.fail("cells", "more than 2e8 cells");
  if (t.cells[2] < 2)
    tank.fail("cells", "the vertical axis needs at least 2 cells");
  if (t.chamfered() && t.cells[1] < 2)
    tank.fail("cells", "a chamfered tank needs at least 2 cells across (y)");
  if (t.filling * t.cells[2] < 1)
    tank.fail("filling",
              "the liquid is less than one cell deep; refine the grid or raise the filling");
  if (t.filling < 1 && (1 - t.filling) * t.cells[2] < 1)
    tank.fail(
        "filling",
        "leaves less than one cell of gas above the liquid; refine the grid or lower the filling");
  const std::array<double, 3> lower{-0.5 * t.length, -0.5 * t.breadth, 0};
  const std::array<double, 3> upper{0.5 * t.length, 0.5 * t.breadth, t.height};
  const char* axis_names[3] = {"x", "y", "z"};
  auto read_region = [&](Section& m, int normal) {
    PlateRegion r;
    for (int a = 0; a < 3; ++a) {
      if (a == normal)
        continue;
      r.extent[a] = m.interval(axis_names[a], Range::closed(lower[a], upper[a]),
                               std::array<double, 2>{lower[a], upper[a]});
      // It must cover at least one cell centre, or it closes (opens) nothing.
      const double ha = (upper[a] - lower[a]) / t.cells[a];
      const double first = std::ceil((r.extent[a][0] - lower[a]) / ha - 0.5);
      const double last = std::floor((r.extent[a][1] - lower[a]) / ha - 0.5);
      if (last < first)
        m.fail(axis_names[a], "the interval covers no cell centre at this grid");
    }
    return r;
  };
  for (Section& m : tank.list("members")) {
    MemberSpec spec;
    spec.name = m.text("name", m.path());
    const std::string normal = m.text("normal", std::nullopt, {"x", "y", "z"});
    spec.normal = normal == "x" ? 0 : (normal == "y" ? 1 : 2);
    const int a = spec.normal;
    spec.at = m.real("at", Range::open(lower[a], upper[a]));
    const double h = (upper[a] - lower[a]) / t.cells[a];
    const long face = std::lround((spec.at - lower[a]) / h);
    if (face < 1 || face >= t.cells[a])
      m.fail("at",
             "the plate falls on a tank wall at this grid (it snaps to the nearest cell face)");
    spec.region = read_region(m, a);
    for (Section& o : m.list("openings")) {
      spec.openings.push_back(read_region(o, a));
      o.finish();
    }
    m.finish();
    t.members.push_back(spec);
  }
  // Every probe is a series /tanks/<tank>/probes/<name>: one name, one probe, no '/'.
  std::set<std::string> probe_names;
  auto probe_name = [&](Section& p) {
    std::string name = p.text("name");
    if (name.empty() || name.find_first_of("/ \t") != std::string::npos)
      p.fail("name", "must be a non-empty name without '/' or spaces");
    if (!probe_names.insert(name).second)
      p.fail("name", "two probes of this tank are named '" + name + "'");
    return name;
  };
  for (Section& p : tank.list("wave_probes")) {
    WaveProbeSpec w;
    w.name = probe_name(p);
    w.x = p.real("x", Range::closed(-0.5 * t.length, 0.5 * t.length), 0.0);
    w.y = p.real("y", Range::closed(-0.5 * t.breadth, 0.5 * t.breadth), 0.0);
    p.finish();
    t.wave_probes.push_back(w);
  }
  for (Section& p : tank.list("pressure_probes")) {
    PressureProbeSpec s;
    s.name = probe_name(p);
    s.position = p.vec3("position", Range());
    const std::array<double, 3> half{0.5 * t.length, 0.5 * t.breadth, 0};
    for (int a = 0; a < 2; ++a)
      if (std::abs(s.position[a]) > half[a])
        p.fail("position", "the point lies outside the tank");
    if (s.position[2] < 0 || s.position[2] > t.height)
      p.fail("position", "the point lies outside the tank");
    if (p.has("size")) {
      const std::vector<double> size = p.reals("size", 2, Range::positive());
      s.size = {size[0], size[1]};
      locate_sensor(t, s, p);
    }
    if (t.chamfered() && !inside_section(t, s))
      p.fail(s.sensor() ? "size" : "position",
             s.sensor() ? "the sensor's rectangle reaches beyond the chamfered section's wall"
                        : "the point lies outside the chamfered section");
    p.finish();
    t.pressure_probes.push_back(s);
  }
  tank.finish();
  return t;
}

void parse_step_settings(Section& solver, SolverSpec& s) {
  s.cfl = solver.real("cfl", Range{0, 0.5, true, false}, 0.3);
  s.gravity_cfl = solver.real("gravity_cfl", Range{0, 1, true, false}, 0.5);
  s.max_dt = solver.real("max_dt", Range::positive(), 0.01);
  s.min_dt = solver.real("min_dt", Range::positive(), 1e-8);
  if (s.min_dt >= s.max_dt)
    solver.fail("min_dt", "must be smaller than solver.max_dt");
  s.pressure_tolerance = solver.real("pressure_tolerance", Range::open(0, 1), 1e-10);
  s.pressure_max_iterations =
      solver.integer("pressure_max_iterations", Range::closed(1, 1e7), 5000);
  s.pressure_preconditioner = choice(solver, "pressure_preconditioner", all_preconditioners,
                                     {PressurePreconditioner::multigrid});
  s.momentum_advection =
      choice(solver, "momentum_advection", all_advections, {MomentumAdvection::tvd});
}

TankCase parse_tank_case(const CaseDocument& doc) {
  TankCase c;
  c.source = doc.file();
  Section root(doc, doc.root(), "");
  c.title = root.text("title", std::string("tank"));
  const std::string job = root.text("job", std::string("tank"), {"tank"});
  (void)job;

  Section tank = root.section("tank", true);
  c.tank = parse_tank_spec(tank, false);

  Section fluid = root.section("fluid");
  c.fluid.density = fluid.real("density", Range::positive(), 1000.0);
  c.fluid.viscosity = fluid.real("viscosity", Range::non_negative(), 0.0);
  c.fluid.gravity = fluid.real("gravity", Range::non_negative(), 9.81);
  fluid.finish();

  Section motion = root.section("motion", true);
  c.motion.center = motion.vec3("center", Range(), std::array<double, 3>{0, 0, 0});
  c.motion.ramp_time = motion.real("ramp_time", Range::non_negative(), 0.0);
  for (Section& h : motion.list("harmonics")) {
    Harmonic x;
    const std::string dof = h.text("dof", std::nullopt, dof_names);
    for (int d = 0; d < 6; ++d)
      if (dof_names[d] == dof)
        x.dof = d;
    x.amplitude = h.real("amplitude", Range());
    x.frequency = h.real("frequency", Range::non_negative());
    x.phase = h.real("phase", Range(), 0.0);
    h.finish();
    c.motion.harmonics.push_back(x);
  }
  if (motion.has("table")) {
    if (!c.motion.harmonics.empty())
      motion.fail("table", "give either harmonics or a table, not both");
    c.motion.table = read_motion_table(motion, "table");
  }
  motion.finish();

  Section solver = root.section("solver", true);
  c.solver.end_time = solver.real("end_time", Range::positive());
  parse_step_settings(solver, c.solver);
  solver.finish();

  Section output = root.section("output");
  c.output.interval = output.real("interval", Range::positive(), 0.01);
  c.output.snapshot_interval = output.real("snapshot_interval", Range::non_negative(), 0.0);
  c.output.checkpoint_interval = output.real("checkpoint_interval", Range::non_negative(), 60.0);
  if (c.output.interval > c.solver.end_time)
    output.fail("interval", "is longer than solver.end_time");
  c.output.samples = solver.count("end_time", c.solver.end_time / c.output.interval,
                                  "samples (solver.end_time / output.interval)");
  if (output.has("probe_interval")) {
    c.output.probe_interval =
        output.real("probe_interval", Range{0, c.output.interval, true, false});
    const double per_sample = c.output.interval / c.output.probe_interval;
    // Their count overall must be one a run can count.
    output.count("probe_interval", per_sample * double(c.output.samples),
                 "probe samples (solver.end_time / output.probe_interval)");
    c.output.probes_per_sample = std::lround(per_sample);
    if (std::abs(per_sample - double(c.output.probes_per_sample)) > 1e-6 * per_sample)
      output.fail("probe_interval", "must divide output.interval a whole number of times (" +
                                        std::to_string(per_sample) + " here)");
  }
  c.output.probe_sampling =
      choice(output, "probe_sampling", all_probe_samplings, {ProbeSampling::instantaneous});
  if (c.output.snapshot_interval > 0) {
    // One snapshot at most per sample; the snapshots are numbered with an int.
    const double snapshots = std::min(double(c.output.samples),
                                      std::floor(c.solver.end_time / c.output.snapshot_interval)) +
                             1;
    if (snapshots > std::numeric_limits<int>::max())
      output.fail("snapshot_interval",
                  "gives " + std::to_string(snapshots) + " snapshots, more than 2^31 - 1");
  }
  output.finish();
  root.finish();
  return c;
}

TankCase load_tank_case(const std::string& path, const std::vector<std::string>& overrides) {
  CaseDocument doc = CaseDocument::load(path);
  for (const auto& o : overrides)
    doc.apply_override(o);
  return parse_tank_case(doc);
}

std::string to_yaml(const TankCase& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  auto vec = [&](const auto& v) {
    out << YAML::Flow << YAML::BeginSeq;
    for (auto x : v)
      out << x;
    out << YAML::EndSeq;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "job" << YAML::Value << "tank";
  out << YAML::Key << "title" << YAML::Value << c.title;
  out << YAML::Key << "tank" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << c.tank.name;
  out << YAML::Key << "length" << YAML::Value << c.tank.length;
  out << YAML::Key << "breadth" << YAML::Value << c.tank.breadth;
  out << YAML::Key << "height" << YAML::Value << c.tank.height;
  if (c.tank.chamfered()) {
    out << YAML::Key << "chamfers" << YAML::Value << YAML::BeginMap;
    for (const auto& [key, ch] :
         {std::pair{"lower", c.tank.lower_chamfer}, std::pair{"upper", c.tank.upper_chamfer}})
      if (ch.width > 0)
        out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
            << "width" << YAML::Value << ch.width << YAML::Key << "height" << YAML::Value
            << ch.height << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::Key << "position" << YAML::Value;
  vec(c.tank.position);
  out << YAML::Key << "filling" << YAML::Value << c.tank.filling;
  out << YAML::Key << "cells" << YAML::Value;
  vec(c.tank.cells);
  out << YAML::Key << "members" << YAML::Value << YAML::BeginSeq;
  const char* axis_names[3] = {"x", "y", "z"};
  auto region = [&](const PlateRegion& r, int normal) {
    for (int a = 0; a < 3; ++a) {
      if (a == normal)
        continue;
      out << YAML::Key << axis_names[a] << YAML::Value;
      vec(r.extent[a]);
    }
  };
  for (const auto& m : c.tank.members) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.name << YAML::Key << "normal"
        << YAML::Value << axis_names[m.normal] << YAML::Key << "at" << YAML::Value << m.at;
    region(m.region, m.normal);
    out << YAML::Key << "openings" << YAML::Value << YAML::BeginSeq;
    for (const auto& o : m.openings) {
      out << YAML::Flow << YAML::BeginMap;
      region(o, m.normal);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "wave_probes" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : c.tank.wave_probes)
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name << YAML::Key
        << "x" << YAML::Value << p.x << YAML::Key << "y" << YAML::Value << p.y << YAML::EndMap;
  out << YAML::EndSeq;
  out << YAML::Key << "pressure_probes" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : c.tank.pressure_probes) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name << YAML::Key
        << "position" << YAML::Value;
    vec(p.position);
    if (p.sensor())
      out << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << p.size[0]
          << p.size[1] << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  out << YAML::Key << "fluid" << YAML::Value << YAML::BeginMap << YAML::Key << "density"
      << YAML::Value << c.fluid.density << YAML::Key << "viscosity" << YAML::Value
      << c.fluid.viscosity << YAML::Key << "gravity" << YAML::Value << c.fluid.gravity
      << YAML::EndMap;
  out << YAML::Key << "motion" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "center" << YAML::Value;
  vec(c.motion.center);
  out << YAML::Key << "ramp_time" << YAML::Value << c.motion.ramp_time;
  if (!c.motion.table.file.empty())
    out << YAML::Key << "table" << YAML::Value << c.motion.table.file;
  out << YAML::Key << "harmonics" << YAML::Value << YAML::BeginSeq;
  for (const auto& h : c.motion.harmonics)
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "dof" << YAML::Value << dof_name(h.dof)
        << YAML::Key << "amplitude" << YAML::Value << h.amplitude << YAML::Key << "frequency"
        << YAML::Value << h.frequency << YAML::Key << "phase" << YAML::Value << h.phase
        << YAML::EndMap;
  out << YAML::EndSeq << YAML::EndMap;
  out << YAML::Key << "solver" << YAML::Value << YAML::BeginMap << YAML::Key << "end_time"
      << YAML::Value << c.solver.end_time << YAML::Key << "cfl" << YAML::Value << c.solver.cfl
      << YAML::Key << "gravity_cfl" << YAML::Value << c.solver.gravity_cfl << YAML::Key << "max_dt"
      << YAML::Value << c.solver.max_dt << YAML::Key << "min_dt" << YAML::Value << c.solver.min_dt
      << YAML::Key << "pressure_tolerance" << YAML::Value << c.solver.pressure_tolerance
      << YAML::Key << "pressure_max_iterations" << YAML::Value << c.solver.pressure_max_iterations
      << YAML::Key << "pressure_preconditioner" << YAML::Value
      << enum_name(c.solver.pressure_preconditioner) << YAML::Key << "momentum_advection"
      << YAML::Value << enum_name(c.solver.momentum_advection) << YAML::EndMap;
  out << YAML::Key << "output" << YAML::Value << YAML::BeginMap << YAML::Key << "interval"
      << YAML::Value << c.output.interval << YAML::Key << "snapshot_interval" << YAML::Value
      << c.output.snapshot_interval << YAML::Key << "checkpoint_interval" << YAML::Value
      << c.output.checkpoint_interval;
  if (c.output.probe_interval > 0)
    out << YAML::Key << "probe_interval" << YAML::Value << c.output.probe_interval;
  if (c.output.probe_sampling != ProbeSampling::instantaneous)
    out << YAML::Key << "probe_sampling" << YAML::Value << enum_name(c.output.probe_sampling);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return out.c_str();
}

} // namespace shipslosh::config
