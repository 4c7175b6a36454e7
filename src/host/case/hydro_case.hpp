// The `hydro` job's case: a floating body's mesh, its mass properties, the frequencies and
// headings of the hydrodynamic database. Every key, its unit and range: docs/case-format.md.
#pragma once

#include "host/case/yaml_reader.hpp"
#include "host/mesh/panel_mesh.hpp"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace shipslosh::config {

struct HydroCase {
  std::string source, title;
  std::string body_name = "body";
  mesh::PanelMesh mesh;
  std::string mesh_description;              // file name or generator, for the record
  double mass = -1;                          // [kg]; < 0: rho V (freely floating)
  std::array<double, 3> centre_of_gravity{}; // [m]
  std::array<double, 3> radii_of_gyration{}; // [m] about G; 0: the body's own estimate
  double density = 1025, gravity = 9.81;
  double depth = std::numeric_limits<double>::infinity(); // water depth [m]; infinite: deep water
  std::vector<double> frequencies;                        // [rad/s], ascending
  std::vector<double> headings;                           // [rad]
  double roll_damping = 0;                                // fraction of critical, for the RAOs
  double irf_duration = 0;                         // [s]; 0: 20 periods of the lowest frequency
  std::vector<std::array<double, 3>> field_points; // [m], in the fluid: the wave field there
  bool irregular_frequency_lid = false; // remove irregular frequencies with an interior lid
  std::string linear_solver = "auto";   // lu, gmres, or auto (GMRES for large systems)
  double gmres_tolerance = 0;           // GMRES's residual (gmres and auto)
  std::string yaml;                     // the effective case
};

HydroCase load_hydro_case(const std::string& path, const std::vector<std::string>& overrides = {});

} // namespace shipslosh::config
