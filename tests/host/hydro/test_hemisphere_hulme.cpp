// Floating hemisphere in heave against Hulme (1982), deep water, by the
// potential formulation with the free-surface Green function; plus symmetry and sign checks of
// the coefficient matrices. Frequencies below the first irregular frequency
// (ka ~ 2.5; the interior lid that removes it is not implemented yet).
#include "host/hydro/radiation.hpp"
#include "host/mesh/panel_mesh.hpp"
#include "host/ship/hydro_database.hpp"
#include "paths.hpp"

#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace shipslosh;

namespace {
// ka -> (a33, b33), a33 = A33 / (rho 2/3 pi a^3), b33 = B33 / (rho omega 2/3 pi a^3).
std::map<double, std::pair<double, double>> hulme_table() {
  std::ifstream in(std::string(SHIPSLOSH_SOURCE_DIR) +
                   "/tests/data/hulme1982_hemisphere_heave.dat");
  std::map<double, std::pair<double, double>> t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream s(line);
    double ka, a, b;
    if (s >> ka >> a >> b)
      t[ka] = {a, b};
  }
  return t;
}
} // namespace

TEST_CASE("a floating hemisphere in heave matches Hulme", "[hydro][radiation][validation]") {
  const auto table = hulme_table();
  REQUIRE(table.size() > 20);
  const double a = 1, rho = 1025, g = 9.81, volume = 2.0 / 3 * M_PI * a * a * a;
  const auto hemisphere = mesh::cubed_hemisphere(a, 14); // 588 panels, full body
  for (double ka : {0.1, 0.5, 1.0, 1.4, 2.0}) {
    const auto [a_ref, b_ref] = table.at(ka);
    const double omega = std::sqrt(ka * g / a);
    const auto r = hydro::radiation(hemisphere, omega, rho, g);
    const double a33 = r.added_mass(2, 2) / (rho * volume);
    const double b33 = r.damping(2, 2) / (rho * omega * volume);
    std::printf("hemisphere %zu panels, ka = %.1f: a33 %.4f (Hulme %.4f, %+.2f %%), b33 %.4f "
                "(Hulme %.4f, %+.2f %%)\n",
                hemisphere.size(), ka, a33, a_ref, 100 * (a33 / a_ref - 1), b33, b_ref,
                100 * (b33 / b_ref - 1));
    // Within 1 % of Hulme at ~500 panels on the full body.
    CHECK(std::abs(a33 / a_ref - 1) < 0.01);
    CHECK(std::abs(b33 / b_ref - 1) < 0.01);
    // Reciprocity and energy: A and B symmetric, B_jj >= 0.
    for (int k = 0; k < 6; ++k) {
      CHECK(r.damping(k, k) >= -1e-6 * r.damping(2, 2));
      for (int l = 0; l < 6; ++l) {
        CHECK(std::abs(r.added_mass(k, l) - r.added_mass(l, k)) < 2e-3 * r.added_mass(2, 2));
        CHECK(std::abs(r.damping(k, l) - r.damping(l, k)) < 2e-3 * r.damping(2, 2));
      }
    }
  }
}

TEST_CASE("excitation by diffraction agrees with Haskind, and damping with Haskind-Newman",
          "[hydro][excitation][validation]") {
  // Haskind excitation versus diffraction within 2 %, Haskind-Newman damping
  // B_jj = K omega / (4 pi rho g^2) int |X_j(b)|^2 db within 2 %. The hemisphere is axisymmetric:
  // |X_3| does not depend on the heading and X_1(b) = X_1(0) cos b.
  const double a = 1, rho = 1025, g = 9.81;
  const auto hemisphere = mesh::cubed_hemisphere(a, 12);
  for (double ka : {0.5, 1.0}) {
    const double omega = std::sqrt(ka * g / a), K = omega * omega / g;
    const auto f = hydro::solve_frequency(hemisphere, omega, {0.0, 0.5}, rho, g);
    for (int h = 0; h < 2; ++h)
      for (int k : {0, 2}) {
        const auto direct = f.excitation.total[h](k), haskind = f.excitation.haskind[h](k);
        INFO("ka " << ka << " heading " << h << " mode " << k << ": " << direct << " vs "
                   << haskind);
        std::printf("ka = %.1f, heading %d, mode %d: diffraction vs Haskind %.2e\n", ka, h, k,
                    std::abs(direct - haskind) / std::abs(direct));
        CHECK(std::abs(direct - haskind) < 0.02 * std::abs(direct));
      }
    const double x3 = std::abs(f.excitation.total[0](2)), x1 = std::abs(f.excitation.total[0](0));
    const double b33 = K * omega * x3 * x3 / (2 * rho * g * g);
    const double b11 = K * omega * x1 * x1 / (4 * rho * g * g);
    std::printf(
        "ka = %.1f: |X3| = %.4g N/m, Haskind-Newman B33 %.5g vs %.5g (%+.2f %%), B11 %.5g vs %.5g "
        "(%+.2f %%)\n",
        ka, x3, b33, f.radiation.damping(2, 2), 100 * (b33 / f.radiation.damping(2, 2) - 1), b11,
        f.radiation.damping(0, 0), 100 * (b11 / f.radiation.damping(0, 0) - 1));
    CHECK(std::abs(b33 / f.radiation.damping(2, 2) - 1) < 0.02);
    CHECK(std::abs(b11 / f.radiation.damping(0, 0) - 1) < 0.02);
  }
}

TEST_CASE("the infinite-frequency limit of a hemisphere", "[hydro][radiation][validation]") {
  // docs/references.md §2: heave a33 -> 0.5 as omega -> infinity (the double-body half sphere).
  const double rho = 1025, volume = 2.0 / 3 * M_PI;
  const auto A = hydro::infinite_frequency_added_mass(mesh::cubed_hemisphere(1, 14), rho);
  const double a33 = A(2, 2) / (rho * volume);
  std::printf("hemisphere, infinite frequency: a33 %.4f (exact 0.5)\n", a33);
  CHECK(std::abs(a33 / 0.5 - 1) < 0.01);
}

TEST_CASE("a symmetric half mesh gives the full mesh's coefficients", "[hydro][symmetry]") {
  // The half (y >= 0) and the quarter (also x >= 0) of a box barge against the full barge solved
  // whole, at an oblique heading (every mode excited). The half is solved as two systems of half
  // the unknowns (even and odd in y), the quarter as four of a quarter (even and odd in x and
  // y): the same answer to round-off. The full mesh given as it is is found symmetric in both.
  const auto full = mesh::box(4, 2, 1, 8, 4, 2);
  const double omega = 2.0, rho = 1025, g = 9.81;
  const hydro::FrequencySolver whole(full, false, false);
  REQUIRE(whole.system_size() == int(full.size()));
  CHECK(hydro::FrequencySolver(full).system_size() * 4 == int(full.size()));
  const auto a = whole.solve(omega, {0.3}, rho, g);
  for (const bool quarter : {false, true}) {
    const auto half = mesh::symmetrize(full, quarter);
    REQUIRE(half.size() * (quarter ? 4 : 2) == full.size());
    const hydro::FrequencySolver solver(half);
    CHECK(solver.system_size() * (quarter ? 4 : 2) == int(full.size()));
    const auto b = solver.solve(omega, {0.3}, rho, g);
    for (int k = 0; k < 6; ++k) {
      for (int l = 0; l < 6; ++l) {
        CHECK(std::abs(a.radiation.added_mass(k, l) - b.radiation.added_mass(k, l)) <
              1e-8 * std::abs(a.radiation.added_mass(2, 2)));
        CHECK(std::abs(a.radiation.damping(k, l) - b.radiation.damping(k, l)) <
              1e-8 * std::abs(a.radiation.damping(2, 2)));
      }
      CHECK(std::abs(a.excitation.total[0](k) - b.excitation.total[0](k)) <
            1e-8 * std::abs(a.excitation.total[0](2)));
    }
  }
}

TEST_CASE("an interior lid removes the hemisphere's irregular frequency",
          "[hydro][radiation][validation][lid]") {
  // Without the lid the integral equation is singular near ka = 2.57 on this
  // 300-panel mesh (the interior sloshing eigenvalue): heave added mass leaves Hulme by 9 % and the
  // damping collapses there. With the lid (extended integral equation, 196 lid panels) both follow
  // Hulme smoothly through it. Tolerances: the spike must exceed 5 % without the lid; with it a33
  // within 1.5 % of Hulme (interpolated linearly between his 2.5 and 3.0: 0.1 % at most, a33 being
  // nearly straight there) and b33's second differences below 2e-4 (measured 2e-5; 0.05 at the
  // spike).
  const auto table = hulme_table();
  const double a = 1, rho = 1025, g = 9.81, volume = 2.0 / 3 * M_PI * a * a * a;
  const auto hemisphere = mesh::cubed_hemisphere(a, 10);
  const hydro::FrequencySolver plain(hemisphere, false), lidded(hemisphere, true);
  const auto [a25, b25] = table.at(2.5);
  const auto [a30, b30] = table.at(3.0);
  double worst_plain = 0, worst_lid = 0, rough_plain = 0, rough_lid = 0;
  std::vector<double> b_plain, b_lid;
  for (int k = 0; k <= 10; ++k) {
    const double ka = 2.48 + 0.02 * k, omega = std::sqrt(ka * g / a);
    const double a_ref = a25 + (a30 - a25) * (ka - 2.5) / 0.5;
    const auto p = plain.solve(omega, {}, rho, g).radiation,
               l = lidded.solve(omega, {}, rho, g).radiation;
    const double ap = p.added_mass(2, 2) / (rho * volume), al = l.added_mass(2, 2) / (rho * volume);
    b_plain.push_back(p.damping(2, 2) / (rho * omega * volume));
    b_lid.push_back(l.damping(2, 2) / (rho * omega * volume));
    std::printf("hemisphere ka = %.2f: a33 without lid %.4f (%+.2f %%), with lid %.4f (%+.2f %%); "
                "b33 %.4f, %.4f\n",
                ka, ap, 100 * (ap / a_ref - 1), al, 100 * (al / a_ref - 1), b_plain.back(),
                b_lid.back());
    worst_plain = std::max(worst_plain, std::abs(ap / a_ref - 1));
    worst_lid = std::max(worst_lid, std::abs(al / a_ref - 1));
  }
  for (std::size_t k = 1; k + 1 < b_lid.size(); ++k) {
    rough_plain = std::max(rough_plain, std::abs(b_plain[k - 1] - 2 * b_plain[k] + b_plain[k + 1]));
    rough_lid = std::max(rough_lid, std::abs(b_lid[k - 1] - 2 * b_lid[k] + b_lid[k + 1]));
  }
  std::printf("irregular frequency: worst a33 error %.2f %% without lid, %.2f %% with; b33 second "
              "difference %.1e, %.1e "
              "(%d lid panels)\n",
              100 * worst_plain, 100 * worst_lid, rough_plain, rough_lid, lidded.lid_panels());
  CHECK(worst_plain > 0.05);
  CHECK(worst_lid < 0.015);
  CHECK(rough_lid < 2e-4);
}

TEST_CASE("with the lid, away from irregular frequencies the coefficients are those without it",
          "[hydro][radiation][validation][lid]") {
  // The lid's unknowns vanish in the exact solution; discretely they are small, and the body's
  // coefficients move by what the interior identity's discretisation error feeds back. Measured
  // on 588 panels at ka = 0.5, 1 and 2: a33 and b33 within 0.21 % of the lid-free solution, |X3|
  // within 0.42 %; the difference grows with ka and shrinks with the body's panels (at ka = 5:
  // b33 +13 %, +8 %, +4.5 % from the lid-free value on 300, 588, 1200 panels, both converging on
  // Hulme; docs/validation.md). Tolerance 1 %.
  const auto table = hulme_table();
  const double a = 1, rho = 1025, g = 9.81, volume = 2.0 / 3 * M_PI * a * a * a;
  const auto hemisphere = mesh::cubed_hemisphere(a, 14);
  const hydro::FrequencySolver plain(hemisphere, false), lidded(hemisphere, true);
  for (double ka : {0.5, 1.0, 2.0}) {
    const double omega = std::sqrt(ka * g / a);
    const auto p = plain.solve(omega, {0.0}, rho, g), l = lidded.solve(omega, {0.0}, rho, g);
    const double da = l.radiation.added_mass(2, 2) / p.radiation.added_mass(2, 2) - 1;
    const double db = l.radiation.damping(2, 2) / p.radiation.damping(2, 2) - 1;
    const double dx = std::abs(l.excitation.total[0](2)) / std::abs(p.excitation.total[0](2)) - 1;
    std::printf("lid vs none, ka = %.1f: a33 %+.3f %%, b33 %+.3f %%, |X3| %+.3f %% (Hulme a33 "
                "%.4f: lid %+.2f %%)\n",
                ka, 100 * da, 100 * db, 100 * dx, table.at(ka).first,
                100 * (l.radiation.added_mass(2, 2) / (rho * volume) / table.at(ka).first - 1));
    CHECK(std::abs(da) < 0.01);
    CHECK(std::abs(db) < 0.01);
    CHECK(std::abs(dx) < 0.01);
  }
}

TEST_CASE("Ogilvie: the infinite-frequency added mass recovered from A(w) and B(w)",
          "[hydro][radiation][validation][lid]") {
  // Heave of the floating hemisphere (300 panels, with the lid so that the
  // irregular frequencies do not pollute B) over ka = 0.002 ... 8, where B33 has fallen to 4 % of
  // its peak: the Kramers-Kronig relation, B linear between the frequencies and zero beyond,
  // against the panel method's own A_inf (phi = 0 on z = 0), at every frequency of the lower half
  // of the range. Measured: within 0.60 % here (40 frequencies closer at the low end, where B
  // rises from zero: evenly spaced, the lowest frequency is 2.3 % off); within 0.35 % on 588 panels
  // and 89 frequencies. Tolerance 1 %.
  // Surge is reported, not checked: B11 is still 29 % of its peak at ka = 8, and the missing tail
  // costs 2-4 % (docs/validation.md).
  const double rho = 1025, g = 9.81;
  const auto hemisphere = mesh::cubed_hemisphere(1.0, 10);
  const hydro::FrequencySolver solver(hemisphere, true);
  ship::HydroDatabase db;
  const int count = 40;
  for (int k = 0; k < count; ++k) {
    // Closer at low frequency, where B rises from zero; B is linear between them.
    const double w = std::sqrt(8 * g) * std::pow(double(k + 1) / count, 1.5);
    const auto r = solver.solve(w, {}, rho, g).radiation;
    db.omega.push_back(w);
    db.added_mass.push_back(r.added_mass);
    db.damping.push_back(r.damping);
  }
  const auto a_inf = hydro::infinite_frequency_added_mass(hemisphere, rho);
  double worst = 0;
  for (int k = 0; k < count / 2; ++k) {
    const auto recovered = ship::kramers_kronig_infinite_added_mass(db, std::size_t(k));
    const double e3 = recovered(2, 2) / a_inf(2, 2) - 1, e1 = recovered(0, 0) / a_inf(0, 0) - 1;
    if (k % 4 == 0)
      std::printf("Ogilvie at ka = %.2f: heave A_inf %+.3f %%, surge %+.2f %% (not checked)\n",
                  db.omega[k] * db.omega[k] / g, 100 * e3, 100 * e1);
    worst = std::max(worst, std::abs(e3));
  }
  std::printf("Ogilvie: heave A_inf within %.3f %% over the lower half of the range\n",
              100 * worst);
  CHECK(worst < 0.01);
}

TEST_CASE("GMRES with the matrix on the device gives the LU's answer", "[hydro][gmres]") {
  // Both solvers, the same answer. The hemisphere solved in its four quarters, the same
  // hemisphere with the irregular-frequency lid (one system of body and lid panels, -4 pi on the
  // lid's diagonal), and a ship hull in its two y-halves; an oblique heading. GMRES to a relative
  // residual of 1e-10: A, B and X agree to 1e-8 of the largest diagonal term.
  const double rho = 1025, g = 9.81;
  struct Body {
    const char* name;
    mesh::PanelMesh mesh;
    bool lid;
    double omega;
  };
  const std::vector<Body> bodies = {
      {"hemisphere, quarters", mesh::cubed_hemisphere(1, 10), false, std::sqrt(1.0 * g)},
      {"hemisphere with lid", mesh::cubed_hemisphere(1, 10), true, std::sqrt(2.57 * g)},
      {"ship hull, halves", mesh::ship_hull(100, 20, 6, 0.6, 0.95, 12, 5), false, 0.7},
  };
  for (const auto& b : bodies) {
    const hydro::FrequencySolver lu(b.mesh, b.lid);
    hydro::FrequencySolver iterative(b.mesh, b.lid);
    iterative.use_gmres(1e-10);
    const auto x = lu.solve(b.omega, {0.4}, rho, g), y = iterative.solve(b.omega, {0.4}, rho, g);
    const double a_scale = x.radiation.added_mass.diagonal().cwiseAbs().maxCoeff();
    const double b_scale = x.radiation.damping.diagonal().cwiseAbs().maxCoeff();
    const double x_scale = x.excitation.total[0].cwiseAbs().maxCoeff();
    const double da =
        (x.radiation.added_mass - y.radiation.added_mass).cwiseAbs().maxCoeff() / a_scale;
    const double db = (x.radiation.damping - y.radiation.damping).cwiseAbs().maxCoeff() / b_scale;
    const double dx =
        (x.excitation.total[0] - y.excitation.total[0]).cwiseAbs().maxCoeff() / x_scale;
    std::printf(
        "GMRES vs LU, %s (%d unknowns per system): %d iterations at most; A %.1e, B %.1e, X %.1e\n",
        b.name, lu.system_size(), iterative.last_gmres_iterations(), da, db, dx);
    CHECK(da < 1e-8);
    CHECK(db < 1e-8);
    CHECK(dx < 1e-8);
  }
  // The job's default (`auto`): GMRES only for large systems, and the LU for a system GMRES does
  // not solve. A residual of 1e-300 cannot be reached: every class falls back, with the LU's
  // answer.
  const auto mesh = mesh::cubed_hemisphere(1, 10);
  hydro::FrequencySolver small(mesh), stalled(mesh);
  small.use_gmres_when_large(1e-10);
  CHECK_FALSE(small.uses_gmres()); // 75 unknowns per system
  stalled.use_gmres_when_large(1e-300, 1);
  REQUIRE(stalled.uses_gmres());
  const double omega = std::sqrt(1.0 * g);
  const auto x = hydro::FrequencySolver(mesh).solve(omega, {0.4}, rho, g),
             y = stalled.solve(omega, {0.4}, rho, g);
  CHECK(stalled.lu_fallbacks() > 0);
  CHECK((x.radiation.added_mass - y.radiation.added_mass).cwiseAbs().maxCoeff() == 0);
  CHECK((x.excitation.total[0] - y.excitation.total[0]).cwiseAbs().maxCoeff() == 0);
}

TEST_CASE("a frequency's answer does not depend on the frequencies solved before it",
          "[hydro][workspace]") {
  // A solver keeps its frequency matrices between solves, uninitialised and overwritten: a
  // frequency solved after another must give, bit for bit, what a fresh solver gives. A body
  // without symmetry (one system), the hemisphere in quarters (four), and with the lid (body and
  // lid panels), by LU and by GMRES.
  const double rho = 1025, g = 9.81;
  mesh::PanelMesh shifted = mesh::cubed_hemisphere(1, 8);
  for (auto& v : shifted.vertices) {
    v[0] += 0.31;
    v[1] += 0.17;
  }
  struct Body {
    const char* name;
    mesh::PanelMesh mesh;
    bool lid;
  };
  const std::vector<Body> bodies = {{"without symmetry", shifted, false},
                                    {"in quarters", mesh::cubed_hemisphere(1, 8), false},
                                    {"with the lid", mesh::cubed_hemisphere(1, 8), true}};
  const double first = std::sqrt(2.0 * g), second = std::sqrt(0.5 * g);
  for (const auto& b : bodies)
    for (bool gmres : {false, true}) {
      hydro::FrequencySolver fresh(b.mesh, b.lid), used(b.mesh, b.lid);
      if (gmres) {
        fresh.use_gmres(1e-10);
        used.use_gmres(1e-10);
      }
      used.solve(first, {0.3, 1.2}, rho, g);
      const auto x = fresh.solve(second, {0.3}, rho, g), y = used.solve(second, {0.3}, rho, g);
      INFO(b.name << (gmres ? ", GMRES" : ", LU"));
      CHECK(x.radiation.added_mass == y.radiation.added_mass);
      CHECK(x.radiation.damping == y.radiation.damping);
      CHECK(x.excitation.total[0] == y.excitation.total[0]);
    }
}
