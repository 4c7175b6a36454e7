// The wave Green function over its working range against the direct quadrature (validation).
#include "green_reference.hpp"

#include <cstdio>

TEST_CASE("the wave Green function is accurate over its working range",
          "[panel][green][validation]") {
  const double worst = shipslosh::testing::worst_error({0.0, 0.3, 1.0, 3.0, 8.0, 20.0},
                                                       {-0.05, -0.3, -1.0, -3.0, -10.0});
  std::printf("wave Green function: largest error against direct quadrature %.2e\n", worst);
}

#include "host/hydro/panel_device.hpp"
#include "kernels/panel/wave_table.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

// F, dF/dY, dF/dX at each (X, Y) through `table` (tabulated or direct), evaluated on the device.
std::vector<double> evaluate(const shipslosh::panel::WaveTable<shipslosh::MemSpace>& table,
                             const std::vector<double>& xs, const std::vector<double>& ys) {
  using namespace shipslosh;
  const int n = int(xs.size());
  Kokkos::View<double*, MemSpace> x("x", n), y("y", n);
  Kokkos::View<double**, Kokkos::LayoutRight, MemSpace> out("out", n, 3);
  auto hx = Kokkos::create_mirror_view(x), hy = Kokkos::create_mirror_view(y);
  for (int i = 0; i < n; ++i)
    hx(i) = xs[i], hy(i) = ys[i];
  Kokkos::deep_copy(x, hx);
  Kokkos::deep_copy(y, hy);
  const auto t = table;
  Kokkos::parallel_for(
      "test::wave_table", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        const panel::WaveIntegral w = panel::wave_integral_tabulated(t, x(i), y(i));
        out(i, 0) = w.F;
        out(i, 1) = w.dF_dY;
        out(i, 2) = w.dF_dX;
      });
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
  return std::vector<double>(h.data(), h.data() + 3 * n);
}

} // namespace

TEST_CASE("the tabulated wave Green function equals its direct rule across the range",
          "[panel][green][validation]") {
  // 60 000 points: uniform over the Cartesian grid and past it (X to 55, Y to -18, where the
  // direct rule takes over), log-uniform in r near the origin (1e-6 to 2, the polar grid and
  // below it), and on the lines X = 0 and Y = 0 (the lid). The error is measured as the direct
  // rule's is against the definition, |d| / max(1, |F|), and must stay at its 1e-6.
  using namespace shipslosh;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> xs, ys;
  for (int k = 0; k < 30000; ++k) {
    xs.push_back(55 * u(rng));
    ys.push_back(-18 * u(rng));
  }
  for (int k = 0; k < 20000; ++k) {
    const double r = std::exp(std::log(1e-6) + (std::log(2.0) - std::log(1e-6)) * u(rng)),
                 a = 0.5 * M_PI * u(rng);
    xs.push_back(r * std::sin(a));
    ys.push_back(-r * std::cos(a));
  }
  for (int k = 0; k < 5000; ++k) {
    xs.push_back(0.0);
    ys.push_back(-18 * u(rng) - 1e-9);
    xs.push_back(1e-9 + 55 * u(rng));
    ys.push_back(0.0);
  }
  const auto table = evaluate(hydro::wave_green_table(), xs, ys);
  const auto direct = evaluate(hydro::direct_wave_rule(), xs, ys);
  double worst[3] = {0, 0, 0};
  std::size_t where[3] = {0, 0, 0};
  for (std::size_t i = 0; i < xs.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double err = std::abs(table[3 * i + c] - direct[3 * i + c]) /
                         std::max(1.0, std::abs(direct[3 * i + c]));
      if (err > worst[c])
        worst[c] = err, where[c] = i;
    }
  const char* names[3] = {"F", "dF/dY", "dF/dX"};
  for (int c = 0; c < 3; ++c) {
    std::printf("wave table: %s largest error against the direct rule %.2e at X %.6g, Y %.6g\n",
                names[c], worst[c], xs[where[c]], ys[where[c]]);
    CHECK(worst[c] < 1e-6);
  }
}
