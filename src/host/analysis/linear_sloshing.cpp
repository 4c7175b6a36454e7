#include "host/analysis/linear_sloshing.hpp"

#include <cmath>

namespace shipslosh::analysis {

double natural_frequency(int n, double l, double h, double g) {
  const double k = n * M_PI / l;
  return std::sqrt(g * k * std::tanh(k * h));
}

double forced_sway_elevation(double y, double t, double a, double sigma, double l, double h,
                             double g, int modes) {
  double zeta = 0;
  for (int n = 1; n <= modes; ++n) {
    const double k = (2 * n - 1) * M_PI / l;
    const double w2 = g * k * std::tanh(k * h), w = std::sqrt(w2);
    const double c = 4 * ((n % 2) ? 1.0 : -1.0) / (l * k * k);
    const double amp = (w2 / g) * c * a * sigma * sigma / (w2 - sigma * sigma);
    zeta += amp * (std::sin(sigma * t) - (sigma / w) * std::sin(w * t)) * std::sin(k * y);
  }
  return zeta;
}

}  // namespace shipslosh::analysis
