// Incident waves for the time-domain ship model: regular
// waves and irregular seas from a JONSWAP spectrum (DNV-RP-C205), as sums of components
//   zeta(t, x, y) = sum_n a_n cos(omega_n t - k_n (x cos b + y sin b) - eps_n),
// k_n tanh(k_n h) = omega_n^2 / g (k_n = omega_n^2 / g in deep water, the default).
#pragma once

#include <cstdint>
#include <vector>

namespace shipslosh::ship {

struct WaveComponent {
  double amplitude = 0; // [m]
  double omega = 0;     // [rad/s]
  double phase = 0;     // eps [rad]
  double heading = 0;   // direction of travel from +x [rad]
};

struct JonswapSpec {
  double hs = 1;      // significant wave height [m]
  double tp = 10;     // peak period [s]
  double gamma = 3.3; // peak enhancement
  double heading = 0; // [rad]
  int components = 200;
  double omega_min_factor = 0.3, omega_max_factor = 4.0; // range in units of omega_p
  std::uint64_t seed = 1;
  // Short-crested seas: D(theta) = c(n) cos^n(theta - heading) over |theta - heading| <= pi/2
  // (DNV-RP-C205 3.5.8), n = spreading_exponent (0: long-crested), in `directions` equal bins.
  double spreading_exponent = 0;
  int directions = 1;
};

// The share of the energy in each of `count` equal direction bins across the half-plane
// |theta - heading| <= pi/2 for the cos^n spreading function, and the bins' centres (relative to
// the mean heading) [rad]. The shares are the exact bin integrals of D; they sum to 1.
struct DirectionBins {
  std::vector<double> offset, weight;
};
DirectionBins cosine_power_spreading(double exponent, int count);

// S(omega) [m^2 s / rad] of DNV-RP-C205: S_J = (1 - 0.287 ln gamma) S_PM gamma^exp(...),
// S_PM = (5/16) Hs^2 wp^4 w^-5 exp(-1.25 (wp/w)^4), sigma = 0.07 (w <= wp) or 0.09.
double jonswap_density(double omega, double hs, double tp, double gamma);

class WaveField {
public:
  WaveField() = default;
  explicit WaveField(std::vector<WaveComponent> components, double g = 9.81)
      : components_(std::move(components)), g_(g) {}
  static WaveField regular(double amplitude, double omega, double heading, double g = 9.81);
  // Equal frequency spacing with random phases (seeded: the same seed gives the same sea);
  // each component's frequency is jittered inside its bin so the record does not repeat. With
  // spreading, every (frequency, direction) bin is a component with its own frequency and phase.
  static WaveField jonswap(const JonswapSpec& spec, double g = 9.81);

  // Water depth [m] for the dispersion relation (infinite: deep water), as the hull's database.
  void set_depth(double depth);
  double elevation(double t, double x = 0, double y = 0) const;
  const std::vector<WaveComponent>& components() const { return components_; }

private:
  std::vector<WaveComponent> components_;
  double g_ = 9.81;
  std::vector<double> wavenumbers_; // per component; empty: deep water
};

} // namespace shipslosh::ship
