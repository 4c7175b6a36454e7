// A truncated vertical cylinder in finite depth against the semi-analytic (matched eigenfunction)
// heave coefficients of docs/references.md §2: R = 1, draft 0.5, depth 10,
// a33 = A33 / (rho pi R^2 d), b33 = B33 / (rho omega pi R^2 d) at K = omega^2 / g = 0.2 ... 2.
// Plus what finite depth must keep: reciprocity, B >= 0, Haskind's excitation, the symmetric
// and whole meshes agreeing, the deep-water limit, and the energy (Haskind-Newman) relation with
// the group velocity of the finite depth.
#include "host/hydro/radiation.hpp"
#include "host/mesh/panel_mesh.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace shipslosh;

namespace {
constexpr double radius = 1, draft = 0.5, depth = 10, rho = 1025, g = 9.81;
}

TEST_CASE("a truncated cylinder in finite depth matches the matched-eigenfunction solution",
          "[hydro][radiation][depth][validation]") {
  struct Reference {
    double K, a33, b33;
  };
  const Reference reference[] = {
      {0.2, 1.4431, 0.3461}, {0.5, 1.1732, 0.4280}, {1.0, 0.9739, 0.2835}, {2.0, 0.9604, 0.0829}};
  // 60 panels round, 8 down the side, 12 rings on the bottom, graded towards the corner: 1200
  // panels, solved in quarters. (Uniform spacing converges about twice as slowly, the error
  // being at the corner; docs/validation.md has the convergence to 4800 panels.)
  const auto cylinder = mesh::vertical_cylinder(radius, draft, 60, 8, 12, true);
  const hydro::FrequencySolver shallow(cylinder, false, true, depth), deep(cylinder);
  const double scale = rho * M_PI * radius * radius * draft;
  for (const Reference& r : reference) {
    const double omega = std::sqrt(r.K * g);
    const hydro::FrequencyResult f = shallow.solve(omega, {0.0}, rho, g);
    const hydro::RadiationResult d = deep.solve(omega, {}, rho, g).radiation;
    const double a33 = f.radiation.added_mass(2, 2) / scale,
                 b33 = f.radiation.damping(2, 2) / (omega * scale);
    const double a33_deep = d.added_mass(2, 2) / scale,
                 b33_deep = d.damping(2, 2) / (omega * scale);
    std::printf("cylinder in depth 10, %zu panels, K = %.1f: a33 %.4f (ref %.4f, %+.2f %%; deep "
                "water %.4f), "
                "b33 %.4f (ref %.4f, %+.2f %%; deep water %.4f)\n",
                cylinder.size(), r.K, a33, r.a33, 100 * (a33 / r.a33 - 1), a33_deep, b33, r.b33,
                100 * (b33 / r.b33 - 1), b33_deep);
    // Check 3's 1 % at this size for a33; b33, which falls to a tenth of a33 at K = 2 and carries
    // the corner's error with its full weight there, to 2 % (measured 0.1-0.5 % and 0.4-1.6 %).
    CHECK(std::abs(a33 / r.a33 - 1) < 0.01);
    CHECK(std::abs(b33 / r.b33 - 1) < 0.02);
    // The depth is felt: at K = 0.2 (Kh = 2) deep water is 0.8 % off in a33 and 5.3 % in b33,
    // and finite depth must bring both at least four times closer.
    if (r.K < 0.3) {
      CHECK(std::abs(a33 - r.a33) < 0.25 * std::abs(a33_deep - r.a33));
      CHECK(std::abs(b33 - r.b33) < 0.25 * std::abs(b33_deep - r.b33));
    }
    // Reciprocity and energy (relative to the largest diagonal term of each matrix: surge and
    // pitch dominate the damping at K = 2).
    const double a_scale = f.radiation.added_mass.diagonal().head<3>().cwiseAbs().maxCoeff();
    const double b_scale = f.radiation.damping.diagonal().head<3>().cwiseAbs().maxCoeff();
    for (int k = 0; k < 6; ++k) {
      CHECK(f.radiation.damping(k, k) >= -1e-6 * b_scale);
      for (int l = 0; l < 6; ++l) {
        CHECK(std::abs(f.radiation.added_mass(k, l) - f.radiation.added_mass(l, k)) <
              2e-3 * a_scale);
        CHECK(std::abs(f.radiation.damping(k, l) - f.radiation.damping(l, k)) < 2e-3 * b_scale);
      }
    }
    // Haskind's excitation (from the radiation potentials and the finite-depth incident wave)
    // against the diffraction solution, heave and surge: within 2 %.
    for (int k : {0, 2}) {
      const auto haskind = f.excitation.haskind[0](k), direct = f.excitation.total[0](k);
      CHECK(std::abs(haskind - direct) < 0.02 * std::abs(direct));
    }
    // Haskind-Newman in depth h: B_jj = k / (8 pi rho g c_g) int |X_j|^2 d beta, with the group
    // velocity c_g = (omega / 2k)(1 + 2kh / sinh 2kh); axisymmetric heave: |X3| the same at every
    // heading, so B33 = k |X3|^2 / (4 rho g c_g).
    const double k = hydro::wavenumber(omega, g, depth);
    const double cg = omega / (2 * k) * (1 + 2 * k * depth / std::sinh(2 * k * depth));
    const double b33_energy = k * std::norm(f.excitation.total[0](2)) / (4 * rho * g * cg);
    std::printf("  Haskind-Newman B33 %.5g vs direct %.5g (%+.2f %%)\n", b33_energy,
                f.radiation.damping(2, 2), 100 * (b33_energy / f.radiation.damping(2, 2) - 1));
    CHECK(std::abs(b33_energy / f.radiation.damping(2, 2) - 1) < 0.02);
  }
}

TEST_CASE("finite depth: symmetric and whole meshes agree, deep water is the limit",
          "[hydro][radiation][depth][validation]") {
  const auto cylinder = mesh::vertical_cylinder(radius, draft, 24, 3, 5);
  const hydro::FrequencySolver quarters(cylinder, false, true, depth),
      whole(cylinder, false, false, depth);
  CHECK(quarters.system_size() * 4 == whole.system_size());
  const double omega = std::sqrt(0.5 * g);
  const hydro::FrequencyResult a = quarters.solve(omega, {0.3}, rho, g),
                               b = whole.solve(omega, {0.3}, rho, g);
  for (int k = 0; k < 6; ++k) {
    for (int l = 0; l < 6; ++l) {
      CHECK(std::abs(a.radiation.added_mass(k, l) - b.radiation.added_mass(k, l)) <
            1e-8 * b.radiation.added_mass(2, 2));
      CHECK(std::abs(a.radiation.damping(k, l) - b.radiation.damping(k, l)) <
            1e-8 * b.radiation.damping(2, 2));
    }
    CHECK(std::abs(a.excitation.total[0](k) - b.excitation.total[0](k)) <
          1e-8 * std::abs(b.excitation.total[0](2)));
  }
  // At K h = 40 the bottom is felt only through the static images, of relative size
  // (draft / h)^3 ~ 1e-4 at 40 m: A and B of deep water to 1e-3.
  const hydro::FrequencySolver very_deep(cylinder, false, true, 400), deep(cylinder);
  const double omega_high = std::sqrt(0.1 * g);
  const auto far = very_deep.solve(omega_high, {}, rho, g).radiation,
             ref = deep.solve(omega_high, {}, rho, g).radiation;
  CHECK(std::abs(far.added_mass(2, 2) / ref.added_mass(2, 2) - 1) < 1e-3);
  CHECK(std::abs(far.damping(2, 2) / ref.damping(2, 2) - 1) < 1e-3);
  CHECK(std::abs(far.added_mass(0, 0) / ref.added_mass(0, 0) - 1) < 1e-3);
  // The infinite-frequency added mass: the depth's images raise it, less as h grows.
  const auto a_inf_10 = hydro::infinite_frequency_added_mass(cylinder, rho, depth);
  const auto a_inf_400 = hydro::infinite_frequency_added_mass(cylinder, rho, 400);
  const auto a_inf_deep = hydro::infinite_frequency_added_mass(cylinder, rho);
  std::printf("cylinder A33(inf): depth 10 %.6g, depth 400 %.6g, deep %.6g\n", a_inf_10(2, 2),
              a_inf_400(2, 2), a_inf_deep(2, 2));
  CHECK(std::abs(a_inf_400(2, 2) / a_inf_deep(2, 2) - 1) < 1e-4);
  CHECK(a_inf_10(2, 2) > a_inf_400(2, 2));
}

TEST_CASE("finite depth refuses a body that reaches the bottom", "[hydro][depth]") {
  const auto cylinder = mesh::vertical_cylinder(radius, draft, 12, 2, 2);
  CHECK_THROWS_AS(hydro::FrequencySolver(cylinder, false, true, 0.4), std::invalid_argument);
}
