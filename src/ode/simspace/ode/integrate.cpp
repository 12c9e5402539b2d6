#include "simspace/ode/integrate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/ode/crossing.hpp"

namespace simspace::ode {
namespace {

using crossing::crossed;
using crossing::left_root;
using crossing::locate_crossing;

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
