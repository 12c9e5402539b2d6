#include "simspace/nlp/path_constraint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "simspace/core/error.hpp"

namespace simspace::nlp {
namespace {

// Trapezoidal integration of a constant integrand is exact up to round-off.
constexpr double k_round_off = 1e-12;

TEST(PathConstraint, SignFollowsTheSmallestSample) {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0};
  const std::vector<double> ok{3.0, 2.0, 1.0, 2.0};
  const std::vector<double> bad{3.0, 2.0, -0.5, 2.0};
  EXPECT_GT(path_constraint_functional(t, ok), 0.0);
  EXPECT_LT(path_constraint_functional(t, bad), 0.0);
}

TEST(PathConstraint, ConstantHistoryGivesXiTimesAexpMinusBxiTimesDuration) {
  const std::vector<double> t{0.0, 0.5, 2.0, 4.0};
  const std::vector<double> xi(4, 0.3);
  PathConstraintConstants c;
  c.a_per_s = 2.0;
  c.b = 1.5;
  const double expected = 0.3 * 2.0 * std::exp(-1.5 * 0.3) * 4.0;
  EXPECT_NEAR(path_constraint_functional(t, xi, c), expected, k_round_off);
}

TEST(PathConstraint, ClampsTheExponentSoDeepViolationsDoNotOverflow) {
  const std::vector<double> t{0.0, 1.0};
  const std::vector<double> xi(2, -1e6);
  PathConstraintConstants c;  // C_min = -10
  const double expected = -1e6 * std::exp(10.0);
  EXPECT_NEAR(path_constraint_functional(t, xi, c) / expected, 1.0, k_round_off);
}

TEST(PathConstraint, LongerViolationsWeighMore) {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0};
  const std::vector<double> brief{1.0, -0.5, 1.0, 1.0};
  const std::vector<double> longer{1.0, -0.5, -0.5, 1.0};
  EXPECT_LT(path_constraint_functional(t, longer), path_constraint_functional(t, brief));
}

TEST(PathConstraint, BadInputIsAnInputError) {
  const std::vector<double> t{0.0, 1.0, 1.0};
  const std::vector<double> xi{1.0, 1.0, 1.0};
  EXPECT_THROW(path_constraint_functional(t, xi), InputError);  // not increasing
  EXPECT_THROW(path_constraint_functional(std::vector<double>{0.0}, std::vector<double>{1.0}),
               InputError);
  const std::vector<double> t2{0.0, 1.0};
  EXPECT_THROW(path_constraint_functional(t2, xi), InputError);  // sizes differ
  PathConstraintConstants c;
  c.c_min = 1.0;
  EXPECT_THROW(path_constraint_functional(t2, std::vector<double>{1.0, 1.0}, c), InputError);
}

}  // namespace
}  // namespace simspace::nlp
