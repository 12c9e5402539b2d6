#include "simspace/nlp/unconstrained.hpp"

#include <gtest/gtest.h>

#include <vector>

#include <cmath>
#include <limits>

#include "simspace/core/error.hpp"
#include "simspace/nlp/finite_difference.hpp"

namespace simspace::nlp {
namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();

// Rosenbrock's banana valley, minimum 0 at (1, 1); the classic start is (-1.2, 1).
double rosenbrock(const VecX& x) {
  return (1.0 - x[0]) * (1.0 - x[0]) + 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]);
}

VecX start() {
  return (VecX(2) << -1.2, 1.0).finished();
}
VecX free_lower() {
  return VecX::Constant(2, -k_inf);
}
VecX free_upper() {
  return VecX::Constant(2, k_inf);
}

// The valley's curvature across its floor is ~1000 and along it ~1, so f <= 1e-14 implies
// |x - x*| <~ 1e-7; 1e-6 in x is what the brief asks of every minimiser.
constexpr double k_x_tol = 1e-6;

class RosenbrockByName : public ::testing::TestWithParam<const char*> {};

TEST_P(RosenbrockByName, ReachesTheMinimumFromTheClassicStart) {
  const auto m = make_minimiser(GetParam());
  EXPECT_EQ(m->name(), GetParam());
  const UnconstrainedResult r = m->minimise(rosenbrock, start(), free_lower(), free_upper());
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.x[0], 1.0, k_x_tol) << r.message;
  EXPECT_NEAR(r.x[1], 1.0, k_x_tol) << r.message;
  EXPECT_LT(r.f, 1e-12);
  EXPECT_GT(r.evaluations, 10);  // a minimiser that did not evaluate f cannot have found it
  std::printf("%-18s x = (%.10f, %.10f) f = %.3e evals = %d (%s)\n", GetParam(), r.x[0], r.x[1],
              r.f, r.evaluations, r.message.c_str());
}

INSTANTIATE_TEST_SUITE_P(EachMinimiser, RosenbrockByName,
                         ::testing::Values("bfgs", "nelder_mead", "nlopt:LN_BOBYQA",
                                           "nlopt:LD_LBFGS"));

// With x0 <= 0.5 the valley floor y = x^2 is still reachable and (1 - x)^2 is least at the
// bound: the constrained minimum is (0.5, 0.25) exactly.
TEST_P(RosenbrockByName, StopsOnAnActiveBound) {
  const auto m = make_minimiser(GetParam());
  const VecX upper = (VecX(2) << 0.5, k_inf).finished();
  const UnconstrainedResult r = m->minimise(rosenbrock, start(), free_lower(), upper);
  EXPECT_LE(r.x[0], 0.5);  // never outside the box
  EXPECT_NEAR(r.x[0], 0.5, k_x_tol) << r.message;
  EXPECT_NEAR(r.x[1], 0.25, k_x_tol) << r.message;
}

TEST(MakeMinimiser, UnknownNamesAreInputErrors) {
  EXPECT_THROW(make_minimiser("newton"), InputError);
  EXPECT_THROW(make_minimiser("nlopt:LN_NO_SUCH_THING"), InputError);
  EXPECT_THROW(make_minimiser("nlopt:GN_DIRECT"), InputError);  // global: needs finite bounds
  try {
    make_minimiser("simplex", {}, "phases[1].minimiser");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "phases[1].minimiser");
  }
}

TEST(Minimise, BadArgumentsAreInputErrors) {
  const auto m = make_minimiser("bfgs");
  EXPECT_THROW(m->minimise(rosenbrock, start(), VecX::Zero(3), free_upper()), InputError);
  EXPECT_THROW(m->minimise(rosenbrock, start(), VecX::Constant(2, 1.0), VecX::Zero(2)), InputError);
  EXPECT_THROW(m->minimise(ScalarFunction{}, start(), free_lower(), free_upper()), InputError);
  UnconstrainedOptions bad;
  bad.max_evaluations = 0;
  EXPECT_THROW(make_minimiser("nelder_mead", bad), InputError);
}

// Central differences with h ~ eps^(1/3) are accurate to ~eps^(2/3) |f| ~ 4e-11 |f| per unit
// of x; the Rosenbrock gradient at (-1.2, 1) is ~(-215.6, -88), |f| = 24.2: allow 1e-7.
constexpr double k_fd_tol = 1e-7;

TEST(FiniteDifference, MatchesTheAnalyticGradientInsideAndAtBounds) {
  const VecX x = start();
  const VecX exact = (VecX(2) << -2.0 * (1.0 - x[0]) - 400.0 * x[0] * (x[1] - x[0] * x[0]),
                      200.0 * (x[1] - x[0] * x[0]))
                         .finished();
  VecX grad;
  finite_difference_gradient(rosenbrock, x, rosenbrock(x), free_lower(), free_upper(), grad);
  EXPECT_NEAR(grad[0], exact[0], k_fd_tol * 300.0);
  EXPECT_NEAR(grad[1], exact[1], k_fd_tol * 300.0);
  // At x0 = upper bound the one-sided three-point formula is used and is still O(h^2):
  // looser by the larger stencil, 1e-4 relative.
  const VecX upper = x;
  finite_difference_gradient(rosenbrock, x, rosenbrock(x), free_lower(), upper, grad);
  EXPECT_NEAR(grad[0], exact[0], 1e-4 * std::abs(exact[0]));
  EXPECT_NEAR(grad[1], exact[1], 1e-4 * std::abs(exact[1]));
}

TEST(FiniteDifference, JacobianProbesTheGradientsPointsAndMatchesTheAnalyticOne) {
  // c(x) = (rosenbrock(x), x0 x1^2): the Jacobian of a scheme must use exactly the points its
  // gradient uses (a shared evaluation cache then pays once), and be as accurate.
  const VecX x = start();
  std::vector<VecX> gradient_points, jacobian_points;
  const ScalarFunction f = [&](const VecX& p) {
    gradient_points.push_back(p);
    return rosenbrock(p);
  };
  const VectorFunction c = [&](const VecX& p) {
    jacobian_points.push_back(p);
    return (VecX(2) << rosenbrock(p), p[0] * p[1] * p[1]).finished();
  };
  const VecX exact0 = (VecX(2) << -2.0 * (1.0 - x[0]) - 400.0 * x[0] * (x[1] - x[0] * x[0]),
                       200.0 * (x[1] - x[0] * x[0]))
                          .finished();
  const VecX exact1 = (VecX(2) << x[1] * x[1], 2.0 * x[0] * x[1]).finished();
  // Forward differences at the default sqrt(eps) step: error ~ h |f''| / 2 + eps |f| / h,
  // ~1e-5 here for Rosenbrock's curvature ~1300 at x; central as in the test above.
  struct Case {
    DifferenceScheme scheme;
    double tol;
  };
  const VecX upper_at_x = x;  // x on its upper bound: backward or one-sided probes
  DifferenceScheme forward;
  forward.forward = true;
  for (const Case& k : {Case{forward, 2e-5}, Case{DifferenceScheme{}, k_fd_tol * 300.0}}) {
    for (const VecX& upper : {free_upper(), upper_at_x}) {
      gradient_points.clear();
      jacobian_points.clear();
      VecX grad;
      finite_difference_gradient(f, x, rosenbrock(x), free_lower(), upper, grad, k.scheme);
      const Eigen::MatrixXd jac =
          finite_difference_jacobian(c, x, c(x), free_lower(), upper, k.scheme);
      jacobian_points.erase(jacobian_points.begin());  // the base point c(x)
      ASSERT_EQ(gradient_points.size(), jacobian_points.size());
      for (std::size_t i = 0; i < gradient_points.size(); ++i) {
        EXPECT_EQ(gradient_points[i], jacobian_points[i]) << "probe " << i;
        EXPECT_LE(gradient_points[i][0], upper[0]);
        EXPECT_LE(gradient_points[i][1], upper[1]);
      }
      EXPECT_EQ(jac.row(0).transpose(), grad);
      const double rel = (upper == upper_at_x && !k.scheme.forward) ? 1e-4 : 0.0;
      for (Eigen::Index j = 0; j < 2; ++j) {
        EXPECT_NEAR(jac(0, j), exact0[j], std::max(k.tol * 300.0, rel * std::abs(exact0[j])));
        EXPECT_NEAR(jac(1, j), exact1[j], std::max(k.tol * 10.0, rel * std::abs(exact1[j])));
      }
    }
  }
}

}  // namespace
}  // namespace simspace::nlp

namespace simspace::nlp {
namespace {

// Rosenbrock in (x0, x1) plus a variable of magnitude 1000 already at its minimum. With the
// x_tol test scaled by the largest |x_j| (the old rule), steps below 1e-6 (1 + 1000) ~ 1e-3
// count as converged and the run ends 7e-6 from the minimum (observed); tested per
// component, x0 and x1 resolve to ~1e-8 (observed).
double rosenbrock_and_large(const VecX& x) {
  const double d = x[2] - 1000.0;
  return rosenbrock(x.head(2)) + d * d;
}

TEST(Bfgs, StepTestIsPerComponent) {
  UnconstrainedOptions o;
  o.gradient_tol = 0.0;  // only the step and decrease tests may stop it
  o.f_tol = 0.0;
  o.x_tol = 1e-6;
  const BfgsMinimiser bfgs(o);
  const VecX x0 = (VecX(3) << -1.2, 1.0, 1000.0).finished();
  const UnconstrainedResult r =
      bfgs.minimise(rosenbrock_and_large, x0, VecX::Constant(3, -k_inf), VecX::Constant(3, k_inf));
  // 1e-6, the accuracy every minimiser is held to above, separates the two.
  constexpr double k_step_test_tol = 1e-6;
  EXPECT_NEAR(r.x[0], 1.0, k_step_test_tol) << r.message;
  EXPECT_NEAR(r.x[1], 1.0, k_step_test_tol) << r.message;
  std::printf("per-component x_tol: x = (%.9f, %.9f), %d evals (%s)\n", r.x[0], r.x[1],
              r.evaluations, r.message.c_str());
}

TEST(Bfgs, ControlSuppliesGradientToleranceAndReportsProjectedGradient) {
  const BfgsMinimiser bfgs;  // gradient_tol 1e-10 by default
  MinimiseControl loose;
  loose.gradient_tol = 1e-2;  // an inexact solve
  const UnconstrainedResult r =
      bfgs.minimise(rosenbrock, start(), free_lower(), free_upper(), loose);
  const UnconstrainedResult tight = bfgs.minimise(rosenbrock, start(), free_lower(), free_upper());
  EXPECT_EQ(r.message, "projected gradient below tolerance");
  EXPECT_LE(r.projected_gradient, 1e-2 * std::max(1.0, r.f));
  EXPECT_LT(r.evaluations, tight.evaluations);
  EXPECT_LT(tight.projected_gradient, r.projected_gradient);
  // Methods without a gradient say so.
  const auto nm = make_minimiser("nelder_mead");
  EXPECT_TRUE(
      std::isnan(nm->minimise(rosenbrock, start(), free_lower(), free_upper()).projected_gradient));
  MinimiseControl bad;
  bad.gradient_tol = 0.0;
  EXPECT_THROW(bfgs.minimise(rosenbrock, start(), free_lower(), free_upper(), bad), InputError);
}

// f = 1/2 x^T (A + K) x - b^T x with a stiff known part K = k v v^T (a penalty's Gauss-Newton
// term, k = 1e4) and a mild rest A = diag(1, 2, 3). Given K, BFGS models only A, so that
// the soft directions are found although the Hessian's condition number is ~1e5.
TEST(Bfgs, KnownHessianPartIsUsed) {
  const Eigen::Index n = 3;
  const VecX v = (VecX(3) << 1.0, 2.0, -1.0).finished();
  const double k = 1e4;
  const Eigen::MatrixXd a = VecX((VecX(3) << 1.0, 2.0, 3.0).finished()).asDiagonal();
  const Eigen::MatrixXd known = k * v * v.transpose();
  const VecX b = (VecX(3) << 1.0, -1.0, 0.5).finished();
  const Eigen::MatrixXd h = a + known;
  const VecX x_star = h.ldlt().solve(b);
  const ScalarFunction f = [&](const VecX& x) { return 0.5 * x.dot(h * x) - b.dot(x); };
  MinimiseControl c;
  c.gradient = [&](const VecX& x, double, VecX& g) { g = h * x - b; };
  c.evaluations_per_gradient = 0;
  c.known_hessian = [&](const VecX&, Eigen::MatrixXd& out) { out = known; };
  UnconstrainedOptions o;
  o.gradient_tol = 1e-12;
  const UnconstrainedResult r = BfgsMinimiser(o).minimise(
      f, VecX::Zero(n), VecX::Constant(n, -k_inf), VecX::Constant(n, k_inf), c);
  // f carries round-off ~eps k |x|^2 ~ 1e-12 from the stiff term, which limits the line
  // search to |x - x*| ~ sqrt(1e-12 / 1) = 1e-6 along the soft directions (curvature >= 1).
  constexpr double k_known_tol = 1e-6;
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT((r.x - x_star).lpNorm<Eigen::Infinity>(), k_known_tol) << r.message;
  // A quadratic with 3 unknowns: a few secant updates suffice (observed iterations printed).
  EXPECT_LT(r.iterations, 20);
  std::printf("known Hessian: %d iterations, |x - x*| %.2e (%s)\n", r.iterations,
              (r.x - x_star).lpNorm<Eigen::Infinity>(), r.message.c_str());
}

}  // namespace
}  // namespace simspace::nlp
