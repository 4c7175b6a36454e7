#include "host/analysis/peak_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace shipslosh::analysis {

namespace {

constexpr double kShapeZero = 1e-12; // |shape| below it: the exponential limit of the GPD

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

void require_excesses(const std::vector<double>& y) {
  if (y.size() < 3)
    throw std::invalid_argument("a fit needs at least 3 peaks over the threshold, got " +
                                std::to_string(y.size()));
  for (const double v : y)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument("an excess over the threshold must be finite and positive");
}

// Golden-section search for the maximum of f on [a, b].
template <class F> double maximise(F f, double a, double b) {
  const double r = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 200 && std::abs(b - a) > 1e-11 * (std::abs(a) + std::abs(b)); ++it) {
    if (fc > fd) {
      b = d, d = c, fd = fc;
      c = b - r * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + r * (b - a), fd = f(d);
    }
  }
  return fc > fd ? c : d;
}

double ks_distance(const DistributionFit& fit, std::vector<double> y) {
  std::sort(y.begin(), y.end());
  const double n = double(y.size());
  double d = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double f = fit.cdf(y[i]);
    d = std::max({d, double(i + 1) / n - f, f - double(i) / n});
  }
  return d;
}

double log_likelihood(const DistributionFit& fit, const std::vector<double>& y) {
  const double k = fit.shape, s = fit.scale;
  double sum = 0;
  for (const double v : y) {
    if (fit.distribution == Distribution::weibull) {
      const double z = v / s;
      sum += std::log(k / s) + (k - 1) * std::log(z) - std::pow(z, k);
    } else if (std::abs(k) < kShapeZero) {
      sum += -std::log(s) - v / s;
    } else {
      const double arg = 1 + k * v / s;
      sum += arg > 0 ? -std::log(s) - (1 + 1 / k) * std::log(arg)
                     : -std::numeric_limits<double>::infinity();
    }
  }
  return sum;
}

DistributionFit finish(DistributionFit fit, const std::vector<double>& y) {
  fit.log_likelihood = log_likelihood(fit, y);
  fit.ks_distance = ks_distance(fit, y);
  return fit;
}

} // namespace

double quantile(std::vector<double> v, double q) {
  if (v.empty())
    throw std::invalid_argument("the quantile of no values");
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const std::size_t i = std::size_t(std::floor(at));
  if (i + 1 >= v.size())
    return v.back();
  return v[i] + (at - double(i)) * (v[i + 1] - v[i]);
}

std::vector<Peak> peaks_over_threshold(const std::vector<double>& t, const std::vector<double>& x,
                                       double threshold, double min_separation) {
  if (t.size() != x.size())
    throw std::invalid_argument("peaks: the series and its times differ in length");
  std::vector<Peak> peaks;
  bool open = false, previous_above = false;
  double last_above = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(t[i]))
      throw std::invalid_argument("peaks: sample " + std::to_string(i) + " is not finite");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument("peaks: the times do not increase at sample " +
                                  std::to_string(i));
    const bool above = x[i] > threshold;
    if (above) {
      // A new run of exceedances starts a new cluster unless it follows the last one closely.
      const bool joins = open && (previous_above || t[i] - last_above < min_separation);
      if (!joins)
        peaks.push_back({t[i], x[i]});
      else if (x[i] > peaks.back().value)
        peaks.back() = {t[i], x[i]};
      open = true;
      last_above = t[i];
    }
    previous_above = above;
  }
  return peaks;
}

const char* distribution_name(Distribution d) {
  return d == Distribution::weibull ? "weibull" : "generalized_pareto";
}

double DistributionFit::cdf(double y) const {
  if (y <= 0)
    return 0;
  if (distribution == Distribution::weibull)
    return -std::expm1(-std::pow(y / scale, shape));
  if (std::abs(shape) < kShapeZero)
    return -std::expm1(-y / scale);
  const double arg = 1 + shape * y / scale;
  return arg <= 0 ? 1.0 : -std::expm1(-std::log(arg) / shape);
}

double DistributionFit::excess_exceeded_with(double p) const {
  if (!(p > 0 && p < 1))
    throw std::invalid_argument("an exceedance probability lies strictly between 0 and 1");
  if (distribution == Distribution::weibull)
    return scale * std::pow(-std::log(p), 1 / shape);
  if (std::abs(shape) < kShapeZero)
    return -scale * std::log(p);
  return scale / shape * std::expm1(-shape * std::log(p));
}

DistributionFit fit_generalized_pareto(const std::vector<double>& excesses) {
  require_excesses(excesses);
  // Grimshaw's reduction: for theta = shape / scale the likelihood's maximum over the shape is
  // shape(theta) = mean log(1 + theta y), which leaves a one-dimensional profile likelihood.
  // Worked on y / mean(y), so that theta is of order one whatever the units.
  const double mean = mean_of(excesses);
  std::vector<double> y(excesses);
  for (double& v : y)
    v /= mean;
  const double y_max = *std::max_element(y.begin(), y.end());
  const auto shape_at = [&](double theta) {
    double sum = 0;
    for (const double v : y)
      sum += std::log1p(theta * v);
    return sum / double(y.size());
  };
  const auto profile = [&](double theta) { // per peak
    if (std::abs(theta) < 1e-300)
      return -1.0; // the exponential: scale = mean
    const double shape = shape_at(theta);
    return -(std::log(shape / theta) + shape + 1);
  };
  // shape(theta) increases with theta: the bound shape = -1 is one bisection away.
  double lo = -(1 - 1e-12) / y_max, hi = 0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (shape_at(mid) < -1 ? lo : hi) = mid;
  }
  const double theta_min = hi;
  std::vector<double> grid;
  grid.reserve(24 + 1 + 41);
  // A coarse scan brackets the maximum, the golden section refines it.
  for (int i = 0; i < 24; ++i)
    grid.push_back(theta_min * (1 - i / 24.0));
  grid.push_back(0);
  for (int i = 0; i <= 40; ++i)
    grid.push_back(1e-6 * std::pow(10.0, i * 10.0 / 40)); // to 1e4: shapes up to about 9
  std::size_t best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double v = profile(grid[i]);
    if (v > best_value)
      best_value = v, best = i;
  }
  const double a = grid[best > 0 ? best - 1 : 0], b = grid[std::min(best + 1, grid.size() - 1)];
  double theta = maximise(profile, a, b);
  if (profile(grid[best]) > profile(theta))
    theta = grid[best];
  DistributionFit fit;
  fit.distribution = Distribution::generalized_pareto;
  if (std::abs(theta) < 1e-300) {
    fit.shape = 0;
    fit.scale = mean;
  } else {
    fit.shape = shape_at(theta);
    fit.scale = fit.shape / theta * mean;
  }
  return finish(fit, excesses);
}

DistributionFit fit_weibull(const std::vector<double>& excesses) {
  require_excesses(excesses);
  const double mean = mean_of(excesses);
  std::vector<double> log_y;
  log_y.reserve(excesses.size());
  for (const double v : excesses)
    log_y.push_back(std::log(v / mean));
  const double mean_log = mean_of(log_y);
  // The likelihood equation in the shape k alone, increasing in k: the mean of log y weighted by
  // y^k, less 1/k and the plain mean of log y, is zero. Exponents shifted by their largest.
  const auto weighted = [&](double k, double& log_mean_power) {
    const double top = k * *std::max_element(log_y.begin(), log_y.end());
    double sum = 0, sum_log = 0;
    for (const double l : log_y) {
      const double w = std::exp(k * l - top);
      sum += w;
      sum_log += w * l;
    }
    log_mean_power = top + std::log(sum / double(log_y.size()));
    return sum_log / sum;
  };
  double lo = 1e-3, hi = 1e3, ignored = 0;
  for (int it = 0; it < 80; ++it) { // a factor 1e6 to 1e-13 relative
    const double mid = std::sqrt(lo * hi);
    (weighted(mid, ignored) - 1 / mid - mean_log < 0 ? lo : hi) = mid;
  }
  DistributionFit fit;
  fit.distribution = Distribution::weibull;
  fit.shape = std::sqrt(lo * hi);
  double log_mean_power = 0;
  weighted(fit.shape, log_mean_power);
  fit.scale = mean * std::exp(log_mean_power / fit.shape);
  return finish(fit, excesses);
}

DistributionFit fit(Distribution d, const std::vector<double>& excesses) {
  return d == Distribution::weibull ? fit_weibull(excesses) : fit_generalized_pareto(excesses);
}

PeakFit fit_peaks(Distribution d, const std::vector<Peak>& peaks, double threshold,
                  const PeakFitSettings& settings) {
  if (!(settings.confidence > 0 && settings.confidence < 1))
    throw std::invalid_argument("the confidence lies strictly between 0 and 1");
  if (settings.resamples < 10)
    throw std::invalid_argument("a bootstrap needs at least 10 resamples");
  std::vector<double> excesses;
  excesses.reserve(peaks.size());
  for (const Peak& p : peaks)
    excesses.push_back(p.value - threshold);
  PeakFit out;
  out.fit = fit(d, excesses);
  const std::size_t np = settings.probabilities.size();
  std::vector<double> shapes, scales;
  std::vector<std::vector<double>> levels(np);
  std::mt19937_64 random(settings.seed);
  std::vector<double> sample(excesses.size());
  for (int r = 0; r < settings.resamples; ++r) {
    for (double& v : sample)
      v = excesses[random() % excesses.size()];
    const DistributionFit f = fit(d, sample);
    shapes.push_back(f.shape);
    scales.push_back(f.scale);
    for (std::size_t i = 0; i < np; ++i)
      levels[i].push_back(threshold + f.excess_exceeded_with(settings.probabilities[i]));
  }
  const double tail = 0.5 * (1 - settings.confidence);
  const auto interval = [&](double estimate, const std::vector<double>& draws) {
    return Interval{estimate, quantile(draws, tail), quantile(draws, 1 - tail)};
  };
  out.shape = interval(out.fit.shape, shapes);
  out.scale = interval(out.fit.scale, scales);
  for (std::size_t i = 0; i < np; ++i)
    out.levels.push_back(
        interval(threshold + out.fit.excess_exceeded_with(settings.probabilities[i]), levels[i]));
  return out;
}

} // namespace shipslosh::analysis
