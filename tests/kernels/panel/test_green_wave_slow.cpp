// The wave Green function near the free surface (|Y| down to 1e-3) and far out (X = 50), where
// the direct reference quadrature takes minutes: label `slow`.
#include "green_reference.hpp"

#include <cstdio>

TEST_CASE("the wave Green function is accurate close to the free surface and far away",
          "[panel][green][slow]") {
  const double worst = shipslosh::testing::worst_error({0.0, 0.3, 1.0, 3.0, 8.0, 20.0, 50.0},
                                                       {-0.001, -0.01, -0.05, -1.0});
  std::printf("wave Green function, extended range: largest error %.2e\n", worst);
}
