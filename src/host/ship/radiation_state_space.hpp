// A state-space realisation of the radiation memory (docs/references.md §3), the alternative to
// the direct convolution over a truncated K(t): each impulse response K_ij is realised as a
// discrete-time system at the ship's step by Kung's (Hankel-SVD, "ERA") method,
//   s_{n+1} = A s_n + B u_n,   sum_{m >= 1} dt K_ij(m dt) u_{n+1-m} = C s_{n+1},
// so the memory costs O(order^2) per step instead of O(kernel length), and the tail beyond the
// truncation is carried by the fitted poles. The order of each pair is the smallest whose impulse
// response matches dt K_ij(m dt) to a relative L2 tolerance; the realisation must be stable.
#pragma once

#include "host/ship/cummins.hpp"

#include <Eigen/Dense>

#include <vector>

namespace shipslosh::ship {

struct StateSpaceFitOptions {
  double tolerance = 1e-3; // relative L2 error of each fitted pair's impulse response
  int max_order = 40;      // per pair
};

struct RadiationPairRealisation {
  int row = 0, col = 0;      // K_row,col: the memory force on `row` from the velocity of `col`
  Eigen::MatrixXd a;         // order x order, spectral radius < 1
  Eigen::VectorXd b, c;      // order
  double relative_error = 0; // of C A^(m-1) B against dt K(m dt), m = 1 .. L-1
};

struct RadiationStateSpace {
  double dt = 0;
  std::vector<RadiationPairRealisation> pairs; // the pairs with a non-negligible kernel
  int total_order() const;
  double worst_error() const;
  // Samples until every pair's response has decayed by 1e-9 (at least `minimum`, at most 20 x it).
  std::size_t decay_length(std::size_t minimum) const;
};

// Fits every pair of `kernel` (K(m dt), m = 0 .. L-1, as CumminsModel holds it). Pairs whose
// kernel is below 1e-6 of the geometric mean of their diagonal kernels' norms are left out (they
// are zero by symmetry). Throws std::runtime_error when a pair cannot meet the tolerance with a
// stable realisation of at most max_order, naming the pair and the best error reached.
RadiationStateSpace fit_radiation_state_space(const std::vector<Matrix6>& kernel, double dt,
                                              const StateSpaceFitOptions& options = {});

// The fitted impulse response K_ij(m dt), m = 0 .. count-1 (K(0) is not part of the fit: the
// integrator keeps it in its implicit damping), for checking the fit.
std::vector<Matrix6> realised_kernel(const RadiationStateSpace& ss, const Matrix6& k0,
                                     std::size_t count);

} // namespace shipslosh::ship
