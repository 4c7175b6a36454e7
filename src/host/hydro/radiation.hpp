// Radiation of a floating body in deep water or in depth h, frequency domain, potential (direct)
// formulation:
//   (2 pi I - D(K)) phi_j = -S(K) n_j,  A_kj + i B_kj / omega = -rho int phi_j n_k dS
// (time dependence e^{-i omega t}; A added mass, B damping), with the free-surface Green function
// assembled on the device and solved by dense LU on the host or block GMRES on the device (the six
// modes and every heading together).
#pragma once

#include "host/mesh/panel_mesh.hpp"

#include <Eigen/Dense>

#include <array>
#include <complex>
#include <limits>
#include <memory>
#include <vector>

namespace shipslosh::hydro {

// Water depth for deep water.
constexpr double deep_water = std::numeric_limits<double>::infinity();

// The propagating wavenumber k of k tanh(k h) = omega^2 / g (omega^2 / g itself in deep water).
double wavenumber(double omega, double g, double depth);

struct RadiationResult {
  double omega = 0;
  Eigen::Matrix<double, 6, 6> added_mass, damping;
};

// Wave excitation per unit incident amplitude, complex amplitudes of e^{-i omega t}, for the
// incident wave zeta = Re[A e^{i(k(x cos b + y sin b) - omega t)}] (b: direction of travel; k the
// wavenumber at the depth).
struct ExcitationResult {
  std::vector<double> headings; // [rad]
  std::vector<Eigen::Matrix<std::complex<double>, 6, 1>> froude_krylov, diffraction, total;
  std::vector<Eigen::Matrix<std::complex<double>, 6, 1>>
      haskind; // the same from the radiation potentials
};

struct FrequencyResult {
  RadiationResult radiation;
  ExcitationResult excitation;
  // Potentials at the solver's field points (FrequencySolver::set_field_points), complex
  // amplitudes of e^{-i omega t}: radiation per unit velocity of each mode (points x 6), and the
  // incident plus diffracted wave per unit incident amplitude (points x headings). On z = 0 the
  // free-surface elevation is (i omega / g) phi, the pressure anywhere i omega rho phi.
  Eigen::MatrixXcd field_radiation, field_wave;
};

// The panel method for one mesh: the frequency-independent Rankine-image matrices are assembled
// once, on construction; each solve() adds the wave part at its frequency (one assembly, one LU
// factorisation, the six radiation modes and every heading).
//
// With `lid`, irregular frequencies are removed by an extended boundary integral equation (after
// Kleinman 1982 and Lee, Newman & Zhu 1996; docs/references.md §2): a dipole layer phi' on an
// interior lid S_I over the waterplane joins the body's, and the field of the layers inside the
// body is required to vanish on S_I as it does on S_B,
//   [2 pi I - D_BB, -D_BI] [phi ]   [-S_BB q]
//   [   -D_IB,      -D_II] [phi'] = [-S_IB q],   D_II = K S_II (on z = 0 a dipole is K x a source),
// whose solution has phi' = 0 and the body's phi unchanged; the interior field, zero on all of
// its boundary, can no longer resonate, so the system stays regular at every frequency.
//
// In depth h (finite `depth`) the Green function has the bottom's image in its frequency-
// independent part and a smooth correction per frequency (kernels/panel/finite_depth_green.hpp);
// the body must lie above the bottom.
//
// A mesh symmetric in y (marked so, or a full mesh that is its own mirror image with panel edges
// on y = 0) without a lid is solved as two systems of half the size: the potentials even and odd
// in y (surge, heave, pitch and the even part of each diffraction problem; sway, roll, yaw and
// the odd part), each with the matrices L(a, b) +- L(a, b'), b' the mirror of b. Half the panel
// pairs are assembled and the two LUs cost a quarter of one. Symmetric in x as well: four
// systems of a quarter of the size (a sixteenth of the LU, a quarter of the pairs).
class FrequencySolver {
public:
  // `use_symmetry` false solves a symmetric mesh whole (the reference the halves are tested on).
  explicit FrequencySolver(const mesh::PanelMesh& mesh, bool lid = false, bool use_symmetry = true,
                           double depth = deep_water);
  FrequencyResult solve(double omega, const std::vector<double>& headings, double rho,
                        double g) const;
  int panels() const { return body_panels_; }
  int lid_panels() const { return all_panels_ - body_panels_; }
  // Points in the fluid (z <= 0, off the body) where solve() also gives the potentials, by the
  // representation phi(x) = (int phi dG/dn dS - int G dphi/dn dS) / (4 pi) of the direct solution:
  // the field consistent with the forces (a source distribution solved on the same panels is
  // about 1 % off on this mesh family, docs/references.md §2).
  void set_field_points(const std::vector<std::array<double, 3>>& points) {
    field_points_ = points;
  }
  // Solve each system by GMRES with the matrix on the device (to |r| <= tolerance |b|) instead of
  // the host LU; 0 restores the LU. Reports the largest iteration count of the last solve().
  void use_gmres(double tolerance) { gmres_tolerance_ = tolerance, gmres_fallback_ = false; }
  // GMRES for systems of at least `min_unknowns` (where it is several times the LU's speed: the
  // LU grows as N^3, GMRES's dozens of iterations as N^2), the LU for smaller ones and for any
  // system GMRES does not converge on within 300 iterations (then counted in lu_fallbacks()).
  void use_gmres_when_large(double tolerance, int min_unknowns = 256) {
    gmres_tolerance_ = system_size() >= min_unknowns ? tolerance : 0, gmres_fallback_ = true;
  }
  bool uses_gmres() const { return gmres_tolerance_ > 0; }
  int last_gmres_iterations() const { return last_gmres_iterations_; }
  int lu_fallbacks() const { return lu_fallbacks_; }
  // Where the last solve()'s time went [s], each stage timed to its end on the device: the wave
  // part's assembly (with the Rankine-image part added), the parity systems' build, the
  // potentials (the LU or GMRES, right-hand sides included), and the rest (coefficients,
  // incident waves, field points).
  struct Timings {
    double assembly = 0, systems = 0, potentials = 0, rest = 0;
  };
  const Timings& last_timings() const { return last_timings_; }
  // The unknowns of each system solved (half the panels for a y-symmetric mesh).
  int system_size() const { return images_ > 1 ? body_panels_ / images_ : all_panels_; }

private:
  int body_panels_ = 0;
  int all_panels_ = 0; // the body's and the lid's
  double gmres_tolerance_ = 0;
  bool gmres_fallback_ = false;
  mutable int last_gmres_iterations_ = 0;
  mutable int lu_fallbacks_ = 0;
  mutable Timings last_timings_;
  // The matrices of a frequency, kept between solves (radiation.cpp); copies of a solver share
  // them, so a solver and its copies solve one frequency at a time.
  struct Workspace;
  mutable std::shared_ptr<Workspace> workspace_;
  int images_ = 1; // 2: panels q + a are the y-mirrors of panels a < q; 4: also x (2q + a, 3q + a)
  double depth_ = deep_water;
  double height_ = 0; // the body's vertical extent (its draft)
  struct Prepared {};
  FrequencySolver(Prepared, const mesh::PanelMesh& mesh, bool lid, bool use_symmetry, double depth);
  // The panels and the frequency-independent matrices in the kernels' memory
  // (host/hydro/panel_device.hpp), shared by copies of the solver.
  struct Device;
  std::shared_ptr<const Device> device_;
  Eigen::MatrixXd modes_; // generalised normals, one row per panel
  std::vector<double> area_;
  std::vector<std::array<double, 3>> centroid_, normal_;
  std::vector<std::array<double, 3>> field_points_;
  // A and B from the radiation potentials phi (panels x 6).
  RadiationResult radiation_coefficients(double omega, double rho,
                                         const Eigen::MatrixXcd& phi) const;
};

// One frequency of a mesh (a FrequencySolver used once).
FrequencyResult solve_frequency(const mesh::PanelMesh& mesh, double omega,
                                const std::vector<double>& headings, double rho, double g,
                                bool lid = false, double depth = deep_water);

// The lid a FrequencySolver puts on a mesh: panels of the body's mean panel size.
mesh::PanelMesh irregular_frequency_lid(const mesh::PanelMesh& mesh);

RadiationResult radiation(const mesh::PanelMesh& mesh, double omega, double rho, double g,
                          double depth = deep_water);

// Infinite-frequency added mass (phi = 0 on the free surface; in depth h also dphi/dn = 0 on the
// bottom), 6x6.
Eigen::Matrix<double, 6, 6> infinite_frequency_added_mass(const mesh::PanelMesh& mesh, double rho,
                                                          double depth = deep_water);

// Gauss-Legendre nodes and weights on [-1, 1].
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights);

} // namespace shipslosh::hydro
