#pragma once
/// The integration loop: steps a Stepper to an end time or to the first event, locating event
/// crossings on the dense output, and emits periodic output. Events are witness functions
/// (Drake) or event detectors (Orekit): g(t, x) crossing zero; the caller, not the loop,
/// decides what happens next (re-initialize, change model, go on).

#include <functional>
#include <limits>
#include <span>
#include <string>

#include "simspace/math/types.hpp"
#include "simspace/ode/stepper.hpp"
#include "simspace/ode/system.hpp"

namespace simspace::ode {

/// Which zero crossings of an event function count.
enum class Direction {
  rising,   ///< g goes from < 0 to >= 0
  falling,  ///< g goes from > 0 to <= 0
  either,   ///< both
};

/// A phase-ending condition (paper §2.6): the event occurs where g(t s, x) crosses zero in
/// direction dir. g must be continuous in t along the trajectory.
struct Event {
  std::string name;                                  ///< for reports
  std::function<double(double t, const VecX& x)> g;  ///< witness function, any unit
  Direction dir = Direction::either;                 ///< crossings that count
  /// A call that starts on the root (or just past it, a rounding of zero) and whose first step
  /// moves further to the after side counts, at the call's start (a vehicle standing on the
  /// ground that sinks). Off by default: an event sitting on
  /// its root when a phase starts (the one that ended the previous phase) must not re-trigger.
  bool counts_leaving_root = false;
};

/// Settings of one integrate() call.
struct IntegrateOptions {
  double t_end = 0.0;              ///< end time, s (> the stepper's current time)
  double event_time_tol_s = 1e-9;  ///< width of the final bracket of an event time, s (> 0)
  /// Period of the observer's calls, s: at t0 + k * interval, k = 0, 1, ... (t0 the stepper's
  /// time at the call), from dense output, strictly before the final time. 0: no periodic output.
  double output_interval_s = 0.0;
  /// Origin of the output grid, s. NaN (default): the grid is t0 + k * interval, k >= 0.
  /// A finite origin gives the grid origin + k * interval at the times strictly after t0, so
  /// that successive calls (phase after phase) share one grid of mission time.
  double output_origin_s = std::numeric_limits<double>::quiet_NaN();
  /// Called with (t s, x) at the periodic times and once at the final time (t_end or the
  /// event). May be empty.
  std::function<void(double t, const VecX& x)> observer{};
  long max_steps = 10'000'000;  ///< steps after which integrate() gives up (> 0)
};

/// How and where an integrate() call ended.
struct IntegrateResult {
  /// Why it stopped: t_end reached, an event, or max_steps taken (t, x: the last step's end).
  enum class Reason { reached_end, event, max_steps } reason = Reason::reached_end;
  double t = 0.0;        ///< final time, s (t_end, or the event time)
  VecX x;                ///< state at t (at an event: from the dense output)
  int event_index = -1;  ///< index into the events span if reason == event, else -1
  long steps = 0;        ///< steps taken by this call
  long evaluations = 0;  ///< right-hand-side evaluations made by this call
};

/// Steps `stepper` (already initialized on `sys`) until options.t_end or the first event in
/// `events` whose g changes sign in its direction within a step. The crossing is located on
/// the dense output by the Illinois variant of regula falsi to a bracket of event_time_tol_s;
/// the time returned is the bracket end on the far side of the crossing (so the condition
/// holds there, and restarting from it does not re-trigger). Of several events in one step the
/// earliest wins (the lowest index on a tie). A g exactly zero at the start of a step does not
/// trigger. After an event the stepper is left at the end of the step that contained it; the
/// caller re-initializes it at the event to go on. Bad options throw simspace::InputError; a
/// NaN in the state throws simspace::NumericalError naming the time.
IntegrateResult integrate(System& sys, Stepper& stepper, std::span<const Event> events,
                          const IntegrateOptions& options);

}  // namespace simspace::ode
