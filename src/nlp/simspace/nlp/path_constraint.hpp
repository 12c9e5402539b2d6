#pragma once
/// The transformation functional of paper eq. 59: a sampled state-variable inequality
/// constraint xi(t) >= 0 turned into one scalar T_s, negative when violated.

#include <span>

namespace simspace::nlp {

/// Constants of eq. 59. A (1/s) scales the integral, B (per unit of xi) sets how sharply
/// samples near or below zero are weighted, and xi is clamped to [c_min, c_max] inside the
/// exponential so it can neither overflow nor underflow.
struct PathConstraintConstants {
  double a_per_s = 1.0;  ///< A > 0
  double b = 1.0;        ///< B > 0, 1 / (units of xi)
  double c_max = 10.0;   ///< C_max > 0, units of xi
  double c_min = -10.0;  ///< C_min < 0, units of xi
};

/// Eq. 59 as it must read (the print garbles "B max[...]" into "B_max[...]"):
///   T_s = min_t xi(t) * integral_{t0}^{tf} A exp(-B max(min(xi(t), C_max), C_min)) dt.
/// The integral is positive, so sign(T_s) = sign(min_t xi): negative iff the constraint is
/// violated somewhere, and its magnitude grows with the time spent near or beyond the limit.
/// T_s has the units of xi times (A s). The integral is by the trapezoidal rule over the
/// samples, and min_t xi is `sampled_minimum` (the smallest sample refined by a parabola
/// through it and its neighbours: the bare smallest sample jumps from one sample to the next
/// as the trajectory changes, a kink that stalls gradient-based inner minimisers). t_s must be strictly increasing, same size
/// as xi, at least 2 samples. Throws InputError (key "path_constraint.*") otherwise.
double path_constraint_functional(std::span<const double> t_s, std::span<const double> xi,
                                  const PathConstraintConstants& constants = {});

/// The minimum of a sampled function near its smallest sample k: the vertex of the parabola
/// through samples k-1, k, k+1 when that vertex lies between t_{k-1} and t_{k+1} and the
/// parabola opens upwards, else xi_k. Never above xi_k. t_s strictly increasing.
double sampled_minimum(std::span<const double> t_s, std::span<const double> xi, std::size_t k);

}  // namespace simspace::nlp
