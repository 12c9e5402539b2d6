#pragma once
/// The method of multipliers of paper §3.2, eq. 60 and steps (i)-(vi): an augmented
/// Lagrangian minimised without constraints, with Hestenes (1969) multiplier updates for the
/// equalities, the Buys (1972) / Rockafellar (1973) form for the inequalities and Powell's
/// (1969) penalty increase.

#include <functional>

#include "simspace/nlp/nlp_problem.hpp"
#include "simspace/nlp/unconstrained.hpp"

namespace simspace::nlp {

/// Settings of the outer loop. Penalties K_k (equalities) and C_k (inequalities) start at
/// `initial_penalty` and are multiplied by `penalty_growth` for every constraint whose
/// violation measure did not fall below `required_reduction` times its previous value
/// (Powell 1969 uses 1/4 and 10).
///
/// Inexact inner solves (Bertsekas 1982, §2.5; Conn, Gould & Toint 1991): the inner
/// minimiser's gradient tolerance starts at `initial_inner_tol`, is multiplied by
/// `inner_tol_reduction` after every outer iteration and drops to the final `stationarity_tol`
/// as soon as the constraints are met, so that early minimisations, whose multipliers are
/// still wrong, do not pay for precision that the next update discards.
struct MultiplierOptions {
  int max_outer = 60;           ///< outer iterations, >= 1
  double violation_tol = 5e-9;  ///< stop when max violation <= this (constraint units)
  /// Converged needs every multiplier changed by <= tol (1 + |m|) in the last update.
  double multiplier_tol = 1e-6;
  double initial_penalty = 10.0;     ///< K_k = C_k at the start, > 0
  double penalty_growth = 10.0;      ///< factor applied by the Powell update, > 1
  double required_reduction = 0.25;  ///< violation must shrink by this factor, in (0, 1)
  double max_penalty = 1e12;         ///< penalties are not raised beyond this
  /// With a gradient-based inner minimiser, converged also needs the first-order KKT residual
  /// (see solve_method_of_multipliers) <= tol max(1, |I|), units of I per unit of x: settled
  /// multipliers at a point where the inner stalled (a short step with a large gradient) are
  /// not a solution. > 0. The default sits above the difference noise of grad L measured on
  /// the simulator problems (~1e-6 flat-earth pitch table, ~1e-7 SLV-3) and far below the
  /// residual of a stall (SLV-3 at 30 kg: see docs/optimization.md).
  double stationarity_tol = 1e-5;
  /// Inner gradient tolerance of the first outer iteration (relative, as the inner's test);
  /// it falls by inner_tol_reduction per outer iteration to the inner minimiser's own
  /// gradient_tol. >= 0; 0 solves every inner problem to the final tolerance.
  double initial_inner_tol = 1e-2;
  double inner_tol_reduction = 0.1;  ///< factor on the inner tolerance per outer iteration, (0, 1]
  /// Gradient of J by the chain rule from the differenced gradient of I and Jacobians of h and
  /// g at the same points: grad J = grad I + (lambda + 2 K h)^T grad h + phi'(g)^T grad g. Its
  /// difference error is that of the constraints times the multipliers, while the difference
  /// quotient of J itself has an error that grows with the penalty, K |dh/dx_i|^2 h_i for a
  /// forward difference of step h_i. The penalty's Gauss-Newton Hessian 2 K grad h grad h^T
  /// (+ active inequalities) goes to the inner minimiser as a known part of its Hessian
  /// (MinimiseControl::known_hessian). false: the inner differences J (the original scheme).
  bool structured_derivatives = true;
  /// Step (i) when no initial multipliers are given: estimate them at x0 by least squares
  /// from the first-order conditions (least_squares_multipliers in the .cpp; one linearisation,
  /// n or 2n evaluations), so that a start near the solution (a lower level's optimum) begins
  /// with near-final multipliers instead of zero. false: zero multipliers.
  bool least_squares_start = false;
  /// The inequalities within this of their bound at x0 (scaled units) take part in it, >= 0.
  double least_squares_near = 0.1;
  /// Called after every outer iteration with its record and iterate x (progress displays,
  /// histories). May be empty.
  std::function<void(const OuterIterate&, const VecX& x)> on_outer;
};

/// The inequality term of the augmented objective, for one constraint g >= 0 with multiplier
/// mu >= 0 and penalty C > 0:
///   phi(g) = -mu g + C g^2        if g <= mu / (2C)   (constraint treated as active)
///   phi(g) = -mu^2 / (4C)         otherwise           (inactive: constant, continuous, C^1)
/// This is eq. 60 with its sign slip corrected: the print's "mu g + C g^2 if mu + 2Cg <= 0"
/// is the same with mu_paper = -mu <= 0, but its second branch "-mu^2 + 4C" must read
/// -mu^2/(4C), the value of the first branch at g = mu/(2C) (otherwise J jumps there).
double inequality_penalty(double g, double mu, double c);

/// The augmented objective J(x) of eq. 60 (corrected as in `inequality_penalty`):
/// J = I + sum_k (lambda_k h_k + K_k h_k^2) + sum_k phi(g_k; mu_k, C_k).
/// Sizes of lambda, k_penalty must be N_h and of mu, c_penalty N_g.
double augmented_objective(const NlpProblem& problem, const VecX& x, const VecX& lambda,
                           const VecX& k_penalty, const VecX& mu, const VecX& c_penalty);

/// Solves eq. 57 by the method of multipliers from x0 (projected onto the bounds), each
/// step (ii) done by `inner`. After each inner minimisation:
///   lambda_k <- lambda_k + 2 K_k h_k          (Hestenes 1969)
///   mu_k     <- max(0, mu_k - 2 C_k g_k)      (Buys 1972, Rockafellar 1973)
/// so that at convergence grad I + lambda^T grad h - mu^T grad g = 0 (KKT, mu >= 0). The
/// violation measure of a constraint is |h_k|, or |min(g_k, mu_k / (2 C_k))| for an inequality
/// (it also measures complementarity). Converged means all of: max violation <=
/// violation_tol; every multiplier changed by <= multiplier_tol (1 + |multiplier|) in the last
/// update; and, with a gradient-based inner minimiser (one that reports its projected
/// gradient), a first-order KKT residual <= stationarity_tol max(1, |I|). The residual is
/// max |grad I + A^T m| over the components not held on a bound, A the gradients of the
/// equalities and of the inequalities with mu > 0, m their least-squares multipliers: it does
/// not grow with the penalty, and an inner stop on a short step with a large gradient (a
/// stall) fails it. Inner minimisations are inexact at first (MultiplierOptions). Initial
/// multipliers may be given (step (i): from the low-level approximation), else zero; mu0 must
/// be >= 0.
/// Throws InputError for an invalid problem, x0 of the wrong size, bad options or multipliers.
NlpResult solve_method_of_multipliers(const NlpProblem& problem, const VecX& x0,
                                      const UnconstrainedMinimiser& inner,
                                      const MultiplierOptions& options = {},
                                      const VecX& lambda0 = VecX(), const VecX& mu0 = VecX());

}  // namespace simspace::nlp
