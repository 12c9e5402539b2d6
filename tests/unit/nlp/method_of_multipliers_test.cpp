#include "simspace/nlp/method_of_multipliers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "nlp_testing.hpp"
#include "simspace/core/error.hpp"
#include "simspace/nlp/nlopt_adapter.hpp"

namespace simspace::nlp {
namespace {

// Problems from Hock & Schittkowski, "Test Examples for Nonlinear Programming Codes" (1981).
// Each carries its start, published optimum and (where derivable by hand) KKT multipliers in
// our sign convention: grad I + lambda^T grad h - mu^T grad g = 0, mu >= 0.
struct HsCase {
  std::string name;
  NlpProblem problem;
  VecX x0, x_star;
  double f_star = 0.0;
  VecX lambda_star, mu_star;  // empty: not checked
};

using testing::v;

HsCase hs6() {
  HsCase c{"HS6", {}, v({-1.2, 1.0}), v({1.0, 1.0}), 0.0, v({0.0}), {}};
  c.problem.n = 2;
  c.problem.objective = [](const VecX& x) { return (1.0 - x[0]) * (1.0 - x[0]); };
  c.problem.equalities = [](const VecX& x) { return v({10.0 * (x[1] - x[0] * x[0])}); };
  return c;
}

HsCase hs7() {
  // At (0, sqrt 3): grad I = (0, -1), grad h = (0, 2 sqrt 3)  =>  lambda = 1 / (2 sqrt 3).
  HsCase c{"HS7",
           {},
           v({2.0, 2.0}),
           v({0.0, std::sqrt(3.0)}),
           -std::sqrt(3.0),
           v({1.0 / (2.0 * std::sqrt(3.0))}),
           {}};
  c.problem.n = 2;
  c.problem.objective = [](const VecX& x) { return std::log(1.0 + x[0] * x[0]) - x[1]; };
  c.problem.equalities = [](const VecX& x) {
    const double a = 1.0 + x[0] * x[0];
    return v({a * a + x[1] * x[1] - 4.0});
  };
  return c;
}

HsCase hs21() {
  // The optimum sits on the bound x1 = 2; the inequality is inactive (g = 10): mu = 0.
  HsCase c{"HS21", {}, v({-1.0, -1.0}), v({2.0, 0.0}), -99.96, {}, v({0.0})};
  c.problem.n = 2;
  c.problem.objective = [](const VecX& x) { return 0.01 * x[0] * x[0] + x[1] * x[1] - 100.0; };
  c.problem.inequalities = [](const VecX& x) { return v({10.0 * x[0] - x[1] - 10.0}); };
  c.problem.lower = v({2.0, -50.0});
  c.problem.upper = v({50.0, 50.0});
  return c;
}

HsCase hs35() {
  // At (4/3, 7/9, 4/9): grad I = (-2/9, -2/9, -4/9), grad g = (-1, -1, -2)  =>  mu = 2/9.
  HsCase c{"HS35",    {}, v({0.5, 0.5, 0.5}), v({4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0}),
           1.0 / 9.0, {}, v({2.0 / 9.0})};
  c.problem.n = 3;
  c.problem.objective = [](const VecX& x) {
    return 9.0 - 8.0 * x[0] - 6.0 * x[1] - 4.0 * x[2] + 2.0 * x[0] * x[0] + 2.0 * x[1] * x[1] +
           x[2] * x[2] + 2.0 * x[0] * x[1] + 2.0 * x[0] * x[2];
  };
  c.problem.inequalities = [](const VecX& x) { return v({3.0 - x[0] - x[1] - 2.0 * x[2]}); };
  c.problem.lower = VecX::Zero(3);
  c.problem.upper = VecX::Constant(3, std::numeric_limits<double>::infinity());
  return c;
}

NlpProblem hs71_problem() {
  NlpProblem p;
  p.n = 4;
  p.objective = [](const VecX& x) { return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]; };
  p.equalities = [](const VecX& x) { return v({x.squaredNorm() - 40.0}); };
  p.inequalities = [](const VecX& x) { return v({x[0] * x[1] * x[2] * x[3] - 25.0}); };
  p.lower = VecX::Constant(4, 1.0);
  p.upper = VecX::Constant(4, 5.0);
  return p;
}

/// HS71's multipliers from the stationarity of the Lagrangian in the free components
/// x2, x3, x4 (x1 sits on its lower bound) at the published optimum: 3 equations in
/// (lambda, mu), solved by least squares; the residual shows the published x* is a KKT point.
void hs71_multipliers(const VecX& x, double& lambda, double& mu, double& residual) {
  const Eigen::Vector3d grad_i(x[0] * x[3], x[0] * x[3] + 1.0, x[0] * (x[0] + x[1] + x[2]));
  const Eigen::Vector3d grad_h(2.0 * x[1], 2.0 * x[2], 2.0 * x[3]);
  const Eigen::Vector3d grad_g(x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2]);
  Eigen::Matrix<double, 3, 2> a;
  a.col(0) = grad_h;
  a.col(1) = -grad_g;
  const Eigen::Vector2d m = a.colPivHouseholderQr().solve(-grad_i);
  lambda = m[0];
  mu = m[1];
  residual = (a * m + grad_i).norm();
}

HsCase hs71() {
  HsCase c{"HS71",
           hs71_problem(),
           v({1.0, 5.0, 5.0, 1.0}),
           v({1.0, 4.74299963, 3.82114998, 1.37940829}),
           17.0140173,
           {},
           {}};
  double lambda = 0.0, mu = 0.0, residual = 0.0;
  hs71_multipliers(c.x_star, lambda, mu, residual);
  c.lambda_star = v({lambda});
  c.mu_star = v({mu});
  return c;
}

// Tolerances the brief asks for: 1e-6 in x, constraint violation below 1e-8.
constexpr double k_x_tol = 1e-6;
constexpr double k_violation_tol = 1e-8;
// HS publishes f* to 8 significant digits (HS71: 17.0140173, HS21: -99.96 exact).
constexpr double k_f_tol = 1e-6;
// Multipliers converge at the rate of x (linear in the outer loop); published x* of HS71 has
// 8 digits, which limits its hand-derived multipliers to ~1e-7; allow 1e-5.
constexpr double k_multiplier_tol = 1e-5;
// NLopt's SLSQP and the method of multipliers stop on different tests; both are within
// k_x_tol of x*, so of each other within 2 k_x_tol.
constexpr double k_agreement_tol = 2.0 * k_x_tol;

class HockSchittkowski : public ::testing::TestWithParam<HsCase (*)()> {};

TEST_P(HockSchittkowski, MethodOfMultipliersWithBfgsReachesThePublishedOptimum) {
  const HsCase c = GetParam()();
  const BfgsMinimiser bfgs;
  const NlpResult r = solve_method_of_multipliers(c.problem, c.x0, bfgs);
  EXPECT_TRUE(r.converged) << c.name << ": " << r.message;
  for (Eigen::Index i = 0; i < c.x_star.size(); ++i) {
    EXPECT_NEAR(r.x[i], c.x_star[i], k_x_tol) << c.name << " x[" << i << "]";
  }
  EXPECT_LT(r.max_violation, k_violation_tol) << c.name;
  EXPECT_NEAR(r.objective, c.f_star, k_f_tol * std::max(1.0, std::abs(c.f_star))) << c.name;
  for (Eigen::Index k = 0; k < c.lambda_star.size(); ++k) {
    EXPECT_NEAR(r.equality_multipliers[k], c.lambda_star[k], k_multiplier_tol) << c.name;
  }
  for (Eigen::Index k = 0; k < c.mu_star.size(); ++k) {
    EXPECT_NEAR(r.inequality_multipliers[k], c.mu_star[k], k_multiplier_tol) << c.name;
  }
  EXPECT_EQ(static_cast<int>(r.history.size()), r.outer);
  if (std::getenv("SIMSPACE_NLP_TRACE") != nullptr) {
    for (const OuterIterate& it : r.history) {
      std::printf("  I %.12f viol %.3e dmult %.3e penalty %.1e evals %d\n", it.objective,
                  it.max_violation, it.max_multiplier_change, it.max_penalty, it.inner_evaluations);
    }
  }
  std::printf(
      "%-5s outer %2d evals %6d |x-x*| %.2e viol %.2e lambda %s mu %s\n", c.name.c_str(), r.outer,
      r.inner_evaluations, (r.x - c.x_star).lpNorm<Eigen::Infinity>(), r.max_violation,
      r.equality_multipliers.size() ? std::to_string(r.equality_multipliers[0]).c_str() : "-",
      r.inequality_multipliers.size() ? std::to_string(r.inequality_multipliers[0]).c_str() : "-");
}

TEST_P(HockSchittkowski, NloptSlsqpAgreesWithTheMethodOfMultipliers) {
  const HsCase c = GetParam()();
  const NlpResult direct = solve_with_nlopt(c.problem, c.x0, "LD_SLSQP");
  const NlpResult mom = solve_method_of_multipliers(c.problem, c.x0, BfgsMinimiser{});
  EXPECT_TRUE(direct.converged) << c.name << ": " << direct.message;
  EXPECT_LT(direct.max_violation, k_violation_tol) << c.name;
  for (Eigen::Index i = 0; i < c.x_star.size(); ++i) {
    EXPECT_NEAR(direct.x[i], mom.x[i], k_agreement_tol) << c.name << " x[" << i << "]";
  }
  std::printf("%-5s SLSQP evals %5d |x_slsqp - x_mom| %.2e (%s)\n", c.name.c_str(),
              direct.inner_evaluations, (direct.x - mom.x).lpNorm<Eigen::Infinity>(),
              direct.message.c_str());
}

INSTANTIATE_TEST_SUITE_P(Problems, HockSchittkowski,
                         ::testing::Values(&hs6, &hs7, &hs21, &hs35, &hs71));

TEST(Hs71, PublishedOptimumIsAKktPoint) {
  // Sanity check of the reference multipliers used above: stationarity holds to the
  // 8 digits of the published x*, and mu >= 0 (the inequality is active).
  double lambda = 0.0, mu = 0.0, residual = 0.0;
  hs71_multipliers(hs71().x_star, lambda, mu, residual);
  EXPECT_LT(residual, 1e-6);
  EXPECT_GT(mu, 0.0);
}

TEST(MethodOfMultipliers, NelderMeadAlsoSolvesHs35) {
  // The derivative-free inner minimiser, slower but usable when J is not smooth. It stalls
  // earlier than BFGS; 1e-5 in x is what it reaches within its budget.
  constexpr double k_nm_x_tol = 1e-5;
  const HsCase c = hs35();
  MultiplierOptions o;
  o.violation_tol = 1e-9;
  o.multiplier_tol = 1e-7;
  const NlpResult r = solve_method_of_multipliers(c.problem, c.x0, NelderMeadMinimiser{}, o);
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_NEAR(r.x[i], c.x_star[i], k_nm_x_tol);
}

TEST(InequalityPenalty, IsContinuousAndSmoothAtTheSwitch) {
  const double mu = 0.7, c = 3.0, g_switch = mu / (2.0 * c);
  constexpr double k_dg = 1e-7;
  // Continuity: both sides of the switch give -mu^2 / (4C) (to O(dg)).
  EXPECT_NEAR(inequality_penalty(g_switch - k_dg, mu, c), -mu * mu / (4.0 * c), 1e-6);
  EXPECT_DOUBLE_EQ(inequality_penalty(g_switch + k_dg, mu, c), -mu * mu / (4.0 * c));
  // Slope -mu + 2Cg -> 0 from the active side: the term is C^1, which BFGS needs.
  const double slope =
      (inequality_penalty(g_switch, mu, c) - inequality_penalty(g_switch - k_dg, mu, c)) / k_dg;
  EXPECT_NEAR(slope, 0.0, 1e-5);
  // Violated constraint: slope -mu + 2Cg < 0 pushes g up.
  EXPECT_LT(inequality_penalty(-0.1, mu, c), inequality_penalty(-0.2, mu, c));
}

TEST(MethodOfMultipliers, BadInputIsAnInputError) {
  const HsCase c = hs71();
  const BfgsMinimiser bfgs;
  EXPECT_THROW(solve_method_of_multipliers(c.problem, v({1.0, 2.0}), bfgs), InputError);
  NlpProblem no_objective = c.problem;
  no_objective.objective = nullptr;
  EXPECT_THROW(solve_method_of_multipliers(no_objective, c.x0, bfgs), InputError);
  NlpProblem crossed = c.problem;
  crossed.lower[2] = 6.0;
  try {
    solve_method_of_multipliers(crossed, c.x0, bfgs);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "nlp.lower[2]");
  }
  NlpProblem zero = c.problem;
  zero.n = 0;
  EXPECT_THROW(solve_method_of_multipliers(zero, c.x0, bfgs), InputError);
  MultiplierOptions o;
  o.penalty_growth = 1.0;
  EXPECT_THROW(solve_method_of_multipliers(c.problem, c.x0, bfgs, o), InputError);
  EXPECT_THROW(solve_method_of_multipliers(c.problem, c.x0, bfgs, {}, v({0.0, 0.0})), InputError);
  EXPECT_THROW(solve_method_of_multipliers(c.problem, c.x0, bfgs, {}, VecX(), v({-1.0})),
               InputError);
  EXPECT_THROW(solve_with_nlopt(c.problem, c.x0, "LD_NOT_AN_ALGORITHM"), InputError);
}

}  // namespace
}  // namespace simspace::nlp

namespace simspace::nlp {
namespace {

/// An inner minimiser that stalls at once, as BFGS did on the SLV-3 problem ("step below
/// x_tol"), but reports its (large) projected gradient honestly.
class StallingMinimiser final : public UnconstrainedMinimiser {
 public:
  StallingMinimiser() : UnconstrainedMinimiser({}) {}
  std::string name() const override { return "stalling"; }

 private:
  UnconstrainedResult do_minimise(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                  const VecX& upper) const override {
    UnconstrainedResult r;
    r.x = x0;
    r.f = f(x0);
    r.evaluations = 1;
    r.converged = true;
    r.message = "step below x_tol";
    VecX grad;
    finite_difference_gradient(f, x0, r.f, lower, upper, grad);
    r.projected_gradient = grad.lpNorm<Eigen::Infinity>();
    return r;
  }
};

TEST(MethodOfMultipliers, AStalledInnerIsNotConvergence) {
  // min (x0 - 1)^2 + (x1 - 1)^2 subject to x0 - x1 = 0, from the feasible (0, 0): h = 0 there,
  // so the multiplier never moves and the old test (violation and multiplier change only)
  // declared convergence at (0, 0). The optimum is (1, 1); at (0, 0) the KKT residual is 2.
  NlpProblem p;
  p.n = 2;
  p.objective = [](const VecX& x) {
    return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 1.0) * (x[1] - 1.0);
  };
  p.equalities = [](const VecX& x) { return v({x[0] - x[1]}); };
  MultiplierOptions o;
  o.max_outer = 3;
  const NlpResult r = solve_method_of_multipliers(p, v({0.0, 0.0}), StallingMinimiser{}, o);
  EXPECT_FALSE(r.converged) << r.message;
  EXPECT_NE(r.message.find("KKT residual"), std::string::npos) << r.message;
}

// A problem shaped like the SLV-3 one: a linear objective in a variable of magnitude ~3, a
// steep equality (|dh/dx0| = 36) that couples it to a variable of magnitude ~136 (whose
// forward-difference step is 136 times larger), forward differences with step 1e-7.
//   min -x0 / 14  s.t.  h = 36 (x0 - 3) + 0.5 ((x1 - 136)^2 - 1) / 10 = 0, optimum at x1 = 136,
// x0 = 3 + 1 / 720. Differencing J = I + lambda h + K h^2 adds K (dh/dx_i)^2 step_i to each
// component (a bias that grows with K); the chain-rule gradient of J has only the
// constraint's own difference error times the multiplier.
NlpProblem steep_coupled() {
  NlpProblem p;
  p.n = 2;
  p.objective = [](const VecX& x) { return -x[0] / 14.0; };
  p.equalities = [](const VecX& x) {
    const double d = x[1] - 136.0;
    return v({36.0 * (x[0] - 3.0) + 0.05 * (d * d - 1.0)});
  };
  p.lower = v({1.0, 120.0});
  p.upper = v({15.0, 150.0});
  return p;
}

TEST(MethodOfMultipliers, StructuredDerivativesWithForwardDifferences) {
  const NlpProblem p = steep_coupled();
  const VecX x_star = v({3.0 + 0.05 / 36.0, 136.0});
  UnconstrainedOptions io;
  io.differences.forward = true;
  io.differences.relative_step = 1e-7;
  io.gradient_tol = 1e-9;
  io.x_tol = 1e-10;
  MultiplierOptions o;
  o.violation_tol = 1e-8;
  o.multiplier_tol = 1e-6;
  const NlpResult r = solve_method_of_multipliers(p, v({4.0, 131.0}), BfgsMinimiser(io), o);
  // Forward differences of step 1e-7 x 136 in x1 on a curvature 0.1: the Lagrangian's
  // gradient is off by ~1e-6 lambda, which moves x1 by ~1e-5 along the soft direction; allow 1e-4.
  constexpr double k_forward_x_tol = 1e-4;
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.x[0], x_star[0], k_forward_x_tol);
  EXPECT_NEAR(r.x[1], x_star[1], k_forward_x_tol);
  std::printf("steep coupled, forward: x = (%.8f, %.6f), %d evals, %d outer (%s)\n", r.x[0], r.x[1],
              r.inner_evaluations, r.outer, r.message.c_str());
}

TEST(MethodOfMultipliers, BadScheduleOptionsAreInputErrors) {
  const HsCase c = hs71();
  const BfgsMinimiser bfgs;
  MultiplierOptions o;
  o.stationarity_tol = 0.0;
  EXPECT_THROW(solve_method_of_multipliers(c.problem, c.x0, bfgs, o), InputError);
  o = MultiplierOptions{};
  o.inner_tol_reduction = 0.0;
  EXPECT_THROW(solve_method_of_multipliers(c.problem, c.x0, bfgs, o), InputError);
  o = MultiplierOptions{};
  o.initial_inner_tol = -1.0;
  EXPECT_THROW(solve_method_of_multipliers(c.problem, c.x0, bfgs, o), InputError);
}

TEST(MethodOfMultipliers, ALeastSquaresStartAtTheOptimumHasItsMultipliers) {
  // HS35 from its optimum: the least-squares estimate of step (i) is the KKT multiplier
  // mu* = 2/9 (the constraint active, the bounds not), so the first inner minimisation is
  // already at the solution; from zero multipliers the solve must first move away and back.
  const HsCase c = hs35();
  const BfgsMinimiser bfgs;
  MultiplierOptions ls;
  ls.least_squares_start = true;
  ls.max_outer = 1;
  const NlpResult one = solve_method_of_multipliers(c.problem, c.x_star, bfgs, ls);
  EXPECT_NEAR(one.inequality_multipliers[0], c.mu_star[0], 1e-6);
  EXPECT_LT((one.x - c.x_star).lpNorm<Eigen::Infinity>(), 1e-6);
  ls.max_outer = 60;
  MultiplierOptions zero;
  const NlpResult with_ls = solve_method_of_multipliers(c.problem, c.x_star, bfgs, ls);
  const NlpResult with_zero = solve_method_of_multipliers(c.problem, c.x_star, bfgs, zero);
  ASSERT_TRUE(with_ls.converged) << with_ls.message;
  ASSERT_TRUE(with_zero.converged) << with_zero.message;
  EXPECT_LT(with_ls.outer, with_zero.outer);
  std::printf("HS35 from x*: least-squares start %d outer, %d evaluations; zero %d outer, %d\n",
              with_ls.outer, with_ls.inner_evaluations, with_zero.outer,
              with_zero.inner_evaluations);
}

}  // namespace
}  // namespace simspace::nlp

namespace simspace::nlp {
namespace {

/// HS71 with its derivatives by hand, and counters of how often each function is called.
struct Hs71WithDerivatives {
  NlpProblem problem = hs71_problem();
  std::shared_ptr<int> objective_calls = std::make_shared<int>(0);
  std::shared_ptr<int> derivative_calls = std::make_shared<int>(0);

  Hs71WithDerivatives() {
    const NlpProblem plain = problem;
    problem.objective = [f = plain.objective, n = objective_calls](const VecX& x) {
      ++*n;
      return f(x);
    };
    problem.objective_gradient = [n = derivative_calls](const VecX& x) {
      ++*n;
      return v({x[3] * (2.0 * x[0] + x[1] + x[2]), x[0] * x[3], x[0] * x[3] + 1.0,
                x[0] * (x[0] + x[1] + x[2])});
    };
    problem.equality_jacobian = [](const VecX& x) {
      return Eigen::MatrixXd(2.0 * x.transpose());
    };
    problem.inequality_jacobian = [](const VecX& x) {
      Eigen::MatrixXd j(1, 4);
      j << x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2];
      return j;
    };
  }
};

TEST(ExactDerivatives, BothSolversUseThemAndReachTheOptimumWithFewerEvaluations) {
  const HsCase c = hs71();
  for (const bool slsqp : {true, false}) {
    Hs71WithDerivatives exact;
    Hs71WithDerivatives differenced;
    differenced.problem.objective_gradient = {};
    differenced.problem.equality_jacobian = {};
    differenced.problem.inequality_jacobian = {};
    auto solve = [&](const NlpProblem& p) {
      return slsqp ? solve_with_nlopt(p, c.x0, "LD_SLSQP")
                   : solve_method_of_multipliers(p, c.x0, BfgsMinimiser{});
    };
    const NlpResult with = solve(exact.problem);
    const NlpResult without = solve(differenced.problem);
    const char* name = slsqp ? "SLSQP" : "multipliers";
    EXPECT_TRUE(with.converged) << name << ": " << with.message;
    for (Eigen::Index i = 0; i < 4; ++i) EXPECT_NEAR(with.x[i], c.x_star[i], k_x_tol) << name;
    EXPECT_GT(*exact.derivative_calls, 0) << name;
    EXPECT_EQ(*differenced.derivative_calls, 0) << name;
    // No difference points: the objective is called only at the solver's own points.
    EXPECT_LT(*exact.objective_calls, *differenced.objective_calls) << name;
    std::printf("%s on HS71: %d objective calls with derivatives, %d with differences\n", name,
                *exact.objective_calls, *differenced.objective_calls);
  }
}

}  // namespace
}  // namespace simspace::nlp
