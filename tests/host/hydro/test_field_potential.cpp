// Field potentials from the direct solution (FrequencySolver::set_field_points) against what they
// must satisfy: the radiated waves far away carry the energy the damping takes out (deep water
// and finite depth, each with its group velocity), and inside the body the representation
// vanishes (the extinction theorem), for radiation and diffraction alike.
#include "host/hydro/radiation.hpp"
#include "host/mesh/panel_mesh.hpp"

#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

using namespace shipslosh;

namespace {

// B_jj from the far field: the power radiated by unit velocity, B_jj / 2, crosses a circle of
// radius R as (1/2) rho g c_g R int |eta|^2 d theta, eta = (i omega / g) phi on z = 0.
double far_field_damping(const mesh::PanelMesh& body, double depth, double omega, double R,
                         int mode) {
  const double rho = 1025, g = 9.81;
  hydro::FrequencySolver solver(body, false, true, depth);
  const int n = 32;
  std::vector<std::array<double, 3>> circle;
  for (int q = 0; q < n; ++q)
    circle.push_back(
        {R * std::cos(2 * M_PI * (q + 0.5) / n), R * std::sin(2 * M_PI * (q + 0.5) / n), 0.0});
  solver.set_field_points(circle);
  const auto f = solver.solve(omega, {}, rho, g);
  const double k = hydro::wavenumber(omega, g, depth);
  const double cg = std::isfinite(depth)
                        ? omega / (2 * k) * (1 + 2 * k * depth / std::sinh(2 * k * depth))
                        : g / (2 * omega);
  double sum = 0;
  for (int q = 0; q < n; ++q)
    sum += std::norm(omega / g * f.field_radiation(q, mode));
  const double far = rho * g * cg * R * sum * 2 * M_PI / n;
  std::printf("far-field damping, mode %d, kR = %.0f: %.6g against B = %.6g (%+.2f %%)\n", mode,
              k * R, far, f.radiation.damping(mode, mode),
              100 * (far / f.radiation.damping(mode, mode) - 1));
  return far / f.radiation.damping(mode, mode);
}

} // namespace

TEST_CASE("the radiated field carries the damping's energy to infinity",
          "[hydro][field][validation]") {
  // Hemisphere (588 panels) at ka = 1 in deep water, heave and surge, kR = 30; the truncated
  // cylinder (1200 graded panels) in 10 m of water at K = 0.2 (Kh = 2), heave, k0 R = 31. The
  // circle's 32 points integrate the cos^2 of surge exactly; at kR = 30 the far-field form is
  // good to ~1e-4, so the tolerance is the panels' consistency between field and force: 1 %.
  const auto hemisphere = mesh::cubed_hemisphere(1, 14);
  CHECK(std::abs(far_field_damping(hemisphere, hydro::deep_water, std::sqrt(9.81), 30, 2) - 1) <
        0.01);
  CHECK(std::abs(far_field_damping(hemisphere, hydro::deep_water, std::sqrt(9.81), 30, 0) - 1) <
        0.01);
  const auto cylinder = mesh::vertical_cylinder(1, 0.5, 60, 8, 12, true);
  CHECK(std::abs(far_field_damping(cylinder, 10, std::sqrt(0.2 * 9.81), 150, 2) - 1) < 0.01);
}

TEST_CASE("inside the body the representation of the field vanishes",
          "[hydro][field][validation]") {
  // Points well inside the hemisphere: the representation of a radiating potential vanishes
  // there, so its value is the discretisation's error, and it must be small against the
  // potentials outside (radiation; and diffraction: the total wave inside is the incident one).
  const double rho = 1025, g = 9.81, omega = std::sqrt(1.0 * g);
  const auto hemisphere = mesh::cubed_hemisphere(1, 14);
  hydro::FrequencySolver solver(hemisphere);
  solver.set_field_points({{0, 0, -0.3}, {0.3, 0.2, -0.5}, {-0.2, 0.1, -0.1}, {3, 0, -0.2}});
  const auto f = solver.solve(omega, {0.0, 0.7}, rho, g);
  // Outside (the last point) the same representation gives a potential of the body's size.
  const std::vector<std::array<double, 3>> inside = {
      {0, 0, -0.3}, {0.3, 0.2, -0.5}, {-0.2, 0.1, -0.1}};
  const double headings[2] = {0.0, 0.7}, K = omega * omega / g;
  auto incident = [&](const std::array<double, 3>& x, double beta) {
    const std::complex<double> I(0, 1);
    return -(I * g / omega) * std::exp(K * x[2]) *
           std::exp(I * K * (x[0] * std::cos(beta) + x[1] * std::sin(beta)));
  };
  const double heave_scale = std::abs(f.field_radiation(3, 2));
  const double scattered_scale = std::abs(f.field_wave(3, 0) - incident({3, 0, -0.2}, 0.0));
  REQUIRE(heave_scale > 0.05);
  REQUIRE(scattered_scale > 0.05);
  double worst_radiation = 0, worst_scattered = 0;
  for (int p = 0; p < 3; ++p) {
    for (int mode = 0; mode < 6; ++mode) {
      worst_radiation =
          std::max(worst_radiation, std::abs(f.field_radiation(p, mode)) / heave_scale);
      CHECK(std::abs(f.field_radiation(p, mode)) < 5e-3 * heave_scale);
    }
    for (int h = 0; h < 2; ++h) {
      const double scattered =
          std::abs(f.field_wave(p, h) - incident(inside[std::size_t(p)], headings[h]));
      worst_scattered = std::max(worst_scattered, scattered / scattered_scale);
      CHECK(scattered < 5e-3 * scattered_scale);
    }
  }
  std::printf(
      "inside the hemisphere: radiation %.2e, scattered wave %.2e of their size at 3a outside\n",
      worst_radiation, worst_scattered);
}
