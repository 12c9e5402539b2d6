#pragma once
/// Zero crossings of event functions: which moves count in a direction, and the root of a
/// bracketed crossing. Shared by the integration loop (integrate.hpp) and the sensitivity
/// loop (sensitivity.hpp), so that both end a phase at the same instant.

#include "simspace/ode/integrate.hpp"

namespace simspace::ode::crossing {

/// Whether a move that is `rising` or `falling` counts for direction d.
inline bool counts(Direction d, bool rising, bool falling) {
  switch (d) {
    case Direction::rising:
      return rising;
    case Direction::falling:
      return falling;
    case Direction::either:
      return rising || falling;
  }
  return false;
}

/// True if g moved from g0 to g1 across zero in direction d. g0 == 0 never counts: an event
/// sitting on its root at the start of a step (typically the one that ended the previous
/// phase) does not re-trigger.
inline bool crossed(Direction d, double g0, double g1) {
  return counts(d, g0 < 0.0 && g1 >= 0.0, g0 > 0.0 && g1 <= 0.0);
}

/// True if g, starting on its root or just past it (a rounding of zero), moved further to the
/// after side of direction d in one step (Event::counts_leaving_root).
inline bool left_root(Direction d, double g0, double g1) {
  return counts(d, g0 >= 0.0 && g1 > g0, g0 <= 0.0 && g1 < g0);
}

/// Root of g in [a, b] where g(a) = ga is on the "before" side (nonzero) and g(b) = gb on the
/// "after" side (opposite sign, or zero), by the Illinois method (Dowell & Jarratt, BIT 11,
/// 1971) with a bisection safeguard. Returns a point on the after side within tol of the root.
template <typename G>
double locate_crossing(G&& g, double a, double ga, double b, double gb, double tol) {
  if (gb == 0.0) return b;
  const bool before_negative = ga < 0.0;
  int retained = 0;  // +1: b kept last time, -1: a kept last time
  double width_two_ago = b - a;
  constexpr int k_max_iterations = 200;  // far beyond the ~60 a bisection would need
  for (int it = 0; it < k_max_iterations && b - a > tol; ++it) {
    double c = b - gb * (b - a) / (gb - ga);
    if (it % 3 == 2) {
      // Regula falsi may stall with one end fixed; force progress if the bracket did not at
      // least halve over the last three iterations.
      if (b - a > 0.5 * width_two_ago) c = 0.5 * (a + b);
      width_two_ago = b - a;
    }
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    const double gc = g(c);
    if (gc == 0.0) return c;
    const bool after = (gc < 0.0) != before_negative;
    if (after) {
      b = c;
      gb = gc;
      if (retained == -1) ga *= 0.5;  // the Illinois modification
      retained = -1;
    } else {
      a = c;
      ga = gc;
      if (retained == +1) gb *= 0.5;
      retained = +1;
    }
  }
  return b;
}

}  // namespace simspace::ode::crossing
