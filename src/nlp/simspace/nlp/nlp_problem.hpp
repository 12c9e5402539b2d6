#pragma once
/// The non-linear programme of paper §3.2, eq. 57: minimise I(x) subject to h(x) = 0 and
/// g(x) >= 0, with simple bounds lower <= x <= upper.

#include <functional>
#include <string>
#include <vector>

#include "simspace/math/types.hpp"

namespace simspace::nlp {

/// A scalar function of the decision vector (the objective I(x), or an augmented J(x)).
using ScalarFunction = std::function<double(const VecX&)>;
/// A vector function of the decision vector (the constraints h(x) or g(x)).
using VectorFunction = std::function<VecX(const VecX&)>;
/// The gradient of a scalar function at x (n components).
using ObjectiveGradient = std::function<VecX(const VecX&)>;
/// The Jacobian of a vector function at x (rows: its components, columns: x).
using JacobianFunction = std::function<Eigen::MatrixXd(const VecX&)>;

/// Eq. 57. The decision vector x (eq. 58: control parameters a_k, design variables d_k) has
/// n components, in whatever units the caller chose; the solvers work better when they are
/// scaled to order one. Bounds may be +-infinity. An empty `equalities` or `inequalities`
/// function means there are none of that kind.
struct NlpProblem {
  int n = 0;                    ///< number of decision variables, >= 1
  ScalarFunction objective;     ///< I(x), required
  VectorFunction equalities;    ///< h(x), each component driven to 0; may be empty
  VectorFunction inequalities;  ///< g(x), each component kept >= 0; may be empty
  VecX lower;                   ///< lower bounds, size n (or empty: all -infinity)
  VecX upper;                   ///< upper bounds, size n (or empty: all +infinity)
  /// Derivatives, when the caller has them (a flight's sensitivities): the solvers then ask
  /// for these instead of differencing the functions. Each may be empty (differences for
  /// that function); a Jacobian is asked for only with its function.
  ObjectiveGradient objective_gradient;
  JacobianFunction equality_jacobian;
  JacobianFunction inequality_jacobian;
};

/// One outer iteration of the method of multipliers, after its multiplier update.
struct OuterIterate {
  double objective = 0.0;              ///< I(x) at the end of the inner minimisation
  double max_violation = 0.0;          ///< max(|h_k|, max(0, -g_k)), units of the constraints
  double max_multiplier_change = 0.0;  ///< largest |change| of any lambda_k or mu_k
  double max_penalty = 0.0;            ///< largest K_k or C_k after the Powell update
  int inner_evaluations = 0;           ///< evaluations of J(x) used by this inner minimisation
  std::string inner_message;           ///< why the inner minimisation stopped
};

/// What a constrained solve returns. `converged` false is a numerical outcome, not an error:
/// `message` says why the run stopped.
struct NlpResult {
  VecX x;                             ///< the last iterate (within bounds)
  double objective = 0.0;             ///< I(x)
  double max_violation = 0.0;         ///< max(|h_k|, max(0, -g_k)) at x
  VecX equality_multipliers;          ///< lambda (stationarity of I + lambda^T h), size N_h
  VecX inequality_multipliers;        ///< mu >= 0 (stationarity of I - mu^T g), size N_g
  int outer = 0;                      ///< outer (multiplier) iterations done
  int inner_evaluations = 0;          ///< total evaluations of J (or of I for NLopt direct)
  bool converged = false;             ///< the stopping test of the solver was met
  std::string message;                ///< why the run stopped
  std::vector<OuterIterate> history;  ///< one entry per outer iteration
};

/// Checks a problem: n >= 1, an objective, bounds of size n (or empty) with lower <= upper.
/// Throws InputError naming the key ("nlp.n", "nlp.objective", "nlp.lower", ...).
void validate(const NlpProblem& problem);

/// The problem's lower bounds, or a vector of -infinity when none were given.
VecX lower_bounds(const NlpProblem& problem);
/// The problem's upper bounds, or a vector of +infinity when none were given.
VecX upper_bounds(const NlpProblem& problem);

/// h(x), or an empty vector when the problem has no equalities.
VecX evaluate_equalities(const NlpProblem& problem, const VecX& x);
/// g(x), or an empty vector when the problem has no inequalities.
VecX evaluate_inequalities(const NlpProblem& problem, const VecX& x);

/// max(|h_k|, max(0, -g_k)) over all constraints; 0 when there are none.
double max_violation(const VecX& h, const VecX& g);

/// Projects x component-wise onto [lower, upper].
VecX project_to_bounds(const VecX& x, const VecX& lower, const VecX& upper);

}  // namespace simspace::nlp
