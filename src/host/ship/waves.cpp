#include "host/ship/waves.hpp"

#include "host/hydro/radiation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace shipslosh::ship {

double jonswap_density(double omega, double hs, double tp, double gamma) {
  if (omega <= 0)
    return 0;
  const double wp = 2 * M_PI / tp;
  const double pm = 5.0 / 16 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) *
                    std::exp(-1.25 * std::pow(wp / omega, 4));
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double r = std::exp(-(omega - wp) * (omega - wp) / (2 * sigma * sigma * wp * wp));
  return (1 - 0.287 * std::log(gamma)) * pm * std::pow(gamma, r);
}

WaveField WaveField::regular(double amplitude, double omega, double heading, double g) {
  return WaveField({{amplitude, omega, 0, heading}}, g);
}

DirectionBins cosine_power_spreading(double exponent, int count) {
  if (count < 1 || exponent < 0)
    throw std::invalid_argument("cosine_power_spreading: needs count >= 1, exponent >= 0");
  DirectionBins bins;
  if (count == 1 || exponent == 0) {
    if (count != 1)
      throw std::invalid_argument(
          "cosine_power_spreading: several directions need an exponent > 0");
    return {{0.0}, {1.0}};
  }
  const double width = M_PI / count;
  double total = 0;
  for (int k = 0; k < count; ++k) {
    const double lo = -0.5 * M_PI + k * width;
    // Gauss-Legendre, 8 points per bin: the bin integral of cos^n to far below the fit of any test.
    static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                0.9602898564975363};
    static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                0.1012285362903763};
    double integral = 0;
    for (int q = 0; q < 4; ++q)
      for (const double sign : {-1.0, 1.0}) {
        const double theta = lo + 0.5 * width * (1 + sign * x[q]);
        integral += 0.5 * width * w[q] * std::pow(std::max(0.0, std::cos(theta)), exponent);
      }
    bins.offset.push_back(lo + 0.5 * width);
    bins.weight.push_back(integral);
    total += integral;
  }
  for (double& v : bins.weight)
    v /= total;
  return bins;
}

WaveField WaveField::jonswap(const JonswapSpec& s, double g) {
  if (s.components < 1 || s.hs <= 0 || s.tp <= 0 || s.gamma < 1)
    throw std::invalid_argument("jonswap: needs components >= 1, Hs > 0, Tp > 0, gamma >= 1");
  const DirectionBins bins = cosine_power_spreading(s.spreading_exponent, s.directions);
  const double wp = 2 * M_PI / s.tp;
  const double w0 = s.omega_min_factor * wp, w1 = s.omega_max_factor * wp;
  const double dw = (w1 - w0) / s.components;
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WaveComponent> c;
  for (int n = 0; n < s.components; ++n)
    for (std::size_t k = 0; k < bins.weight.size(); ++k) {
      const double w = w0 + (n + unit(rng)) * dw;
      const double phase = 2 * M_PI * unit(rng);
      c.push_back({std::sqrt(2 * jonswap_density(w, s.hs, s.tp, s.gamma) * dw * bins.weight[k]), w,
                   phase, s.heading + bins.offset[k]});
    }
  return WaveField(std::move(c), g);
}

void WaveField::set_depth(double depth) {
  wavenumbers_.clear();
  if (!std::isfinite(depth))
    return;
  for (const auto& c : components_)
    wavenumbers_.push_back(hydro::wavenumber(c.omega, g_, depth));
}

double WaveField::elevation(double t, double x, double y) const {
  double z = 0;
  for (std::size_t n = 0; n < components_.size(); ++n) {
    const WaveComponent& c = components_[n];
    const double k = wavenumbers_.empty() ? c.omega * c.omega / g_ : wavenumbers_[n];
    z += c.amplitude *
         std::cos(c.omega * t - k * (x * std::cos(c.heading) + y * std::sin(c.heading)) - c.phase);
  }
  return z;
}

} // namespace shipslosh::ship
