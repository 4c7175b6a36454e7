#include "host/case/hydro_case.hpp"

#include "host/hydro/radiation.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

namespace shipslosh::config {

namespace {

mesh::PanelMesh read_body_mesh(Section& m, std::string& description, const std::string& dir) {
  const bool from_file = m.has("file");
  const std::string generator =
      m.text("generator", from_file ? std::optional<std::string>("file") : std::nullopt,
             {"file", "box", "cylinder", "hemisphere", "ship"});
  mesh::PanelMesh out;
  try {
    if (generator == "file") {
      const std::string name = m.text("file");
      const std::string path = (!name.empty() && name[0] == '/') ? name : dir + "/" + name;
      description = path;
      out = mesh::read_mesh(path);
    } else if (generator == "box") {
      const double L = m.real("length", Range::positive()),
                   B = m.real("breadth", Range::positive()), T = m.real("draft", Range::positive());
      const auto n = m.int3("panels", Range::closed(1, 1000));
      out = mesh::box(L, B, T, n[0], n[1], n[2]);
      description = "box";
    } else if (generator == "cylinder") {
      const double R = m.real("radius", Range::positive()), T = m.real("draft", Range::positive());
      const auto n = m.int3("panels", Range::closed(1, 2000));
      out = mesh::vertical_cylinder(R, T, n[0], n[1], n[2], m.boolean("graded", false));
      description = "cylinder";
    } else if (generator == "ship") {
      const double L = m.real("length", Range::positive()),
                   B = m.real("breadth", Range::positive()), T = m.real("draft", Range::positive());
      const double cb = m.real("block_coefficient", Range::open(0.25, 1));
      const double cm = m.real("midship_coefficient", Range::open(0.5, 1));
      if (!(cb / cm > 0.5 && cb / cm < 1))
        m.fail("block_coefficient", "the prismatic coefficient Cb / Cm must lie in (0.5, 1)");
      const auto n = m.int2("panels", Range::closed(2, 1000));
      out = mesh::ship_hull(L, B, T, cb, cm, n[0], n[1]);
      description = "ship";
    } else {
      const double R = m.real("radius", Range::positive());
      const int d = m.integer("divisions", Range::closed(2, 200), 14);
      if (d % 2)
        m.fail("divisions", "must be even (panel edges on the waterline)");
      out = mesh::cubed_hemisphere(R, d);
      description = "hemisphere";
    }
  } catch (const mesh::MeshError& e) {
    m.fail(from_file ? "file" : "generator", e.what());
  }
  const bool clip = m.boolean("clip_above_waterline", false);
  const bool fix = m.boolean("fix_normals", false);
  try {
    mesh::check_mesh(out, clip, fix);
  } catch (const mesh::MeshError& e) {
    m.fail(from_file ? "file" : "generator", std::string("bad mesh: ") + e.what());
  }
  m.finish();
  return out;
}

} // namespace

HydroCase load_hydro_case(const std::string& path, const std::vector<std::string>& overrides) {
  CaseDocument doc = CaseDocument::load(path);
  for (const auto& o : overrides)
    doc.apply_override(o);
  HydroCase c;
  c.source = path;
  Section root(doc, doc.root(), "");
  root.text("job", std::nullopt, {"hydro"});
  c.title = root.text("title", std::string("hydro"));
  Section body = root.section("body", true);
  c.body_name = body.text("name", std::string("body"));
  Section m = body.section("mesh", true);
  c.mesh = read_body_mesh(m, c.mesh_description, doc.directory());
  c.mass = body.real("mass", Range::positive(), -1.0);
  c.centre_of_gravity = body.vec3("centre_of_gravity", Range(), std::array<double, 3>{0, 0, 0});
  c.radii_of_gyration =
      body.vec3("radii_of_gyration", Range::non_negative(), std::array<double, 3>{0, 0, 0});
  body.finish();
  Section env = root.section("environment");
  c.density = env.real("density", Range::positive(), 1025.0);
  c.gravity = env.real("gravity", Range::positive(), 9.81);
  // "infinite" or a depth in metres below the body's deepest point.
  const std::string depth = env.text("depth", std::string("infinite"));
  if (depth != "infinite") {
    std::size_t used = 0;
    double h = 0;
    try {
      h = std::stod(depth, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != depth.size() || !std::isfinite(h) || !(h > 0))
      env.fail("depth", "expected 'infinite' or a positive depth in metres, got '" + depth + "'");
    const double draft = mesh::draft(c.mesh);
    if (!(h > draft))
      env.fail("depth", "the water depth " + depth + " m must exceed the body's draft (" +
                            std::to_string(draft) + " m)");
    c.depth = h;
  }
  env.finish();
  c.frequencies = read_range(root, "frequencies", Range::positive());
  for (double deg : read_range(root, "headings", Range::closed(-360, 360)))
    c.headings.push_back(deg * M_PI / 180);
  Section solver = root.section("solver");
  c.irregular_frequency_lid = solver.boolean("irregular_frequency_lid", false);
  if (c.irregular_frequency_lid) {
    try {
      (void)hydro::irregular_frequency_lid(c.mesh);
    } catch (const mesh::MeshError& e) {
      solver.fail("irregular_frequency_lid", e.what());
    }
  }
  c.linear_solver = solver.text("linear_solver", std::string("auto"), {"auto", "lu", "gmres"});
  if (c.linear_solver != "lu")
    c.gmres_tolerance = solver.real("gmres_tolerance", Range::open(0, 1e-2), 1e-10);
  else if (solver.has("gmres_tolerance"))
    solver.fail("gmres_tolerance", "applies to solver.linear_solver: gmres or auto only");
  solver.finish();
  Section out = root.section("output");
  c.roll_damping = out.real("roll_damping", Range::closed(0, 1), 0.0);
  // Points in the fluid where the hydro.h5 gets the wave field (z = 0: the free-surface elevation).
  const double lowest = std::isfinite(c.depth) ? -c.depth : -1e300;
  for (Section& p : out.list("field_points")) {
    c.field_points.push_back(
        {p.real("x", Range()), p.real("y", Range()), p.real("z", Range::closed(lowest, 0), 0.0)});
    p.finish();
  }
  c.irf_duration = out.real("irf_duration", Range::non_negative(), 0.0);
  out.finish();
  root.finish();
  // The effective case, as read (generators and files recorded by name).
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap << YAML::Key << "job" << YAML::Value << "hydro" << YAML::Key << "title"
    << YAML::Value << c.title << YAML::Key << "body" << YAML::Value << YAML::BeginMap << YAML::Key
    << "name" << YAML::Value << c.body_name << YAML::Key << "mesh" << YAML::Value
    << c.mesh_description << YAML::Key << "panels" << YAML::Value << c.mesh.size() << YAML::Key
    << "mass" << YAML::Value << c.mass << YAML::Key << "centre_of_gravity" << YAML::Value
    << YAML::Flow << YAML::BeginSeq << c.centre_of_gravity[0] << c.centre_of_gravity[1]
    << c.centre_of_gravity[2] << YAML::EndSeq << YAML::EndMap << YAML::Key << "density"
    << YAML::Value << c.density << YAML::Key << "gravity" << YAML::Value << c.gravity << YAML::Key
    << "depth" << YAML::Value;
  if (std::isfinite(c.depth))
    e << c.depth;
  else
    e << "infinite";
  e << YAML::Key << "frequencies" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double w : c.frequencies)
    e << w;
  e << YAML::EndSeq << YAML::Key << "headings_rad" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double h : c.headings)
    e << h;
  e << YAML::EndSeq << YAML::EndMap;
  c.yaml = e.c_str();
  return c;
}

} // namespace shipslosh::config
