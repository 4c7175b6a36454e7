// Peak statistics (docs/peak-statistics.md) on synthetic records whose answer is known: the
// maximum-likelihood fits recover the parameters of the distribution the peaks were drawn from
// within the estimators' own asymptotic standard errors, the bootstrap's spread matches those
// errors, and the declustering finds the pulses that were put into a record.
#include "host/analysis/peak_statistics.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <random>

using namespace shipslosh::analysis;

namespace {

// Uniform on (0, 1], from the top 53 bits of a 64-bit Mersenne twister (fully specified, so the
// draws are the same on every platform).
double uniform(std::mt19937_64& random) { return (double(random() >> 11) + 1) * 0x1p-53; }

std::vector<double> draw_pareto(double shape, double scale, int n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<double> y;
  for (int i = 0; i < n; ++i) {
    const double u = uniform(random); // 1 - F
    y.push_back(shape == 0 ? -scale * std::log(u)
                           : scale / shape * std::expm1(-shape * std::log(u)));
  }
  return y;
}

std::vector<double> draw_weibull(double shape, double scale, int n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<double> y;
  for (int i = 0; i < n; ++i)
    y.push_back(scale * std::pow(-std::log(uniform(random)), 1 / shape));
  return y;
}

// Asymptotic standard errors of the maximum-likelihood estimators (Smith 1985 for the
// generalised Pareto, shape > -1/2; Cohen 1965 for the two-parameter Weibull).
struct StandardErrors {
  double shape, relative_scale;
};
StandardErrors pareto_errors(double shape, int n) {
  return {(1 + shape) / std::sqrt(n), std::sqrt(2 * (1 + shape) / n)};
}
StandardErrors weibull_errors(double shape, int n) {
  const double gamma = 0.5772156649015329;
  return {shape * std::sqrt(6 / (M_PI * M_PI) / n),
          std::sqrt((1 + 6 * (1 - gamma) * (1 - gamma) / (M_PI * M_PI)) / n) / shape};
}

} // namespace

TEST_CASE("the generalised Pareto fit recovers the shape and scale it was drawn with",
          "[peaks][fit]") {
  const int n = 4000;
  for (const double shape : {-0.3, 0.0, 0.25, 0.6}) {
    INFO("shape " << shape);
    const auto y = draw_pareto(shape, 2.0, n, 17 + std::uint64_t(10 * (shape + 1)));
    const DistributionFit f = fit_generalized_pareto(y);
    const StandardErrors se = pareto_errors(shape, n);
    CHECK(std::abs(f.shape - shape) < 4 * se.shape);
    CHECK(std::abs(f.scale / 2.0 - 1) < 4 * se.relative_scale);
    // Drawn from the distribution fitted: the Kolmogorov-Smirnov distance stays below the 1 %
    // critical value 1.63 / sqrt(n).
    CHECK(f.ks_distance < 1.63 / std::sqrt(n));
  }
}

TEST_CASE("the Weibull fit recovers the shape and scale it was drawn with", "[peaks][fit]") {
  const int n = 4000;
  for (const double shape : {0.8, 1.5, 3.0}) {
    INFO("shape " << shape);
    const auto y = draw_weibull(shape, 3.0, n, 99 + std::uint64_t(10 * shape));
    const DistributionFit f = fit_weibull(y);
    const StandardErrors se = weibull_errors(shape, n);
    CHECK(std::abs(f.shape / shape - 1) < 4 * se.shape / shape);
    CHECK(std::abs(f.scale / 3.0 - 1) < 4 * se.relative_scale);
    CHECK(f.ks_distance < 1.63 / std::sqrt(n));
  }
}

TEST_CASE("a fit is the likelihood's maximum and scales with the data's units", "[peaks][fit]") {
  const auto pareto = draw_pareto(0.2, 1.5, 500, 5);
  const auto weibull = draw_weibull(1.3, 0.7, 500, 6);
  for (const auto& [d, y] : {std::pair{Distribution::generalized_pareto, pareto},
                             std::pair{Distribution::weibull, weibull}}) {
    INFO(distribution_name(d));
    const DistributionFit best = fit(d, y);
    // Every neighbouring pair of parameters is less likely.
    for (const double ds : {-0.01, 0.01})
      for (const double dc : {-0.01, 0.0, 0.01}) {
        DistributionFit other = best;
        other.shape += ds;
        other.scale *= 1 + dc;
        double ll = 0;
        for (const double v : y) {
          const double eps = 1e-7 * v;
          ll += std::log((other.cdf(v + eps) - other.cdf(v - eps)) / (2 * eps));
        }
        CHECK(ll < best.log_likelihood);
      }
    // The same peaks in other units: the same shape, the scale in those units.
    std::vector<double> in_kilo(y);
    for (double& v : in_kilo)
      v *= 1e3;
    const DistributionFit scaled = fit(d, in_kilo);
    CHECK(scaled.shape == Catch::Approx(best.shape).epsilon(1e-7));
    CHECK(scaled.scale == Catch::Approx(1e3 * best.scale).epsilon(1e-7));
  }
}

TEST_CASE("the level exceeded with probability p is the fit's own 1 - p quantile",
          "[peaks][levels]") {
  for (const auto d : {Distribution::generalized_pareto, Distribution::weibull})
    for (const double shape : {-0.4, 0.0, 0.3, 1.7}) {
      if (d == Distribution::weibull && shape <= 0)
        continue;
      DistributionFit f;
      f.distribution = d;
      f.shape = shape;
      f.scale = 2.5;
      for (const double p : {0.5, 1e-2, 1e-4, 1e-6}) {
        INFO(distribution_name(d) << " shape " << shape << " p " << p);
        CHECK(1 - f.cdf(f.excess_exceeded_with(p)) == Catch::Approx(p).epsilon(1e-9));
      }
    }
}

TEST_CASE("the bootstrap's intervals are as wide as the estimators' standard errors",
          "[peaks][bootstrap]") {
  // Peaks over a threshold of 10, excesses drawn from a known generalised Pareto.
  const int n = 2000;
  const double threshold = 10, shape = 0.1, scale = 2;
  std::vector<Peak> peaks;
  for (const double y : draw_pareto(shape, scale, n, 31))
    peaks.push_back({0.0, threshold + y});
  PeakFitSettings settings;
  settings.probabilities = {1e-1, 1e-2, 1e-3};
  settings.resamples = 500; // the spread of a bootstrap standard error: about 3 %
  const PeakFit f = fit_peaks(Distribution::generalized_pareto, peaks, threshold, settings);
  // A 95 % percentile interval spans about 2 x 1.96 standard errors.
  const StandardErrors se = pareto_errors(shape, n);
  const double z = 1.959964;
  CHECK((f.shape.upper - f.shape.lower) / (2 * z) == Catch::Approx(se.shape).epsilon(0.25));
  CHECK((f.scale.upper - f.scale.lower) / (2 * z) ==
        Catch::Approx(se.relative_scale * scale).epsilon(0.25));
  // Each interval holds its estimate; rarer levels are higher and less certain.
  for (std::size_t i = 0; i < f.levels.size(); ++i) {
    CHECK(f.levels[i].lower < f.levels[i].estimate);
    CHECK(f.levels[i].estimate < f.levels[i].upper);
    if (i > 0) {
      CHECK(f.levels[i].estimate > f.levels[i - 1].estimate);
      CHECK(f.levels[i].upper - f.levels[i].lower > f.levels[i - 1].upper - f.levels[i - 1].lower);
    }
  }
  // The fitted 1 % level is exceeded by about 1 % of the peaks (binomial error 0.22 %).
  int above = 0;
  for (const Peak& p : peaks)
    above += p.value > f.levels[1].estimate;
  CHECK(std::abs(above / double(n) - 0.01) < 4 * std::sqrt(0.01 * 0.99 / n));
  // The same seed draws the same resamples.
  const PeakFit again = fit_peaks(Distribution::generalized_pareto, peaks, threshold, settings);
  CHECK(again.levels[2].upper == f.levels[2].upper);
}

TEST_CASE("declustering finds the pulses of a record and joins those closer than the separation",
          "[peaks][decluster]") {
  // Triangular pulses of half-width 0.1 s on a calm record sampled at 100 Hz: one under the
  // threshold, two 0.5 s apart.
  struct Pulse {
    double time, height;
  };
  const Pulse pulses[] = {{10.0, 5.0}, {10.5, 7.0}, {30.0, 4.0}, {45.0, 1.5}, {60.0, 9.0}};
  std::vector<double> t, x;
  for (int i = 0; i <= 10000; ++i) {
    t.push_back(0.01 * i);
    double v = 0;
    for (const Pulse& p : pulses)
      v = std::max(v, p.height * (1 - std::abs(t.back() - p.time) / 0.1));
    x.push_back(v);
  }
  const auto apart = peaks_over_threshold(t, x, 2.0, 0.0);
  REQUIRE(apart.size() == 4);
  const Pulse expected[] = {pulses[0], pulses[1], pulses[2], pulses[4]};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(apart[k].time == Catch::Approx(expected[k].time).margin(1e-9));
    CHECK(apart[k].value == Catch::Approx(expected[k].height).epsilon(1e-12));
  }
  // Within 1 s the two close pulses are one event, whose peak is the larger.
  const auto joined = peaks_over_threshold(t, x, 2.0, 1.0);
  REQUIRE(joined.size() == 3);
  CHECK(joined[0].value == Catch::Approx(7.0).epsilon(1e-12));
  CHECK(joined[0].time == Catch::Approx(10.5).margin(1e-9));
  // A record that is not a record is refused.
  x[50] = std::nan("");
  CHECK_THROWS_AS(peaks_over_threshold(t, x, 2.0, 0.0), std::invalid_argument);
}
