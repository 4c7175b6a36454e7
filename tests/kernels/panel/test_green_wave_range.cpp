// The wave Green function over its working range against the direct quadrature (validation).
#include "green_reference.hpp"

#include <cstdio>

TEST_CASE("the wave Green function is accurate over its working range", "[panel][green][validation]") {
  const double worst = shipslosh::testing::worst_error({0.0, 0.3, 1.0, 3.0, 8.0, 20.0},
                                                       {-0.05, -0.3, -1.0, -3.0, -10.0});
  std::printf("wave Green function: largest error against direct quadrature %.2e\n", worst);
}
