// Linear potential-flow references for a 2-D rectangular tank (Faltinsen 1978; docs/references.md
// section 1), used by the validation tests and the benchmarks.
#pragma once

#include <array>

namespace shipslosh::analysis {

// First natural frequency omega_n of the n-th mode, omega_n^2 = g k_n tanh(k_n h), k_n = n pi / l.
double natural_frequency(int n, double l, double h, double g);

// Elevation at y (from the tank centre) and time t for the sway eta1 = a sin(sigma t) started
// from rest with the liquid at rest relative to the tank ("co-moving" start): the sum over the
// antisymmetric modes k_n = (2n-1) pi / l of zeta_n'' + w_n^2 zeta_n = -(w_n^2/g) c_n eta1'',
// c_n = 4 (-1)^(n+1) / (l k_n^2), zeta_n(0) = zeta_n'(0) = 0.
double forced_sway_elevation(double y, double t, double a, double sigma, double l, double h,
                             double g, int modes = 60);

// Horizontal force per unit length on the tank for the same sway from rest: the centroid of the
// linear elevation is y_G = sum c_n zeta_n / (2h), so F = -m (eta1'' + sum c_n zeta_n'' / (2h)),
// m = rho l h (the force identity of a vertical-walled tank).
double forced_sway_force(double t, double a, double sigma, double l, double h, double g, double rho,
                         int modes = 60);

// Saint-Venant torsion constant of an a x b rectangle (per unit length): the series of
// Timoshenko & Goodier, J = a b^3 [1/3 - (64/pi^5)(b/a) sum_{n odd} tanh(n pi a / 2b) / n^5], a >=
// b.
double torsion_constant(double a, double b);

// Inertia, per unit length, of the liquid of a l x h rectangular section under a rigid lid for
// rotation about O, the centre of its top (Stokes-Joukowski problem): the Zhukovsky inertia about
// the centroid rho (I_p - J_t) plus the rigid translation of the centroid, m (h/2)^2.
double stokes_joukowski_inertia(double l, double h, double rho);

// Roll moment about O per unit length for theta = theta0 sin(sigma t) about O, from rest with the
// co-moving start (docs/references.md §1, modal form):
//   zeta_n'' + w_n^2 zeta_n = -(w_n^2/g) c_n [g theta + S_n theta''],  S_n = (2/k_n) tanh(k_n h/2),
//   M_O = -J_SJ theta'' - m g (h/2) theta - (rho l / 2) sum c_n [S_n zeta_n'' + g zeta_n].
double forced_roll_moment(double t, double theta0, double sigma, double l, double h, double g,
                          double rho, int modes = 60);

// A 2-D tank across the ship (breadth l along y, liquid depth h, length along x) rolling and
// swaying with the ship, steady state at frequency sigma, linear and inviscid (the same modal
// equations as above, forced together: zeta_n'' + w_n^2 zeta_n = -(w_n^2/g) c_n [y_s'' + g phi +
// S_n phi''], y_s the sway of O', the centre of the still surface). Returns T with
// (F_y, F_z, M_x)^T = T (y, z, phi)^T for the dynamic loads of the liquid on the ship, in earth
// axes about the ship's reference point O, which lies `surface_height` below O'; (y, z, phi) are
// the motions of O. The liquid's weight enters through M_x (its rest value removed).
struct TankSection {
  double breadth = 1, depth = 0.5, length = 1; // l, h, L_x [m]
  double surface_height = 0;                   // height of O' above O [m]
  double density = 1000;                       // [kg/m^3]
};
std::array<std::array<double, 3>, 3> tank_transfer(const TankSection& tank, double sigma, double g,
                                                   int modes = 80);

} // namespace shipslosh::analysis
