#include "simspace/montecarlo/normal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace simspace::montecarlo {
namespace {

// A few ulp at order one after the Halley step.
constexpr double k_quantile_tol = 1e-14;

TEST(NormalQuantile, GivesTheTabulatedQuantiles) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, k_quantile_tol);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, k_quantile_tol);
  EXPECT_NEAR(normal_quantile(0.8413447460685429), 1.0, k_quantile_tol);
  EXPECT_NEAR(normal_quantile(0.0013498980316300946), -3.0, k_quantile_tol * 3);
  EXPECT_NEAR(normal_survival_quantile(0.0013498980316300946), 3.0, k_quantile_tol * 3);
}

TEST(NormalQuantile, InvertsTheCdfFromTheDeepTailToTheCentre) {
  for (double z = -8.0; z <= 8.0; z += 0.37) {
    const double p = normal_cdf(z);
    const double back = z <= 0 ? normal_quantile(p) : normal_survival_quantile(normal_survival(z));
    EXPECT_NEAR(back, z, 1e-12 * (1.0 + std::abs(z))) << "z = " << z;
  }
}

TEST(NormalQuantile, IsNanOutsideTheOpenInterval) {
  EXPECT_TRUE(std::isnan(normal_quantile(0.0)));
  EXPECT_TRUE(std::isnan(normal_quantile(1.0)));
  EXPECT_TRUE(std::isnan(normal_quantile(-0.1)));
}

}  // namespace
}  // namespace simspace::montecarlo
