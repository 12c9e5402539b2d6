#include "simspace/nlp/step_study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "simspace/nlp/finite_difference.hpp"

namespace simspace::nlp {
namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();

// A smooth function of two variables with a deterministic high-frequency "noise" of relative
// size k_noise, as a flight with adaptive steps has (~1e-8 relative in its outputs): the
// noise's wavelength, ~1e-9 in x, is far below any useful difference step, so it acts as
// random for the differences.
constexpr double k_noise = 1e-8;

VecX noisy(const VecX& x) {
  const double wobble = k_noise * std::sin(1e9 * x[0] + 7.3e8 * x[1]);
  VecX f(2);
  f << std::sin(x[0]) * std::exp(0.5 * x[1]) + wobble, x[0] * x[0] + 3.0 * x[1] + wobble;
  return f;
}

Eigen::Matrix2d exact_jacobian(const VecX& x) {
  Eigen::Matrix2d j;
  j << std::cos(x[0]) * std::exp(0.5 * x[1]), 0.5 * std::sin(x[0]) * std::exp(0.5 * x[1]),
      2.0 * x[0], 3.0;
  return j;
}

VecX point() { return (VecX(2) << 0.7, -0.4).finished(); }
VecX lower() { return VecX::Constant(2, -k_inf); }
VecX upper() { return VecX::Constant(2, k_inf); }

double worst_error(const Eigen::MatrixXd& j, const Eigen::Matrix2d& exact) {
  return (j - exact).cwiseAbs().maxCoeff();
}

// With noise e the balanced forward step is ~sqrt(e) = 1e-4 and its error ~2 sqrt(e |f''|)
// ~ 2e-4; a fixed relative step of 1e-7 (the value that made a 6-DOF problem oscillate) has a
// noise error of e / h ~ 0.1. The studied steps must give derivatives good to 2e-3 (ten times
// the balanced error, for the decade grid of trial steps) where the fixed step misses by
// more than 2e-2.
constexpr double k_studied_error = 2e-3;
constexpr double k_fixed_error = 2e-2;

TEST(StepStudy, ChoosesStepsThatDifferenceANoisyFunctionWell) {
  const VecX x = point();
  const StepStudyResult s = study_difference_steps(noisy, x, noisy(x), lower(), upper());
  ASSERT_EQ(s.steps.size(), 2U);
  EXPECT_EQ(s.evaluations, 14);
  DifferenceScheme studied;
  studied.forward = true;
  studied.steps = s.steps;
  DifferenceScheme fixed;
  fixed.forward = true;
  fixed.relative_step = 1e-7;
  const Eigen::MatrixXd j_studied =
      finite_difference_jacobian(noisy, x, noisy(x), lower(), upper(), studied);
  const Eigen::MatrixXd j_fixed =
      finite_difference_jacobian(noisy, x, noisy(x), lower(), upper(), fixed);
  EXPECT_LT(worst_error(j_studied, exact_jacobian(x)), k_studied_error)
      << "steps " << s.steps[0] << ", " << s.steps[1];
  EXPECT_GT(worst_error(j_fixed, exact_jacobian(x)), k_fixed_error);
  for (const double h : s.steps) {
    EXPECT_GE(h, 1e-5);  // not in the noise: sqrt(1e-8) = 1e-4, within the decade grid
    EXPECT_LE(h, 1e-3);
  }
}

TEST(StepStudy, ChoosesSmallStepsForAFunctionExactToRoundOff) {
  const auto smooth = [](const VecX& x) {
    VecX f(1);
    f << std::sin(x[0]) * std::exp(0.5 * x[1]);
    return f;
  };
  const VecX x = point();
  const StepStudyResult s = study_difference_steps(smooth, x, smooth(x), lower(), upper());
  // Round-off e ~ 1e-16 balances at sqrt(e) ~ 1e-8: the study must not stop at a coarse step.
  for (const double h : s.steps) EXPECT_LE(h, 1e-6);
}

TEST(StepStudy, ProbesBackwardsAtAnUpperBoundAndPrefetchesItsPoints) {
  const VecX x = point();
  VecX up = upper();
  up[0] = x[0];  // no room above x_0
  std::vector<VecX> seen;
  StepStudyOptions o;
  o.prefetch = [&](std::span<const VecX> points) { seen.assign(points.begin(), points.end()); };
  int calls = 0;
  const auto f = [&](const VecX& p) {
    ++calls;
    EXPECT_LE(p[0], up[0]);
    return noisy(p);
  };
  const StepStudyResult s = study_difference_steps(f, x, noisy(x), lower(), up, o);
  EXPECT_EQ(calls, s.evaluations);
  // The last prefetch announced the second variable's seven trial points.
  ASSERT_EQ(seen.size(), o.trial_steps.size());
  for (const VecX& p : seen) EXPECT_EQ(p[0], x[0]);
}

TEST(DifferencePoints, AreThePointsTheDifferencesEvaluate) {
  const VecX x = point();
  VecX up = upper();
  up[1] = x[1];  // central differences go one-sided (backwards) in x_1
  for (const bool forward : {false, true}) {
    DifferenceScheme scheme;
    scheme.forward = forward;
    std::vector<VecX> evaluated;
    const auto f = [&](const VecX& p) {
      evaluated.push_back(p);
      return noisy(p);
    };
    std::vector<VecX> announced;
    scheme.prefetch = [&](std::span<const VecX> points) {
      announced.assign(points.begin(), points.end());
    };
    (void)finite_difference_jacobian(f, x, noisy(x), lower(), up, scheme);
    EXPECT_EQ(announced, difference_points(x, lower(), up, scheme));
    ASSERT_EQ(evaluated.size(), announced.size());
    for (std::size_t k = 0; k < evaluated.size(); ++k) {
      EXPECT_TRUE(evaluated[k] == announced[k]) << k;  // bit for bit: a cache must hit
    }
  }
}

}  // namespace
}  // namespace simspace::nlp
