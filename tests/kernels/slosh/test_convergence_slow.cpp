// Grid-convergence studies at grids too fine for CI (label `slow`, run by hand:
// `ctest --test-dir build/openmp -L slow`); their numbers go to docs/validation.md.
#include "forced_sway_helper.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <cstdio>

TEST_CASE("forced sway converges under grid refinement", "[slosh][slow]") {
  double previous = 0;
  for (const auto& [ny, nz] : {std::pair{50, 30}, std::pair{100, 60}, std::pair{200, 120}}) {
    // The time step shrinks with the cells, so that space and time are refined together.
    const double max_dt = 0.005 * 100.0 / ny;
    const auto e = shipslosh::testing::forced_sway_errors(ny, nz, max_dt);
    std::printf("forced sway %dx%d, dt <= %.4f s: elevation %.2f %%, force %.2f %%, identity %.2f %%\n",
                ny, nz, max_dt, 100 * e.elevation, 100 * e.force, 100 * e.identity);
    if (previous > 0) CHECK(e.elevation < previous);
    previous = e.elevation;
  }
}
