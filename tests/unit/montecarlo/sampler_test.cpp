#include "simspace/montecarlo/sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/montecarlo/statistics.hpp"

namespace simspace::montecarlo {
namespace {

using Kind = Distribution::Kind;

Eigen::MatrixXd correlation(double rho) {
  Eigen::MatrixXd r(2, 2);
  r << 1.0, rho, rho, 1.0;
  return r;
}

TEST(Sampler, CorrelatesTheNormalScoresOfAGroup) {
  constexpr double k_rho = 0.7;
  const Sampler s({{Kind::normal, 0, 1, 0, 0}, {Kind::uniform, 0, 0, -1, 1},
                   {Kind::normal, 0, 3, 0, 0}},
                  {{{0, 2}, correlation(k_rho)}});
  constexpr int k_n = 20000;
  std::vector<double> a;
  std::vector<double> c;
  std::vector<double> out(3);
  for (int i = 0; i < k_n; ++i) {
    s.draw(11, static_cast<std::uint64_t>(i), out);
    a.push_back(out[0]);
    c.push_back(out[2]);
    ASSERT_GE(out[1], -1.0);
    ASSERT_LE(out[1], 1.0);
  }
  const Summary sa = summarise(a);
  const Summary sc = summarise(c);
  const double r = covariance(a, c, sa.mean, sc.mean) / (sa.sd * sc.sd);
  // Standard error of a sample correlation: (1 - rho^2) / sqrt(n); four of them.
  EXPECT_NEAR(r, k_rho, 4.0 * (1.0 - k_rho * k_rho) / std::sqrt(k_n));
  EXPECT_NEAR(sc.sd, 3.0, 4.0 * 3.0 / std::sqrt(2.0 * k_n));
}

TEST(Sampler, ASamplesValuesDependOnlyOnSeedAndIndex) {
  const Sampler s({{Kind::normal, 0, 1, 0, 0}, {Kind::normal, 0, 1, 0, 0}}, {});
  std::vector<double> first(2);
  std::vector<double> again(2);
  s.draw(5, 1000, first);
  s.draw(5, 3, again);  // another sample in between changes nothing
  s.draw(5, 1000, again);
  EXPECT_EQ(first, again);
  s.draw(6, 1000, again);
  EXPECT_NE(first, again);
}

TEST(Sampler, RejectsBadGroups) {
  const std::vector<Distribution> two = {{Kind::normal, 0, 1, 0, 0}, {Kind::normal, 0, 1, 0, 0}};
  EXPECT_THROW(Sampler(two, {{{0, 1}, correlation(1.5)}}), InputError);
  EXPECT_THROW(Sampler(two, {{{0, 5}, correlation(0.5)}}), InputError);
  Eigen::MatrixXd not_pd(2, 2);
  not_pd << 1.0, 1.0, 1.0, 1.0;
  EXPECT_THROW(Sampler(two, {{{0, 1}, not_pd}}), InputError);
  EXPECT_THROW(Sampler({{Kind::normal, 0, -1, 0, 0}}, {}), InputError);
}

}  // namespace
}  // namespace simspace::montecarlo
