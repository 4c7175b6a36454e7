// Added mass of a sphere in unbounded fluid, A = rho V / 2: the Rankine
// kernels on the device and the dense LU on the host, on cubed-sphere meshes up to 2400 panels.
#include "host/hydro/rankine_solver.hpp"
#include "host/mesh/panel_mesh.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

using namespace shipslosh;

TEST_CASE("a sphere in unbounded fluid has the added mass rho V / 2",
          "[panel][rankine][validation]") {
  const double R = 1, rho = 1000, exact = 0.5 * rho * 4.0 / 3 * M_PI * R * R * R;
  double previous = 0;
  for (int n : {7, 13, 20}) {
    const auto sphere = mesh::sphere(R, n);
    const auto A = hydro::infinite_fluid_added_mass(sphere, rho);
    double worst = 0, off = 0;
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(A(k, k) / exact - 1));
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l)
        if (k != l)
          off = std::max(off, std::abs(A(k, l)) / exact);
    std::printf("sphere, %zu panels: translational added mass error %.3f %% (off-diagonal %.1e)\n",
                sphere.size(), 100 * worst, off);
    if (n == 13)
      CHECK(worst < 0.005); // within 0.5 % at ~1000 panels (1014 here)
    if (previous > 0)
      CHECK(worst < previous);
    CHECK(off < 1e-3);
    previous = worst;
  }
}
