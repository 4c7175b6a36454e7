#include "host/ship/radiation_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace shipslosh::ship {

int RadiationStateSpace::total_order() const {
  int n = 0;
  for (const auto& p : pairs)
    n += int(p.b.size());
  return n;
}

double RadiationStateSpace::worst_error() const {
  double e = 0;
  for (const auto& p : pairs)
    e = std::max(e, p.relative_error);
  return e;
}

std::size_t RadiationStateSpace::decay_length(std::size_t minimum) const {
  double radius = 0;
  for (const auto& p : pairs)
    radius = std::max(radius, p.a.eigenvalues().cwiseAbs().maxCoeff());
  if (radius <= 0)
    return minimum;
  const double needed = std::log(1e-9) / std::log(radius);
  return std::clamp(std::size_t(std::ceil(needed)), minimum, 20 * minimum);
}

namespace {

const char* const kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// The relative L2 error of C A^(m-1) B against h_m, m = 1 .. N (h[0] unused).
double realisation_error(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                         const Eigen::VectorXd& c, const std::vector<double>& h) {
  Eigen::VectorXd x = b;
  double err2 = 0, ref2 = 0;
  for (std::size_t m = 1; m < h.size(); ++m) {
    const double fit = c.dot(x);
    err2 += (fit - h[m]) * (fit - h[m]);
    ref2 += h[m] * h[m];
    x = a * x;
  }
  return std::sqrt(err2 / ref2);
}

// Kung's method on the Markov parameters h_1 .. h_N: the balanced realisation of the smallest
// order meeting the tolerance with all poles inside the unit circle.
RadiationPairRealisation realise(const std::vector<double>& h, int row, int col,
                                 const StateSpaceFitOptions& o) {
  const int n = int(h.size()) - 1;
  // The Hankel matrix spans the whole response (up to 2 x 600 samples) so that its slow part is
  // seen as well as its fast one.
  const int rows = std::min(n / 2, 600);
  const int cols = std::min(n - rows + 1, 600);
  if (rows < 3)
    throw std::runtime_error(
        "state-space fit: the impulse response is too short (fewer than 6 samples)");
  Eigen::MatrixXd hankel(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int s = 0; s < cols; ++s)
      hankel(r, s) = h[1 + std::size_t(r) + std::size_t(s)];
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(hankel, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();

  RadiationPairRealisation best;
  best.row = row, best.col = col;
  best.relative_error = std::numeric_limits<double>::infinity();
  const int top = std::min<int>(o.max_order, int(sigma.size()) - 1);
  for (int order = 1; order <= top; ++order) {
    if (sigma[order - 1] <= 1e-14 * sigma[0])
      break; // beyond the Hankel matrix's numerical rank
    const Eigen::VectorXd root = sigma.head(order).cwiseSqrt();
    const Eigen::MatrixXd observability = svd.matrixU().leftCols(order) * root.asDiagonal();
    const Eigen::MatrixXd controllability =
        root.asDiagonal() * svd.matrixV().leftCols(order).transpose();
    // Shift invariance of the observability matrix: O_down = O_up A.
    const Eigen::MatrixXd a = observability.topRows(rows - 1).colPivHouseholderQr().solve(
        observability.bottomRows(rows - 1));
    const Eigen::VectorXd b = controllability.col(0);
    const Eigen::VectorXd c = observability.row(0).transpose();
    const double radius = a.eigenvalues().cwiseAbs().maxCoeff();
    if (!(radius < 1))
      continue; // an unstable realisation would make the memory grow
    const double err = realisation_error(a, b, c, h);
    if (err < best.relative_error)
      best.a = a, best.b = b, best.c = c, best.relative_error = err;
    if (err <= o.tolerance)
      return best;
  }
  throw std::runtime_error(std::string("state-space fit of the radiation impulse response K(") +
                           kDofNames[row] + ", " + kDofNames[col] +
                           "): no stable realisation of order <= " + std::to_string(o.max_order) +
                           " meets the tolerance " + std::to_string(o.tolerance) +
                           " (best relative error " + std::to_string(best.relative_error) +
                           "); raise ship.state_space_order or ship.state_space_tolerance");
}

} // namespace

RadiationStateSpace fit_radiation_state_space(const std::vector<Matrix6>& kernel, double dt,
                                              const StateSpaceFitOptions& options) {
  if (!(dt > 0))
    throw std::invalid_argument("fit_radiation_state_space: dt must be positive");
  RadiationStateSpace ss;
  ss.dt = dt;
  if (kernel.size() < 2)
    return ss;
  auto markov = [&](int i, int j) {
    std::vector<double> h(kernel.size());
    for (std::size_t m = 0; m < kernel.size(); ++m)
      h[m] = dt * kernel[m](i, j);
    return h;
  };
  auto norm = [&](int i, int j) {
    double s = 0;
    for (std::size_t m = 1; m < kernel.size(); ++m)
      s += kernel[m](i, j) * kernel[m](i, j);
    return std::sqrt(s);
  };
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double scale = std::sqrt(norm(i, i) * norm(j, j));
      const double own = norm(i, j);
      if (own == 0 || own <= 1e-6 * scale)
        continue;
      ss.pairs.push_back(realise(markov(i, j), i, j, options));
    }
  return ss;
}

std::vector<Matrix6> realised_kernel(const RadiationStateSpace& ss, const Matrix6& k0,
                                     std::size_t count) {
  std::vector<Matrix6> k(count, Matrix6::Zero());
  if (count == 0)
    return k;
  k[0] = k0;
  for (const auto& p : ss.pairs) {
    Eigen::VectorXd x = p.b;
    for (std::size_t m = 1; m < count; ++m) {
      k[m](p.row, p.col) = p.c.dot(x) / ss.dt;
      x = p.a * x;
    }
  }
  return k;
}

} // namespace shipslosh::ship
