#pragma once
/// NLopt (Johnson, "The NLopt nonlinear-optimization package") behind the simspace
/// interfaces: as an inner bound-constrained minimiser, and as a direct solver of eq. 57
/// with its own constraint handling (e.g. LD_SLSQP, LN_COBYLA) for cross-checks.

#include <functional>
#include <string>

#include "simspace/nlp/finite_difference.hpp"
#include "simspace/nlp/nlp_problem.hpp"
#include "simspace/nlp/unconstrained.hpp"

namespace simspace::nlp {

/// An NLopt local algorithm used as a bound-constrained minimiser. `algorithm` is NLopt's
/// name (LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, LD_LBFGS, ...). Gradient-based (LD_) algorithms
/// receive central finite-difference gradients. Stops on NLopt's xtol_rel = x_tol,
/// ftol_rel = f_tol and maxeval = max_evaluations. Throws InputError (key `key`) if the name
/// is unknown or is not a local algorithm usable without constraints (AUGLAG, MLSL, G*).
class NloptMinimiser final : public UnconstrainedMinimiser {
 public:
  NloptMinimiser(const std::string& algorithm, UnconstrainedOptions options = {},
                 const std::string& key = "nlp.minimiser");
  std::string name() const override { return "nlopt:" + algorithm_; }

 private:
  UnconstrainedResult do_minimise(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                  const VecX& upper) const override;
  std::string algorithm_;
};

/// Throws InputError (key `key`) unless `algorithm` is one of NLopt's algorithm names
/// (LD_SLSQP, LN_COBYLA, ...): for checking a name when it is read, before any solve.
void check_nlopt_algorithm(const std::string& algorithm, const std::string& key);

/// Solves eq. 57 with one NLopt algorithm that handles constraints itself (LD_SLSQP,
/// LN_COBYLA, LD_MMA for inequalities only). h(x) = 0 is passed as equality constraints and
/// g(x) >= 0 as -g(x) <= 0, each with tolerance `constraint_tol`; gradients and Jacobians
/// by finite differences with `differences` (central by default), all at the same points, so
/// that a problem whose objective and constraints share an evaluation cache pays one
/// evaluation per point. `on_gradient` (if set) is called with x after each gradient
/// evaluation of the objective: once per major iterate of SLSQP-like methods. The returned
/// multipliers are empty (NLopt does not report them); `outer` is 1 and `inner_evaluations`
/// counts objective evaluations. Throws InputError for an invalid problem or an unknown
/// algorithm name (key "nlp.algorithm"). An exception thrown by the objective or a constraint
/// stops the solve and reaches the caller unchanged (also from NloptMinimiser).
NlpResult solve_with_nlopt(const NlpProblem& problem, const VecX& x0, const std::string& algorithm,
                           double x_tol = 1e-12, double constraint_tol = 1e-10,
                           int max_evaluations = 20000, const DifferenceScheme& differences = {},
                           const std::function<void(const VecX&)>& on_gradient = {});

}  // namespace simspace::nlp
