// Linear potential-flow references for a 2-D rectangular tank (Faltinsen 1978; REFERENCES.md
// section 1), used by the validation tests and the benchmarks.
#pragma once

namespace shipslosh::analysis {

// First natural frequency omega_n of the n-th mode, omega_n^2 = g k_n tanh(k_n h), k_n = n pi / l.
double natural_frequency(int n, double l, double h, double g);

// Elevation at y (from the tank centre) and time t for the sway eta1 = a sin(sigma t) started
// from rest with the liquid at rest relative to the tank ("co-moving" start): the sum over the
// antisymmetric modes k_n = (2n-1) pi / l of zeta_n'' + w_n^2 zeta_n = -(w_n^2/g) c_n eta1'',
// c_n = 4 (-1)^(n+1) / (l k_n^2), zeta_n(0) = zeta_n'(0) = 0.
double forced_sway_elevation(double y, double t, double a, double sigma, double l, double h,
                             double g, int modes = 60);

}  // namespace shipslosh::analysis
