#pragma once
/// Finite-difference derivatives for the NLP solvers (the trajectory objective has no
/// analytic gradient).

#include <functional>
#include <span>
#include <vector>

#include "simspace/nlp/nlp_problem.hpp"

namespace simspace::nlp {

/// Gradient of f at x by central differences, second-order accurate. The step is
/// h_i = eps^(1/3) max(1, |x_i|): for a central difference the truncation error is O(h^2)
/// and the round-off error O(eps/h), which balance at h ~ eps^(1/3) (Nocedal & Wright 2006,
/// §8.1), i.e. about 6e-6 relative, giving about 1e-10 relative accuracy. Where x_i + h or
/// x_i - h leaves [lower_i, upper_i] the one-sided three-point formula
/// (-3 f(x) + 4 f(x + h) - f(x + 2h)) / (2h) on the inner side is used, so f is never
/// evaluated outside the bounds. `f_x` is f(x) (already known by the caller). Writes into
/// `grad` (resized to n). Uses 2n evaluations of f.
void finite_difference_gradient(const ScalarFunction& f, const VecX& x, double f_x,
                                const VecX& lower, const VecX& upper, VecX& grad);

/// How a gradient is differenced.
struct DifferenceScheme {
  bool forward = false;  ///< forward differences (n evaluations) instead of central (2n)
  /// Relative step h_i / max(1, |x_i|); 0 picks eps^(1/3) (central) or eps^(1/2) (forward),
  /// right for f exact to round-off. For a function with relative noise e (a simulation with
  /// adaptive steps) the balanced steps are e^(1/3) and e^(1/2).
  double relative_step = 0.0;
  /// Absolute steps h_i, one per variable, in the units of x (chosen by a step study,
  /// step_study.hpp); when set they replace `relative_step`. Empty: the relative rule.
  std::vector<double> steps;
  /// Called with every point a gradient or Jacobian is about to evaluate (not x itself),
  /// before the first of them, so that a caller can evaluate them together (on threads) and
  /// answer the calls from a cache. May be empty.
  std::function<void(std::span<const VecX> points)> prefetch;
};

/// The step |h_i| of the relative rule (`relative_step`, or the eps default of the scheme)
/// for a variable at x_i, before the bounds choose its side; `steps`, when set, replace it.
double difference_step(double x_i, const DifferenceScheme& scheme);

/// The points x + h_i e_i (and x + 2 h_i e_i, or x - h_i e_i) at which
/// finite_difference_gradient and finite_difference_jacobian evaluate with `scheme`, in the
/// order they evaluate them.
std::vector<VecX> difference_points(const VecX& x, const VecX& lower, const VecX& upper,
                                    const DifferenceScheme& scheme);

/// As above with a chosen scheme. Forward: (f(x + h) - f(x)) / h, first-order accurate,
/// backwards where x_i + h leaves the box. Uses n (forward) or 2n (central) evaluations.
void finite_difference_gradient(const ScalarFunction& f, const VecX& x, double f_x,
                                const VecX& lower, const VecX& upper, VecX& grad,
                                const DifferenceScheme& scheme);

/// Jacobian (rows: components of c, columns: x) of c at x (c_x = c(x), already known) with a
/// chosen scheme and the bound handling
/// of `finite_difference_gradient`: the same points x + h_i e_i as the gradient with the same
/// scheme and bounds, so that an evaluation cache shared by objective and constraints pays
/// for each point once. Uses n (forward) or 2n (central) evaluations of c.
Eigen::MatrixXd finite_difference_jacobian(const VectorFunction& c, const VecX& x, const VecX& c_x,
                                           const VecX& lower, const VecX& upper,
                                           const DifferenceScheme& scheme);

}  // namespace simspace::nlp
