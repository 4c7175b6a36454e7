// Statistics of the peaks of a long record (docs/peak-statistics.md): peaks over a threshold,
// declustered so that they are independent, fits of the generalised Pareto and the Weibull
// distributions to their excesses by maximum likelihood, the levels exceeded with given
// probabilities, and bootstrap confidence intervals of all of it.
#pragma once

#include <cstdint>
#include <vector>

namespace shipslosh::analysis {

struct Peak {
  double time = 0, value = 0;
};

// The peaks of x(t) over `threshold`: each run of samples above it is a cluster, and runs closer
// than `min_separation` (in t's units) join one cluster, whose largest sample is its peak (runs
// declustering). t must increase.
std::vector<Peak> peaks_over_threshold(const std::vector<double>& t, const std::vector<double>& x,
                                       double threshold, double min_separation);

// The q-quantile (0 <= q <= 1) of the values, linear between order statistics.
double quantile(std::vector<double> values, double q);

// The distributions of an excess y = peak - threshold > 0:
//   generalised Pareto  F(y) = 1 - (1 + shape y / scale)^(-1/shape)   (shape 0: 1 - e^(-y/scale))
//   Weibull             F(y) = 1 - exp(-(y / scale)^shape)
enum class Distribution { generalized_pareto, weibull };
const char* distribution_name(Distribution d);

struct DistributionFit {
  Distribution distribution = Distribution::generalized_pareto;
  double shape = 0, scale = 0;
  double log_likelihood = 0;
  // Kolmogorov-Smirnov distance between the excesses' empirical distribution and the fit.
  double ks_distance = 0;
  double cdf(double excess) const;
  // The excess exceeded with probability p (0 < p < 1) by one peak.
  double excess_exceeded_with(double p) const;
};

// Maximum-likelihood fits to excesses (all > 0, at least 3). The generalised Pareto's shape is
// kept at or above -1, where its likelihood stays bounded (below it the MLE does not exist).
DistributionFit fit_generalized_pareto(const std::vector<double>& excesses);
DistributionFit fit_weibull(const std::vector<double>& excesses);
DistributionFit fit(Distribution d, const std::vector<double>& excesses);

struct Interval {
  double estimate = 0, lower = 0, upper = 0;
};

// One distribution fitted to the peaks, with percentile-bootstrap intervals: the excesses are
// resampled with replacement `resamples` times and refitted.
struct PeakFit {
  DistributionFit fit;
  Interval shape, scale;
  std::vector<Interval> levels; // the peak level exceeded with each probability
};

struct PeakFitSettings {
  std::vector<double> probabilities{1e-1, 1e-2, 1e-3, 1e-4}; // of exceedance, per peak
  double confidence = 0.95;
  int resamples = 1000;
  std::uint64_t seed = 1;
};

PeakFit fit_peaks(Distribution d, const std::vector<Peak>& peaks, double threshold,
                  const PeakFitSettings& settings);

} // namespace shipslosh::analysis
