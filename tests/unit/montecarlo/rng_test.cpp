#include "simspace/montecarlo/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace simspace::montecarlo {
namespace {

// The known-answer vectors of Philox4x32-10 published with Random123 (kat_vectors).
TEST(Philox, MatchesTheRandom123KnownAnswers) {
  EXPECT_EQ(philox4x32_10({0, 0, 0, 0}, {0, 0}),
            (PhiloxBlock{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}));
  EXPECT_EQ(philox4x32_10({0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu},
                          {0xffffffffu, 0xffffffffu}),
            (PhiloxBlock{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}));
  EXPECT_EQ(philox4x32_10({0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u},
                          {0xa4093822u, 0x299f31d0u}),
            (PhiloxBlock{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}));
}

TEST(UniformOpen, DependsOnlyOnSeedSampleAndStream) {
  EXPECT_EQ(uniform_open(7, 123456789012ULL, 3), uniform_open(7, 123456789012ULL, 3));
  EXPECT_NE(uniform_open(7, 1, 3), uniform_open(8, 1, 3));
  EXPECT_NE(uniform_open(7, 1, 3), uniform_open(7, 2, 3));
  EXPECT_NE(uniform_open(7, 1, 3), uniform_open(7, 1, 4));
  // The high word of the sample index is part of the counter.
  EXPECT_NE(uniform_open(7, 1, 0), uniform_open(7, 1 + (1ULL << 32), 0));
}

TEST(UniformOpen, IsUniformOnTheOpenInterval) {
  constexpr int k_n = 100000;
  double sum = 0.0;
  double squares = 0.0;
  for (int i = 0; i < k_n; ++i) {
    const double u = uniform_open(2026, static_cast<std::uint64_t>(i), 0);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    squares += u * u;
  }
  const double mean = sum / k_n;
  const double variance = squares / k_n - mean * mean;
  // Sampling error of the mean: sqrt(1/12 / n) = 9.1e-4; of the variance of U(0,1):
  // sqrt((1/80 - 1/144) / n) = 2.4e-4. Four of each.
  constexpr double k_mean_tol = 4.0 * 9.1e-4;
  constexpr double k_variance_tol = 4.0 * 2.4e-4;
  EXPECT_NEAR(mean, 0.5, k_mean_tol);
  EXPECT_NEAR(variance, 1.0 / 12.0, k_variance_tol);
}

}  // namespace
}  // namespace simspace::montecarlo
