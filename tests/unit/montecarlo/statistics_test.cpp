#include "simspace/montecarlo/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "simspace/montecarlo/normal.hpp"
#include "simspace/montecarlo/rng.hpp"

namespace simspace::montecarlo {
namespace {

constexpr double k_exact = 1e-12;

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> x = {1.0, 2.0, 4.0, 8.0};
  EXPECT_NEAR(percentile(x, 0.0), 1.0, k_exact);
  EXPECT_NEAR(percentile(x, 100.0), 8.0, k_exact);
  EXPECT_NEAR(percentile(x, 50.0), 3.0, k_exact);      // h = 1.5
  EXPECT_NEAR(percentile(x, 25.0), 1.75, k_exact);     // h = 0.75
}

TEST(Summarise, LeavesNonFiniteValuesOut) {
  const Summary s = summarise(std::vector<double>{1.0, NAN, 3.0, INFINITY});
  EXPECT_EQ(s.count, 2u);
  EXPECT_NEAR(s.mean, 2.0, k_exact);
  EXPECT_NEAR(s.sd, std::sqrt(2.0), k_exact);
  EXPECT_TRUE(std::isnan(summarise(std::vector<double>{NAN}).mean));
}

TEST(Summarise, PercentilesOfANormalSampleMatchTheNormalQuantiles) {
  constexpr int k_n = 20000;
  constexpr double k_mu = 10.0;
  constexpr double k_sigma = 2.0;
  std::vector<double> x;
  for (int i = 0; i < k_n; ++i) {
    x.push_back(k_mu + k_sigma * normal_quantile(uniform_open(99, static_cast<std::uint64_t>(i), 1)));
  }
  const Summary s = summarise(x);
  for (std::size_t i = 0; i < k_percentiles.size(); ++i) {
    const double p = k_percentiles[i] / 100.0;
    const double z = normal_quantile(p);
    // Standard error of a sample p-quantile: sqrt(p (1 - p) / n) / phi(z) sigma (Kendall and
    // Stuart, The Advanced Theory of Statistics vol. 1, eq. 10.29); four of them.
    const double phi = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    const double tol = 4.0 * std::sqrt(p * (1.0 - p) / k_n) / phi * k_sigma;
    EXPECT_NEAR(s.percentiles[i], k_mu + k_sigma * z, tol) << k_percentile_labels[i];
  }
  EXPECT_NEAR(s.mean, k_mu, 4.0 * k_sigma / std::sqrt(k_n));
  EXPECT_NEAR(s.sd, k_sigma, 4.0 * k_sigma / std::sqrt(2.0 * (k_n - 1)));
}

TEST(WilsonInterval, MatchesPublishedIntervals) {
  // 0 of 20 at 95 %: upper z^2 / (n + z^2) = 0.16113. 5 of 100: [0.0215, 0.1118] (Newcombe,
  // "Two-sided confidence intervals for the single proportion", Stat. Med. 17, 1998, table II).
  constexpr double k_z = 1.959963984540054;
  constexpr double k_published_tol = 1e-4;
  const Interval none = wilson_interval(0, 20, k_z);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, k_z * k_z / (20.0 + k_z * k_z), k_exact);
  const Interval five = wilson_interval(5, 100, k_z);
  EXPECT_NEAR(five.lower, 0.0215, k_published_tol);
  EXPECT_NEAR(five.upper, 0.1118, k_published_tol);
  const Interval empty = wilson_interval(0, 0, k_z);
  EXPECT_EQ(empty.lower, 0.0);
  EXPECT_EQ(empty.upper, 1.0);
}

}  // namespace
}  // namespace simspace::montecarlo
