#pragma once
/// Sensitivity-directed iterative search, the higher approximation of paper §3.3 (steps i-v):
/// the inner step of the level-3 optimisation, each evaluation of f a whole simulation.
///
/// A cycle:
///  1. the sensitivities g = grad f(x) (the caller's gradient, e.g. the method of multipliers'
///     chain rule from differenced I, h and g, or forward differences of f), which order the
///     variables: ascending |g_i| (the paper's order, least sensitive first) or descending;
///  2. each free variable in turn is moved alone, the others held (§3.3 iii), by a trend
///     analysis of the simulations already made along it: the first trial is the Newton step
///     -g_i / c_i on the curvature c_i the last parabola along that variable measured (or the
///     known Hessian's diagonal, or a trial step), then the vertex of the parabola through the
///     points flown (two points and the slope, then the three best points), at most
///     `trials_per_variable` simulations, keeping the best point (§3.3 v);
///  3. a pattern move along the cycle's whole displacement (Hooke & Jeeves 1961), one
///     simulation and the vertex of its parabola, which follows a curved valley that
///     one-variable moves cross in zig-zags.
/// It stops when the projected sensitivities fall below gradient_tol max(1, |f|), when a
/// whole cycle lowers f by no more than f_tol (1 + |f|) (J saturated), or when a cycle moves
/// no variable by more than x_tol (1 + |x_i|). Bounds: a move is clipped to the box; a
/// variable on a bound whose sensitivity points outwards is not moved.

#include <string>

#include "simspace/nlp/unconstrained.hpp"

namespace simspace::nlp {

/// Settings of the search beyond UnconstrainedOptions.
struct SensitivityDirectedOptions {
  bool ascending = true;        ///< order of the variables: least sensitive first (§3.3 iii)
  int trials_per_variable = 3;  ///< simulations of one variable's move per cycle, >= 1
  bool pattern_move = true;     ///< the move along the cycle's displacement (step 3)
  /// First trial step of a variable without a curvature [units of x], > 0.
  double initial_step = 0.05;
};

class SensitivityDirectedMinimiser final : public UnconstrainedMinimiser {
 public:
  /// InputError ("nlp.sensitivity_directed.*") for options out of range.
  explicit SensitivityDirectedMinimiser(UnconstrainedOptions options = {},
                                        SensitivityDirectedOptions search = {});
  std::string name() const override {
    return search_.ascending ? "sensitivity_directed" : "sensitivity_directed:descending";
  }

 private:
  UnconstrainedResult do_minimise(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                  const VecX& upper) const override;
  UnconstrainedResult do_minimise_with(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                       const VecX& upper,
                                       const MinimiseControl& control) const override;
  SensitivityDirectedOptions search_;
};

/// The vertex of the parabola through (s0, f0), (s1, f1), (s2, f2) (distinct abscissae), and
/// its curvature f'' in `curvature`; NaN when the three points are collinear or concave.
double parabola_vertex(double s0, double f0, double s1, double f1, double s2, double f2,
                       double& curvature);

}  // namespace simspace::nlp
