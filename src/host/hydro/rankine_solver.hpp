// Radiation of a body in unbounded fluid (no free surface) by the potential (direct)
// formulation with the Rankine Green function G = 1/r: (2 pi I - D) phi = -S dphi/dn.
// It checks the influence kernels against the exact added mass of a sphere, and is the
// frequency-independent part the free-surface solver builds on.
#pragma once

#include "host/mesh/panel_mesh.hpp"
#include "kernels/panel/rankine_api.hpp"

#include <Eigen/Dense>

namespace shipslosh::hydro {

// Flat panel data in the kernels' memory space (a symmetric mesh is unfolded first).
panel::PanelSet<MemSpace> make_panel_set(const mesh::PanelMesh& mesh);
// The body's panels followed by the lid's (a lid is never symmetric; the body is unfolded).
panel::PanelSet<MemSpace> make_panel_set(const mesh::PanelMesh& body, const mesh::PanelMesh& lid);

// Generalised normals of the six rigid-body modes at the panel centroids, about the origin:
// (n, x x n), one row per panel.
Eigen::MatrixXd rigid_body_normals(const panel::PanelSet<MemSpace>& panels);

// Added mass (6x6, about the origin) from real influence matrices S, D of any Green function
// (Rankine for unbounded fluid, Rankine minus image for infinite frequency).
Eigen::Matrix<double, 6, 6> added_mass_from_real_kernel(const panel::PanelSet<MemSpace>& panels,
                                                        const panel::DenseMatrix<MemSpace>& S,
                                                        const panel::DenseMatrix<MemSpace>& D,
                                                        double rho);

// Added-mass matrix (6x6, about the origin) of the body in unbounded fluid of density rho.
Eigen::Matrix<double, 6, 6> infinite_fluid_added_mass(const mesh::PanelMesh& mesh, double rho);

} // namespace shipslosh::hydro
