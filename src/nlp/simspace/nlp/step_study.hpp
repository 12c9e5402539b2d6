#pragma once
/// Choosing the finite-difference step of each variable from the function itself (a short step
/// study), instead of one fixed relative step for every problem. A forward difference
/// D(h) = (F(x + h e_i) - F(x)) / h has a truncation error ~ |F''| h / 2 that grows with h and
/// a noise error ~ 2 e_F / h (e_F: the noise of F, round-off or a simulation's step control)
/// that grows as h shrinks; the best h balances them, at sqrt(e_F / |F''|) (Gill, Murray,
/// Saunders & Wright 1983, "Computing forward-difference intervals for numerical
/// optimization", SIAM J. Sci. Stat. Comput. 4(2)). Neither e_F nor F'' is known for a
/// flight, so the study measures: it differences F at a decade of trial steps and takes, per
/// variable, the step at which successive estimates agree best. In the truncation regime
/// D(h_k) - D(h_k / 10) ~ 0.45 F'' h_k, in the noise regime it grows as 1 / h, so the least
/// disagreement brackets the balanced step.

#include <functional>
#include <span>
#include <vector>

#include "simspace/nlp/nlp_problem.hpp"

namespace simspace::nlp {

/// How the study probes.
struct StepStudyOptions {
  /// Trial steps in the units of x, largest first, each a tenth of the one before (the
  /// solvers' x is scaled to order one, so 1e-2 .. 1e-8 spans the useful range from a
  /// simulation with adaptive steps (noise ~1e-8) to one exact to round-off).
  std::vector<double> trial_steps = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8};
  /// Derivatives smaller than this (in the units of F per unit of x, both order one when
  /// scaled) are judged on their absolute disagreement: a component that does not depend on
  /// x_i has only noise to compare, which must not decide the step of the others.
  double derivative_floor = 1e-3;
  /// Called once with every trial point before any is evaluated (see DifferenceScheme).
  std::function<void(std::span<const VecX> points)> prefetch;
};

/// What the study found, per variable.
struct StepStudyResult {
  std::vector<double> steps;           ///< chosen step h_i > 0 (the differences pick the side)
  std::vector<double> disagreement;    ///< max over components of |D(h_k) - D(h_k+1)| / size
  int evaluations = 0;                 ///< evaluations of F, F(x) not counted
};

/// Studies the forward-difference step of each variable of F at x (F(x) = f_x already known;
/// F is every function the solver differences, e.g. the objective and the constraints
/// stacked). A trial step that would leave [lower, upper] probes backwards. Uses
/// n * trial_steps.size() evaluations of F.
StepStudyResult study_difference_steps(const VectorFunction& f, const VecX& x, const VecX& f_x,
                                       const VecX& lower, const VecX& upper,
                                       const StepStudyOptions& options = {});

}  // namespace simspace::nlp
