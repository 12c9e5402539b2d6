#include "simspace/montecarlo/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace simspace::montecarlo {

double percentile(std::span<const double> sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = static_cast<double>(sorted.size() - 1) * p / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  const double frac = h - static_cast<double>(lo);
  return sorted[lo] + frac * (sorted[lo + 1] - sorted[lo]);
}

Summary summarise(std::span<const double> values) {
  std::vector<double> finite;
  finite.reserve(values.size());
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  Summary s;
  s.count = finite.size();
  constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
  if (finite.empty()) {
    s.mean = s.sd = s.min = s.max = k_nan;
    s.percentiles.fill(k_nan);
    return s;
  }
  double sum = 0.0;
  for (double v : finite) sum += v;
  s.mean = sum / static_cast<double>(s.count);
  double squares = 0.0;
  for (double v : finite) squares += (v - s.mean) * (v - s.mean);
  s.sd = s.count > 1 ? std::sqrt(squares / static_cast<double>(s.count - 1)) : 0.0;
  std::sort(finite.begin(), finite.end());
  s.min = finite.front();
  s.max = finite.back();
  for (std::size_t i = 0; i < k_percentiles.size(); ++i) {
    s.percentiles[i] = percentile(finite, k_percentiles[i]);
  }
  return s;
}

double covariance(std::span<const double> x, std::span<const double> y, double mean_x,
                  double mean_y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += (x[i] - mean_x) * (y[i] - mean_y);
  return sum / static_cast<double>(n - 1);
}

Interval wilson_interval(std::size_t k, std::size_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = p + z2 / (2.0 * nn);
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  const double denominator = 1.0 + z2 / nn;
  return {std::max(0.0, (centre - half) / denominator), std::min(1.0, (centre + half) / denominator)};
}

}  // namespace simspace::montecarlo
