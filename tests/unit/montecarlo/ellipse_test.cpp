#include "simspace/montecarlo/ellipse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "simspace/montecarlo/normal.hpp"
#include "simspace/montecarlo/rng.hpp"

namespace simspace::montecarlo {
namespace {

TEST(SigmaLevels, AreTheTwoDofChiSquareQuantilesOfTheOneDimensionalProbabilities) {
  // -2 ln(1 - P) for P = 0.682689, 0.954500, 0.997300 (the 2.2789 often quoted for one sigma
  // is the quantile of P = 0.68 exactly).
  constexpr double k_table_tol = 1e-4;  // the digits written here
  EXPECT_NEAR(sigma_probability(1), 0.682689, 1e-6);
  EXPECT_NEAR(sigma_probability(3), 0.997300, 1e-6);
  EXPECT_NEAR(sigma_chi_square(1), 2.2957, k_table_tol);
  EXPECT_NEAR(sigma_chi_square(2), 6.1801, k_table_tol);
  EXPECT_NEAR(sigma_chi_square(3), 11.8292, k_table_tol);
}

TEST(CovarianceEllipse, OfASyntheticNormalSampleMatchesItsDistribution) {
  // x = 2 e1, y = 1 (rho e1 + sqrt(1 - rho^2) e2), rho = 0.6: C = [[4, 1.2], [1.2, 1]],
  // eigenvalues 2.5 +- sqrt(1.5^2 + 1.2^2), major axis at atan2(2.4, 3) / 2 = 0.33737 rad.
  constexpr int k_n = 20000;
  constexpr double k_rho = 0.6;
  std::vector<double> x;
  std::vector<double> y;
  for (int i = 0; i < k_n; ++i) {
    const double e1 = normal_quantile(uniform_open(3, static_cast<std::uint64_t>(i), 0));
    const double e2 = normal_quantile(uniform_open(3, static_cast<std::uint64_t>(i), 1));
    x.push_back(5.0 + 2.0 * e1);
    y.push_back(-1.0 + k_rho * e1 + std::sqrt(1.0 - k_rho * k_rho) * e2);
  }
  const CovarianceEllipse e = covariance_ellipse(x, y);
  ASSERT_EQ(e.count, static_cast<std::size_t>(k_n));
  const double root = std::hypot(1.5, 1.2);
  // A sample variance is within a few sqrt(2 / n) = 1 % of its true value: 5 % bounds the
  // square root of an eigenvalue (half that) with margin.
  constexpr double k_axis_rel_tol = 0.05;
  constexpr double k_angle_tol = 0.02;  // rad, a few times the sampling error of theta
  EXPECT_NEAR(e.orientation_rad, 0.5 * std::atan2(2.4, 3.0), k_angle_tol);
  for (const EllipseLevel& l : e.levels) {
    const double a = std::sqrt(l.chi_square * (2.5 + root));
    const double b = std::sqrt(l.chi_square * (2.5 - root));
    EXPECT_NEAR(l.semi_major, a, k_axis_rel_tol * a);
    EXPECT_NEAR(l.semi_minor, b, k_axis_rel_tol * b);
    // The fraction inside is binomial: four standard errors sqrt(P (1 - P) / n).
    const double tol = 4.0 * std::sqrt(l.probability * (1.0 - l.probability) / k_n);
    EXPECT_NEAR(l.inside_fraction, l.probability, tol) << l.sigma << " sigma";
  }
  const std::vector<Eigen::Vector2d> ring = e.boundary(e.levels[0], 8);
  ASSERT_EQ(ring.size(), 9u);
  EXPECT_EQ(ring.front(), ring.back());
  const Eigen::Matrix2d inverse = e.covariance.inverse();
  for (const Eigen::Vector2d& p : ring) {
    const Eigen::Vector2d d = p - e.mean;
    EXPECT_NEAR(d.dot(inverse * d), e.levels[0].chi_square, 1e-9);
  }
}

TEST(CovarianceEllipse, NeedsThreeFinitePairs) {
  EXPECT_EQ(covariance_ellipse(std::vector<double>{1, 2}, std::vector<double>{1, 3}).count, 0u);
  EXPECT_EQ(covariance_ellipse(std::vector<double>{1, 2, 3}, std::vector<double>{2, 4, 6}).count,
            0u);  // singular: on a line
}

}  // namespace
}  // namespace simspace::montecarlo
