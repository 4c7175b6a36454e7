#include "host/analysis/linear_sloshing.hpp"

#include <cmath>
#include <utility>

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

double forced_sway_force(double t, double a, double sigma, double l, double h, double g, double rho,
                         int modes) {
  const double eta1_dd = -a * sigma * sigma * std::sin(sigma * t);
  double sloshing = 0;
  for (int n = 1; n <= modes; ++n) {
    const double k = (2 * n - 1) * M_PI / l;
    const double w2 = g * k * std::tanh(k * h), w = std::sqrt(w2);
    const double c = 4 * ((n % 2) ? 1.0 : -1.0) / (l * k * k);
    // zeta_n'' + w2 zeta_n = -(w2/g) c eta1'' = F sin(sigma t), from rest.
    const double F = (w2 / g) * c * a * sigma * sigma;
    const double zeta =
        F / (w2 - sigma * sigma) * (std::sin(sigma * t) - (sigma / w) * std::sin(w * t));
    const double zeta_dd = F * std::sin(sigma * t) - w2 * zeta;
    sloshing += c * zeta_dd / (2 * h);
  }
  return -rho * l * h * (eta1_dd + sloshing);
}

double torsion_constant(double a, double b) {
  if (a < b)
    std::swap(a, b);
  double sum = 0;
  for (int n = 1; n < 200; n += 2)
    sum += std::tanh(n * M_PI * a / (2 * b)) / std::pow(n, 5);
  return a * b * b * b * (1.0 / 3 - 64 / std::pow(M_PI, 5) * (b / a) * sum);
}

double stokes_joukowski_inertia(double l, double h, double rho) {
  const double polar = l * h * (l * l + h * h) / 12;
  return rho * (polar - torsion_constant(l, h)) + rho * l * h * 0.25 * h * h;
}

double forced_roll_moment(double t, double theta0, double sigma, double l, double h, double g,
                          double rho, int modes) {
  const double theta = theta0 * std::sin(sigma * t), theta_dd = -sigma * sigma * theta;
  const double mass = rho * l * h;
  double moment = -stokes_joukowski_inertia(l, h, rho) * theta_dd - mass * g * 0.5 * h * theta;
  for (int n = 1; n <= modes; ++n) {
    const double k = (2 * n - 1) * M_PI / l;
    const double w2 = g * k * std::tanh(k * h), w = std::sqrt(w2);
    const double c = 4 * ((n % 2) ? 1.0 : -1.0) / (l * k * k);
    const double S = (2 / k) * std::tanh(0.5 * k * h);
    // zeta'' + w2 zeta = F sin(sigma t), F = -(w2/g) c theta0 (g - S sigma^2), from rest.
    const double F = -(w2 / g) * c * theta0 * (g - S * sigma * sigma);
    const double zeta =
        F / (w2 - sigma * sigma) * (std::sin(sigma * t) - (sigma / w) * std::sin(w * t));
    const double zeta_dd = F * std::sin(sigma * t) - w2 * zeta;
    moment -= 0.5 * rho * l * c * (S * zeta_dd + g * zeta);
  }
  return moment;
}

std::array<std::array<double, 3>, 3> tank_transfer(const TankSection& t, double sigma, double g,
                                                   int modes) {
  const double l = t.breadth, h = t.depth, rho = t.density, zs = t.surface_height;
  const double mass = rho * l * h; // per unit length
  const double s2 = sigma * sigma;
  std::array<std::array<double, 3>, 3> T{};
  // One column per unit motion of O: sway, heave, roll (for e^{-i sigma t}, x'' = -sigma^2 x).
  for (int col = 0; col < 3; ++col) {
    const double y = col == 0, z = col == 1, phi = col == 2;
    const double ys = y - zs * phi; // sway of O'
    double force_modes = 0, moment_modes = 0;
    for (int n = 1; n <= modes; ++n) {
      const double k = (2 * n - 1) * M_PI / l;
      const double w2 = g * k * std::tanh(k * h);
      const double c = 4 * ((n % 2) ? 1.0 : -1.0) / (l * k * k);
      const double S = (2 / k) * std::tanh(0.5 * k * h);
      const double zeta = -(w2 / g) * c * (-s2 * ys + g * phi - S * s2 * phi) / (w2 - s2);
      force_modes += c * zeta;
      moment_modes += c * (g - S * s2) * zeta;
    }
    // F_y = -m (y_s'' + (h/2) phi'' + sum c_n zeta_n'' / (2h)): the liquid's momentum.
    const double fy =
        t.length * (mass * s2 * (ys + 0.5 * h * phi) + 0.5 * rho * l * s2 * force_modes);
    const double fz = t.length * mass * s2 * z;
    // About O': Stokes-Joukowski inertia, the weight hanging h/2 below, the sway's pull on it and
    // the modes; to O: minus z_s F_y, plus the weight's arm z_s phi as O' moves sideways.
    const double mo =
        t.length * (stokes_joukowski_inertia(l, h, rho) * s2 * phi - mass * g * 0.5 * h * phi +
                    mass * 0.5 * h * s2 * ys - 0.5 * rho * l * moment_modes) -
        zs * fy + t.length * mass * g * zs * phi;
    T[0][col] = fy;
    T[1][col] = fz;
    T[2][col] = mo;
  }
  return T;
}

} // namespace shipslosh::analysis
