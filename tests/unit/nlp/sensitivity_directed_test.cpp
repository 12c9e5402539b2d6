// The sensitivity-directed search of paper §3.3 (nlp/sensitivity_directed.hpp): minima of
// smooth functions whose minima are known, with and without active bounds and constraints
// (through the method of multipliers, as level 3 uses it), the stop on saturation, and the two
// orders of the variables.

#include "simspace/nlp/sensitivity_directed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "nlp_testing.hpp"
#include "simspace/core/error.hpp"
#include "simspace/nlp/method_of_multipliers.hpp"

namespace simspace::nlp {
namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();
/// A minimum located to this in x (the tests' functions are smooth; the search's stopping
/// tests are set far below it).
constexpr double k_x_tol = 1e-6;

using testing::v;

UnconstrainedOptions tight() {
  UnconstrainedOptions o;
  o.gradient_tol = 1e-8;  // central differences of these functions: ~1e-10
  o.x_tol = 1e-13;
  o.f_tol = 1e-16;
  o.max_evaluations = 20000;
  o.differences.forward = false;  // central: slopes to ~1e-10, below the tests' tolerances
  return o;
}

TEST(ParabolaVertex, ThroughThreePointsOfAKnownParabola) {
  // f = 3 (s - 0.7)^2 + 2: vertex 0.7, f'' = 6.
  const auto f = [](double s) { return 3.0 * (s - 0.7) * (s - 0.7) + 2.0; };
  double c = 0.0;
  EXPECT_NEAR(parabola_vertex(-1.0, f(-1.0), 0.5, f(0.5), 2.0, f(2.0), c), 0.7, 1e-14);
  EXPECT_NEAR(c, 6.0, 1e-12);
  // Concave or collinear points have no minimum.
  EXPECT_TRUE(std::isnan(parabola_vertex(0.0, 0.0, 1.0, 1.0, 2.0, 2.0, c)));
  EXPECT_TRUE(std::isnan(parabola_vertex(0.0, 0.0, 1.0, 1.0, 2.0, 0.0, c)));
}

TEST(SensitivityDirected, ASeparableQuadraticInOneCycle) {
  // Along each variable the first parabola (two points and the slope) is exact: one cycle
  // reaches the minimum, the next one's sensitivities confirm it.
  const VecX a = v({1.0, -2.0, 3.0});
  const VecX w = v({1.0, 10.0, 100.0});
  const ScalarFunction f = [&](const VecX& x) {
    return (w.array() * (x - a).array().square()).sum();
  };
  const SensitivityDirectedMinimiser m(tight());
  const UnconstrainedResult r =
      m.minimise(f, VecX::Zero(3), VecX::Constant(3, -k_inf), VecX::Constant(3, k_inf));
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LT((r.x - a).lpNorm<Eigen::Infinity>(), k_x_tol);
  EXPECT_LE(r.iterations, 2);
  std::printf("separable: %d cycles, %d evaluations (%s)\n", r.iterations, r.evaluations,
              r.message.c_str());
}

/// A coupled quadratic (condition number ~30) with its minimum at (1, -0.5, 2).
double coupled(const VecX& x) {
  const double d0 = x[0] - 1.0, d1 = x[1] + 0.5, d2 = x[2] - 2.0;
  return 4.0 * d0 * d0 + 3.0 * d0 * d1 + 2.0 * d1 * d1 + d1 * d2 + 0.5 * d2 * d2 + 0.2 * d0 * d2;
}

/// A curved valley x2 = x1^2 (Rosenbrock's with its wall 10 instead of 100 high).
double banana(const VecX& x) {
  return 10.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
}

TEST(SensitivityDirected, CoupledFunctionsInBothOrders) {
  for (const char* name : {"sensitivity_directed", "sensitivity_directed:descending"}) {
    const auto m = make_minimiser(name, tight());
    const UnconstrainedResult c =
        m->minimise(coupled, VecX::Zero(3), VecX::Constant(3, -k_inf), VecX::Constant(3, k_inf));
    EXPECT_TRUE(c.converged) << name << ": " << c.message;
    EXPECT_LT((c.x - v({1.0, -0.5, 2.0})).lpNorm<Eigen::Infinity>(), k_x_tol) << name;
    const UnconstrainedResult r =
        m->minimise(banana, v({-1.2, 1.0}), VecX::Constant(2, -k_inf), VecX::Constant(2, k_inf));
    EXPECT_TRUE(r.converged) << name << ": " << r.message;
    EXPECT_LT((r.x - v({1.0, 1.0})).lpNorm<Eigen::Infinity>(), 1e-5) << name;
    std::printf("%s: coupled %d evaluations, curved valley %d evaluations (%s)\n", name,
                c.evaluations, r.evaluations, r.message.c_str());
  }
}

TEST(SensitivityDirected, AnActiveBoundHoldsItsVariable) {
  // The unconstrained minimum (1, -0.5, 2) lies beyond x1 <= 0.5: the minimum on the box has
  // x1 = 0.5 and the others minimising the rest (d f / d x2 = d f / d x3 = 0 at x1 = 0.5).
  const VecX lower = VecX::Constant(3, -10.0);
  const VecX upper = v({0.5, 10.0, 10.0});
  const SensitivityDirectedMinimiser m(tight());
  const UnconstrainedResult r = m.minimise(coupled, VecX::Zero(3), lower, upper);
  EXPECT_TRUE(r.converged) << r.message;
  // Stationarity in x2, x3 at d0 = -0.5: [4 1; 1 1] (d1, d2) = -(3 d0, 0.2 d0).
  const Eigen::Matrix2d h{{4.0, 1.0}, {1.0, 1.0}};
  const Eigen::Vector2d d = h.ldlt().solve(-Eigen::Vector2d(3.0 * -0.5, 0.2 * -0.5));
  EXPECT_DOUBLE_EQ(r.x[0], 0.5);
  EXPECT_NEAR(r.x[1], d[0] - 0.5, k_x_tol);
  EXPECT_NEAR(r.x[2], d[1] + 2.0, k_x_tol);
  EXPECT_LT(r.projected_gradient, 1e-7);
}

TEST(SensitivityDirected, StopsWhenJSaturates) {
  // A quartic bowl: the sensitivities vanish only slowly, so with no gradient test the search
  // must stop on its saturation test, near the minimum, long before its budget.
  const ScalarFunction f = [](const VecX& x) { return std::pow(x[0] - 1.0, 4) + std::pow(x[1], 4); };
  UnconstrainedOptions o = tight();
  o.gradient_tol = 0.0;
  o.f_tol = 1e-12;
  const SensitivityDirectedMinimiser m(o);
  const UnconstrainedResult r =
      m.minimise(f, v({3.0, -2.0}), VecX::Constant(2, -k_inf), VecX::Constant(2, k_inf));
  EXPECT_TRUE(r.converged);
  EXPECT_NE(r.message.find("saturated"), std::string::npos) << r.message;
  EXPECT_LT(r.f, 1e-8);
  EXPECT_LT(r.evaluations, o.max_evaluations / 10);
}

TEST(SensitivityDirected, InsideTheMethodOfMultipliersEqualityAndInequality) {
  // min (x1 - 1)^2 + (x2 - 2)^2  s.t.  x1 + x2 = 1: (0, 1); and with x1 + x2 >= 4 instead
  // (active): (1.5, 2.5); with x1 + x2 >= 2 (inactive): (1, 2).
  NlpProblem p;
  p.n = 2;
  p.objective = [](const VecX& x) { return std::pow(x[0] - 1.0, 2) + std::pow(x[1] - 2.0, 2); };
  p.equalities = [](const VecX& x) { return v({x[0] + x[1] - 1.0}); };
  MultiplierOptions mo;
  mo.violation_tol = 1e-9;
  mo.stationarity_tol = 1e-8;
  UnconstrainedOptions o = tight();
  const SensitivityDirectedMinimiser inner(o);
  const NlpResult eq = solve_method_of_multipliers(p, VecX::Zero(2), inner, mo);
  EXPECT_TRUE(eq.converged) << eq.message;
  EXPECT_LT((eq.x - v({0.0, 1.0})).lpNorm<Eigen::Infinity>(), k_x_tol);
  p.equalities = nullptr;
  for (const auto& [limit, x_star] : {std::pair{4.0, v({1.5, 2.5})}, std::pair{2.0, v({1.0, 2.0})}}) {
    const double l = limit;
    p.inequalities = [l](const VecX& x) { return v({x[0] + x[1] - l}); };
    const NlpResult in = solve_method_of_multipliers(p, VecX::Zero(2), inner, mo);
    EXPECT_TRUE(in.converged) << l << ": " << in.message;
    EXPECT_LT((in.x - x_star).lpNorm<Eigen::Infinity>(), k_x_tol) << l;
  }
}

TEST(SensitivityDirected, BadOptionsAreInputErrors) {
  SensitivityDirectedOptions s;
  s.trials_per_variable = 0;
  EXPECT_THROW(SensitivityDirectedMinimiser({}, s), InputError);
  s = {};
  s.initial_step = 0.0;
  EXPECT_THROW(SensitivityDirectedMinimiser({}, s), InputError);
  EXPECT_THROW((void)make_minimiser("sensitivity_directed:sideways"), InputError);
}

}  // namespace
}  // namespace simspace::nlp
