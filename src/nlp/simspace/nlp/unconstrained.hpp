#pragma once
/// Bound-constrained minimisers for the inner step (ii) of the method of multipliers
/// (paper §3.2): BFGS, Nelder-Mead and an NLopt adapter, interchangeable and chosen by name.

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "simspace/nlp/finite_difference.hpp"
#include "simspace/nlp/nlp_problem.hpp"

namespace simspace::nlp {

/// Stopping tests shared by the minimisers. Units are those of f and x.
struct UnconstrainedOptions {
  int max_evaluations = 20000;   ///< budget of evaluations of f, >= 1
  double gradient_tol = 1e-10;   ///< BFGS: stop when max |projected grad| <= tol max(1, |f|)
  double x_tol = 1e-12;          ///< stop when a step changes every x_i by <= x_tol (1 + |x_i|)
  double f_tol = 1e-15;          ///< stop when f changes by <= f_tol (1 + |f|) (NM: spread)
  DifferenceScheme differences;  ///< BFGS and NLopt LD_ gradients
};

/// A gradient supplied by the caller: writes grad f(x) (size n) into `grad`; `f_x` = f(x) is
/// already known. The method of multipliers uses it to assemble the gradient of its augmented
/// objective from the differenced gradients of I, h and g (chain rule), whose error does not
/// grow with the penalty as the difference quotient of the whole J does.
using GradientFunction = std::function<void(const VecX& x, double f_x, VecX& grad)>;

/// A known positive semi-definite part K(x) of the Hessian of f (n x n, written into `k`),
/// called right after the gradient at the same x. The method of multipliers passes the
/// Gauss-Newton term of its penalty, 2 K_k grad h_k grad h_k^T (+ the active inequalities').
using KnownHessianFunction = std::function<void(const VecX& x, Eigen::MatrixXd& k)>;

/// Per-call settings of one minimisation, for a caller that changes them from call to call
/// (the outer loop of the method of multipliers). Minimisers without gradients (Nelder-Mead,
/// NLopt) ignore them.
struct MinimiseControl {
  GradientFunction gradient;         ///< empty: finite differences of f (`differences`)
  int evaluations_per_gradient = 0;  ///< evaluations one `gradient` call costs, for the budget
  /// BFGS: model only the Hessian minus this part (structured secant); empty: the whole.
  KnownHessianFunction known_hessian;
  /// Replaces UnconstrainedOptions::gradient_tol for this call (same relative test), > 0: an
  /// inexact inner solve (Bertsekas 1982, §2.5; Conn, Gould & Toint 1991).
  std::optional<double> gradient_tol;
};

/// What an inner minimisation returns; `converged` false says the budget ran out or the line
/// search failed (`message` says which), which is an outcome, not an error.
struct UnconstrainedResult {
  VecX x;                  ///< best point found, within bounds
  double f = 0.0;          ///< f(x)
  int evaluations = 0;     ///< evaluations of f used
  int iterations = 0;      ///< iterations of the method
  bool converged = false;  ///< a stopping test other than the budget was met
  std::string message;     ///< which test stopped the run
  /// max |projected gradient| at x (components on a bound with an outward gradient count as
  /// 0), units of f per unit of x; NaN when the method computes no gradient (Nelder-Mead,
  /// NLopt). A stop on a short step with a large value here is a stall, not a minimum.
  double projected_gradient = std::numeric_limits<double>::quiet_NaN();
};

/// A minimiser of f over the box [lower, upper]. `minimise` checks its arguments once and
/// calls the method's `do_minimise` (Drake's public non-virtual / private virtual split).
class UnconstrainedMinimiser {
 public:
  virtual ~UnconstrainedMinimiser() = default;

  /// Minimises f from x0 (projected onto the box first). lower/upper have the size of x0 and
  /// may hold +-infinity. `control` may supply a gradient and a looser gradient tolerance for
  /// this call. Throws InputError on sizes that differ, lower > upper, no f, or a control with
  /// evaluations_per_gradient < 0 or gradient_tol <= 0.
  UnconstrainedResult minimise(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                               const VecX& upper, const MinimiseControl& control = {}) const;

  /// The name this minimiser is chosen by ("bfgs", "nelder_mead", "nlopt:LN_BOBYQA", ...).
  virtual std::string name() const = 0;

  /// The stopping tests and difference scheme it was built with.
  const UnconstrainedOptions& options() const { return options_; }

 protected:
  explicit UnconstrainedMinimiser(UnconstrainedOptions options);

 private:
  virtual UnconstrainedResult do_minimise(const ScalarFunction& f, const VecX& x0,
                                          const VecX& lower, const VecX& upper) const = 0;
  /// With per-call settings; the default ignores them (methods without gradients).
  virtual UnconstrainedResult do_minimise_with(const ScalarFunction& f, const VecX& x0,
                                               const VecX& lower, const VecX& upper,
                                               const MinimiseControl& control) const;
  UnconstrainedOptions options_;
};

/// Quasi-Newton BFGS (Nocedal & Wright 2006, alg. 6.1) on finite-difference gradients
/// (`finite_difference_gradient` with `differences`) or the caller's (`MinimiseControl`). Bounds
/// are handled by *projection*: variables at a bound whose gradient points outwards are held fixed
/// for the step (their rows of the inverse Hessian are dropped), and the trial point P(x + a d) is
/// projected onto the box. The step a is found by backtracking (halving from 1) until the Armijo
/// condition f(P(x + a d)) <= f(x) + 1e-4 g^T (P(x + a d) - x) holds; the inverse Hessian is
/// updated only when the curvature s^T y > 0 (a weak Wolfe safeguard), otherwise it is reset.
/// Reports the projected gradient at the point it returns.
class BfgsMinimiser final : public UnconstrainedMinimiser {
 public:
  explicit BfgsMinimiser(UnconstrainedOptions options = {});
  std::string name() const override { return "bfgs"; }

 private:
  UnconstrainedResult do_minimise(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                  const VecX& upper) const override;
  UnconstrainedResult do_minimise_with(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                       const VecX& upper,
                                       const MinimiseControl& control) const override;
};

/// Nelder & Mead (1965) simplex search, derivative-free, with the standard coefficients
/// (reflection 1, expansion 2, contraction 1/2, shrink 1/2; Lagarias et al. 1998). Bounds are
/// handled by projecting every trial vertex onto the box. The initial simplex steps 5 % of
/// max(1, |x0_i|) along each axis (towards the interior at an upper bound). On convergence the
/// search restarts once from the best vertex, to catch a collapsed simplex.
class NelderMeadMinimiser final : public UnconstrainedMinimiser {
 public:
  explicit NelderMeadMinimiser(UnconstrainedOptions options = {});
  std::string name() const override { return "nelder_mead"; }

 private:
  UnconstrainedResult do_minimise(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                  const VecX& upper) const override;
};

/// The evaluations of f one gradient costs a minimiser: the control's count when it supplies
/// the gradient, else n (forward) or 2n (central differences).
int evaluations_per_gradient(const UnconstrainedOptions& options, const MinimiseControl& control,
                             Eigen::Index n);

/// The gradient a minimiser uses at x (f(x) = f_x): the control's, or finite differences of f
/// within the box; and, when the control knows a part of the Hessian, that part in `known`.
void minimiser_gradient(const ScalarFunction& f, const VecX& x, double f_x, const VecX& lower,
                        const VecX& upper, const UnconstrainedOptions& options,
                        const MinimiseControl& control, VecX& grad, Eigen::MatrixXd& known);

/// Builds a minimiser by name: "bfgs", "nelder_mead", "sensitivity_directed" (the level-3
/// search of paper §3.3, least sensitive variable first; sensitivity_directed.hpp),
/// "sensitivity_directed:descending" (most sensitive first), or "nlopt:<ALGORITHM>" where
/// <ALGORITHM> is an NLopt name such as LN_BOBYQA, LN_NELDERMEAD, LD_LBFGS (gradient-based
/// "LD_" algorithms get finite-difference gradients). Throws InputError with key `key` when
/// the name is unknown, or when the NLopt algorithm needs constraints or a local optimiser.
std::unique_ptr<UnconstrainedMinimiser> make_minimiser(const std::string& name,
                                                       UnconstrainedOptions options = {},
                                                       const std::string& key = "nlp.minimiser");

}  // namespace simspace::nlp
