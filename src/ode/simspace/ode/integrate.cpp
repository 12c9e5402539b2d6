#include "simspace/ode/integrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "simspace/core/error.hpp"

namespace simspace::ode {
namespace {

/// Whether a move that is `rising` or `falling` counts for direction d.
bool counts(Direction d, bool rising, bool falling) {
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
bool crossed(Direction d, double g0, double g1) {
  return counts(d, g0 < 0.0 && g1 >= 0.0, g0 > 0.0 && g1 <= 0.0);
}

/// True if g, starting on its root or just past it (a rounding of zero), moved further to the
/// after side of direction d in one step (Event::counts_leaving_root).
bool left_root(Direction d, double g0, double g1) {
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

void check(const Stepper& stepper, std::span<const Event> events, const IntegrateOptions& o) {
  if (!stepper.initialized()) {
    throw InputError("integrator",
                     fmt::format("{}: integrate() needs an initialized stepper", stepper.name()));
  }
  if (!(o.t_end >= stepper.t()) || !std::isfinite(o.t_end)) {
    throw InputError("t_end", fmt::format("expected a finite time >= the stepper's time {} s, "
                                          "got {} s",
                                          stepper.t(), o.t_end));
  }
  if (!(o.event_time_tol_s > 0.0)) {
    throw InputError("event_time_tol_s",
                     fmt::format("expected a tolerance > 0 s, got {}", o.event_time_tol_s));
  }
  if (!(o.output_interval_s >= 0.0) || !std::isfinite(o.output_interval_s)) {
    throw InputError("output_interval_s",
                     fmt::format("expected an interval >= 0 s, got {}", o.output_interval_s));
  }
  if (o.max_steps <= 0) {
    throw InputError("max_steps", fmt::format("expected > 0, got {}", o.max_steps));
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (!events[i].g) {
      throw InputError(fmt::format("events[{}].g", i),
                       fmt::format("event '{}' has no witness function", events[i].name));
    }
  }
}

}  // namespace

IntegrateResult integrate(System& sys, Stepper& stepper, std::span<const Event> events,
                          const IntegrateOptions& options) {
  check(stepper, events, options);
  const double t0 = stepper.t();
  const long evaluations0 = stepper.evaluations();
  const double interval = options.output_interval_s;
  const bool periodic = interval > 0.0 && static_cast<bool>(options.observer);

  IntegrateResult result;
  auto finish = [&](IntegrateResult::Reason reason, double t, const VecX& x, int index) {
    result.reason = reason;
    result.t = t;
    result.x = x;
    result.event_index = index;
    result.evaluations = stepper.evaluations() - evaluations0;
    if (options.observer) options.observer(t, x);
    return result;
  };

  // Periodic output at t0 + k * interval for times before t_stop that the last step covers.
  const bool anchored = std::isfinite(options.output_origin_s);
  const double origin = anchored ? options.output_origin_s : t0;
  long k_out = 0;
  if (anchored && periodic) {
    k_out = static_cast<long>(std::floor((t0 - origin) / interval));
    while (origin + k_out * interval <= t0) ++k_out;  // first grid time strictly after t0
  }
  VecX x_out(stepper.x().size());
  auto emit_before = [&](double t_stop) {
    if (!periodic) return;
    for (double t_out = origin + k_out * interval; t_out < t_stop && t_out <= stepper.t();
         t_out = origin + (++k_out) * interval) {
      if (t_out == stepper.t()) {
        options.observer(t_out, stepper.x());
      } else {
        stepper.interpolate(t_out, x_out);
        options.observer(t_out, x_out);
      }
    }
  };

  if (options.t_end == t0) return finish(IntegrateResult::Reason::reached_end, t0, stepper.x(), -1);

  std::vector<double> g_start(events.size());
  std::vector<double> g_end(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) g_start[i] = events[i].g(t0, stepper.x());
  const double time_tol = options.event_time_tol_s;

  while (result.steps < options.max_steps) {
    stepper.step(sys, options.t_end);
    ++result.steps;
    const double ta = stepper.t_previous();
    const double tb = stepper.t();

    int first = -1;
    double t_first = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < events.size(); ++i) {
      g_end[i] = events[i].g(tb, stepper.x());
      if (events[i].counts_leaving_root && result.steps == 1 &&
          left_root(events[i].dir, g_start[i], g_end[i])) {
        if (ta < t_first) {
          t_first = ta;
          first = static_cast<int>(i);
        }
        continue;
      }
      if (!crossed(events[i].dir, g_start[i], g_end[i])) continue;
      auto g_of_t = [&](double t) {
        stepper.interpolate(t, x_out);
        return events[i].g(t, x_out);
      };
      // The tolerance cannot be finer than the resolution of t itself.
      const double tol =
          std::max(time_tol, 4.0 * std::numeric_limits<double>::epsilon() * std::abs(tb));
      const double t_root = locate_crossing(g_of_t, ta, g_start[i], tb, g_end[i], tol);
      if (t_root < t_first) {
        t_first = t_root;
        first = static_cast<int>(i);
      }
    }
    if (first >= 0) {
      emit_before(t_first);
      if (t_first == tb) return finish(IntegrateResult::Reason::event, tb, stepper.x(), first);
      stepper.interpolate(t_first, x_out);
      return finish(IntegrateResult::Reason::event, t_first, x_out, first);
    }
    emit_before(options.t_end);
    if (tb >= options.t_end) {
      return finish(IntegrateResult::Reason::reached_end, tb, stepper.x(), -1);
    }
    g_start.swap(g_end);
  }
  return finish(IntegrateResult::Reason::max_steps, stepper.t(), stepper.x(), -1);
}

}  // namespace simspace::ode
