// Hydrostatics of a wetted-surface panel mesh by the divergence theorem: displaced
// volume, centre of buoyancy, waterplane area and moments, metacentric heights and the 6x6
// restoring matrix. Surface integrals of polynomials up to degree two are exact on flat panels
// (edge-midpoint rule on each triangle), so a box comes out exact to round-off.
#pragma once

#include "host/mesh/panel_mesh.hpp"

#include <Eigen/Dense>

#include <array>

namespace shipslosh::hydro {

struct MassProperties {
  double mass = 0;                           // [kg]
  std::array<double, 3> centre_of_gravity{}; // [m], ship frame
};

struct Hydrostatics {
  double volume = 0;                                                 // displaced volume [m^3]
  std::array<double, 3> centre_of_buoyancy{};                        // [m]
  double waterplane_area = 0;                                        // [m^2]
  std::array<double, 2> centre_of_flotation{};                       // x_F, y_F [m]
  double waterplane_ixx = 0, waterplane_iyy = 0, waterplane_ixy = 0; // about the origin [m^4]
  double bm_transverse = 0, bm_longitudinal = 0; // about the centre of flotation [m]
  double wetted_area = 0;                        // [m^2]
  // Closure check: the integral of n over the wetted surface must equal (0, 0, -A_wp).
  std::array<double, 3> normal_integral{};
};

// Integrates over the full body (a symmetric mesh is mirrored first).
Hydrostatics compute_hydrostatics(const mesh::PanelMesh& mesh);

// Restoring matrix about the origin (on the calm waterline), WAMIT convention:
// C33 = rho g Awp, C34 = rho g Sy, C35 = -rho g Sx, C44 = rho g (Ixx + V zB) - m g zG,
// C45 = -rho g Ixy, C46 = -rho g V xB + m g xG, C55 = rho g (Iyy + V zB) - m g zG,
// C56 = -rho g V yB + m g yG, with C43 = C34, C53 = C35, C54 = C45.
Eigen::Matrix<double, 6, 6> restoring_matrix(const Hydrostatics& h, const MassProperties& m,
                                             double rho, double g);

// Transverse and longitudinal metacentric heights GM = BM + zB - zG.
std::array<double, 2> metacentric_heights(const Hydrostatics& h, double z_g);

// The full body of a mesh marked symmetric about y = 0 (and x = 0).
mesh::PanelMesh unfold(const mesh::PanelMesh& mesh);

} // namespace shipslosh::hydro
