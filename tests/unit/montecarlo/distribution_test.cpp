#include "simspace/montecarlo/distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/montecarlo/normal.hpp"
#include "simspace/montecarlo/rng.hpp"
#include "simspace/montecarlo/statistics.hpp"

namespace simspace::montecarlo {
namespace {

using Kind = Distribution::Kind;

/// The sample of `d` over n draws of the generator.
Summary sampled(const Distribution& d, int n) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    x.push_back(d.value(normal_quantile(uniform_open(5, static_cast<std::uint64_t>(i), 0))));
  }
  return summarise(x);
}

// n = 40,000: the mean's standard error is sd / 200, the sd's about sd / 283; four of each.
constexpr int k_n = 40000;
constexpr double k_mean_se = 4.0 / 200.0;
constexpr double k_sd_se = 4.0 / 283.0;

TEST(Distribution, SamplesHaveTheDistributionsMoments) {
  const Distribution normal{Kind::normal, 2.0, 3.0, 0.0, 0.0};
  const Distribution uniform{Kind::uniform, 0.0, 0.0, -1.0, 5.0};
  const Distribution truncated{Kind::truncated_normal, 1.0, 2.0, -1.0, 6.0};
  for (const Distribution& d : {normal, uniform, truncated}) {
    const Summary s = sampled(d, k_n);
    EXPECT_NEAR(s.mean, d.expected_mean(), k_mean_se * d.expected_sd()) << to_string(d.kind);
    EXPECT_NEAR(s.sd, d.expected_sd(), k_sd_se * d.expected_sd()) << to_string(d.kind);
  }
  EXPECT_GE(sampled(truncated, 1000).min, -1.0);
  EXPECT_LE(sampled(truncated, 1000).max, 6.0);
}

TEST(Distribution, TruncatedNormalMomentsMatchTheClosedForm) {
  // A normal truncated to one side at its mean (half-normal): mean mu + sigma sqrt(2/pi),
  // sd sigma sqrt(1 - 2/pi).
  const Distribution half{Kind::truncated_normal, 0.0, 1.0, 0.0, 1e3};
  constexpr double k_closed_form_tol = 1e-12;
  EXPECT_NEAR(half.expected_mean(), std::sqrt(2.0 / std::numbers::pi), k_closed_form_tol);
  EXPECT_NEAR(half.expected_sd(), std::sqrt(1.0 - 2.0 / std::numbers::pi), k_closed_form_tol);
}

TEST(Distribution, ZeroWidthGivesItsCentre) {
  EXPECT_EQ((Distribution{Kind::normal, 0.0, 0.0, 0.0, 0.0}.value(2.5)), 0.0);
  EXPECT_EQ((Distribution{Kind::uniform, 0.0, 0.0, 1.5, 1.5}.value(-1.0)), 1.5);
  EXPECT_EQ((Distribution{Kind::truncated_normal, 0.5, 0.0, 0.0, 1.0}.value(3.0)), 0.5);
}

TEST(Distribution, BadParametersAreRejected) {
  EXPECT_THROW(check_distribution({Kind::normal, 0.0, -1.0, 0.0, 0.0}, "k"), InputError);
  EXPECT_THROW(check_distribution({Kind::uniform, 0.0, 0.0, 2.0, 1.0}, "k"), InputError);
  EXPECT_THROW(check_distribution({Kind::truncated_normal, 0.0, 1.0, 0.5, 2.0}, "k"), InputError);
  EXPECT_THROW(check_distribution({Kind::normal, NAN, 1.0, 0.0, 0.0}, "k"), InputError);
  EXPECT_NO_THROW(check_distribution({Kind::truncated_normal, 0.0, 1.0, -2.0, 2.0}, "k"));
}

}  // namespace
}  // namespace simspace::montecarlo
