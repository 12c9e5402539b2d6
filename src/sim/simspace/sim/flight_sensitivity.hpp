#pragma once
/// Sensitivities of a whole flight with respect to its design parameters from one run: the
/// phases flown as PhaseRunner flies them, with the tangents of ode/sensitivity.hpp carried
/// through every phase, every event and every phase switch.
///
/// What moves with a parameter p_j, and how its derivative is taken:
/// - the state along the phase: the discrete tangent of the rk4 steps (exact given the
///   right-hand side's tangent), f_x dx through the blocks (flow/tangent.hpp), and df/dp_j by
///   central differences of the right-hand side of two missions flown with p_j moved by
///   +/- step (ParameterModels), evaluated at the nominal point and discrete state;
/// - the end of a phase: an event's time by the implicit function theorem (its g's partials
///   in t and x by central differences of g, in p_j from the two missions and in the moving
///   instants by a directional difference), a scheduled instant (a time end, a solid's
///   burnout) from the two missions and the instants it is counted from;
/// - a phase switch: the start time takes the end's tangent, a motor ignited there too, and
///   the start attitude its directional difference along the end's tangent (plus the two
///   missions' difference at the nominal end), as MotionModel::phase_start_attitude gives it.
/// The derivatives are those of the discrete flight (rk4 steps, events on the dense output),
/// which is what central differences of whole runs converge to. Missions with explicit
/// guidance or in-phase events, and phases not integrated by rk4, are refused (InputError):
/// their derivatives are not carried yet.

#include <cstddef>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "simspace/ode/sensitivity.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"

namespace simspace::sim {

/// One design parameter: the mission flown with it moved by +step and by -step, everything
/// else equal.
struct ParameterModels {
  const FlightModel* plus = nullptr;
  const FlightModel* minus = nullptr;
  double step = 0.0;  ///< > 0, in the parameter's SI unit
  /// The only phase whose configuration it changes (a key below phases[k]); npos: every
  /// phase (vehicle, environment and initial-state keys).
  std::size_t only_phase = std::numeric_limits<std::size_t>::max();
};

/// A phase's end with its total tangents (time and state with respect to the parameters).
struct PhaseEndTangent {
  std::size_t phase = 0;
  std::string name;          ///< the phase's name
  std::string ended_by;      ///< the event or instant that ended it, e.g. "end.altitude"
  ode::TangentPoint end;
};

/// Trajectory columns (sim::column_index: orbital elements, altitude, speed, mass, q...) at
/// one instant of a sensitivity run with their derivatives: the chain rule through the
/// instant's tangents (a directional central difference of the sample along each direction,
/// the instants moved with it) plus each parameter's own effect (its two missions' samples at
/// the nominal point). A column undefined there (NaN) has a zero derivative.
struct ColumnTangents {
  double t_s = 0.0;
  RowVecX dt;  ///< d(t_s)/dp: zero at a grid time, an event's at an event
  std::size_t phase = 0;
  std::vector<double> values;  ///< one per requested column [SI]
  MatX d;                      ///< d(values)/dp: columns x m
};

/// What a sensitivity run reports besides the states.
struct SensitivityRunOptions {
  std::vector<std::size_t> columns;  ///< columns whose derivatives are wanted at phase ends
  /// Columns at the samples (grid_samples); empty: `columns`.
  std::vector<std::size_t> sample_columns;
  /// Also at the run's rows (SensitivityRunResult::samples): the start, every time of the
  /// output grid (simulation.output_interval) and every event: the samples of a path
  /// constraint, whose largest value's derivative is that sample's.
  bool grid_samples = false;
};

struct SensitivityRunResult {
  StopReason reason = StopReason::completed;
  std::string message;
  std::vector<PhaseEndTangent> phase_ends;  ///< one per phase flown
  std::vector<ColumnTangents> phase_end_columns;  ///< one per phase end, if columns asked
  /// At the run's last instant (its last phase's end, or where it stopped: a ground impact),
  /// if columns asked.
  ColumnTangents final_columns;
  /// At the run's rows, in time order, if asked: the start, the grid times, every event (an
  /// event that ends a phase also in phase_end_columns).
  std::vector<ColumnTangents> samples;
  ode::TangentPoint final;                  ///< the last phase's end
  long steps = 0;                           ///< rk4 steps
  long tangent_evaluations = 0;             ///< of the right-hand side with its tangents
};

/// InputError (key phases[k]....) when a phase of `model` is one a sensitivity run does not
/// carry derivatives through (above).
void check_sensitivity_support(const FlightModel& model);

/// Flies `model` with the tangents of the m = parameters.size() parameters, and the columns'
/// derivatives `options` asks for. InputError for a mission this does not carry derivatives
/// through (above) or a parameter without its two missions.
SensitivityRunResult fly_sensitivities(const FlightModel& model,
                                       std::span<const ParameterModels> parameters,
                                       const SensitivityRunOptions& options = {});

}  // namespace simspace::sim
