#pragma once
/// Running a mission: phase after phase, each integrated with its own method until one of its
/// end conditions occurs (located, not stepped over), transitions applied between them.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simspace/analysis/orbital_elements.hpp"
#include "simspace/flow/discrete_state.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/sim/velocity_losses.hpp"

namespace simspace::sim {

/// Why a run stopped.
enum class StopReason {
  completed,        ///< the last phase ended on one of its end conditions
  ground_impact,    ///< altitude fell through zero
  max_time,         ///< simulation.max_time_s reached
  end_unreachable,  ///< a phase's only ends can no longer occur (a mission time already past)
  numerical,        ///< a NaN or an integrator failure; see RunResult::message
};

/// What a run achieved, as the exit status of `simspace run` and summary.json's `status` say
/// it (docs/outputs.md, "Outcomes").
enum class RunStatus {
  completed,   ///< the mission's last phase ended on one of its end conditions; a last phase
               ///< without end conditions ends at ground impact or at simulation.max_time
  incomplete,  ///< flown, but stopped before its last phase ended: ground impact, max_time, or
               ///< an end that can no longer occur, in the phase RunResult::stop_phase
  failed,      ///< a numerical failure (a non-finite value, the step limit, a model's range)
};

/// What kind of instant an event is.
enum class EventKind {
  end_condition,  ///< a phase's end condition other than a burnout (time, altitude, Mach...)
  burnout,        ///< a motor burnt out (a solid's curve ended or a tank ran dry)
  ground_impact,  ///< the altitude fell through zero
  max_time,       ///< simulation.max_time_s reached
  step_limit,     ///< the integrator's step limit reached
  end_unreachable,  ///< a phase started after every end time it has
  guidance_cutoff,  ///< explicit guidance cut the engines off: its target reached (ends the phase)
  guidance_cycle,   ///< an explicit guidance cycle (internal: not recorded)
  phase_event,      ///< an in-phase event (PhaseConfig::events) fired: its actions applied
};

/// The text of an event kind ("end_condition", "burnout", ...), as summary.json writes it.
std::string to_string(EventKind kind);

/// One event instant: a burnout, a phase end or a stop.
struct EventRecord {
  std::string phase;  ///< phase in which it happened
  std::string name;   ///< as reported, e.g. "end.altitude", "burnout(stage1_motor)"
  EventKind kind = EventKind::end_condition;
  bool ends_phase = false;  ///< the event ended its phase (an end condition that fired)
  int motor = -1;           ///< for a burnout, the motor's index in the vehicle
  double t_s = 0.0;
  std::vector<double> sample;  ///< the trajectory columns at that instant [SI]
  int event = -1;  ///< for an in-phase event, its index in the phase's events
  VecX state;      ///< for an in-phase event, the integrator state there (a separation's)
};

/// Where a run stood at the start of one of its phases, before the phase's transitions: what
/// resume_mission needs to fly on from there.
struct PhaseCheckpoint {
  std::size_t phase = 0;
  double t_s = 0.0;
  VecX x;
  DiscreteState discrete;
  Mat3 start_attitude = Mat3::Identity();  ///< the attitude the phase started from
  std::size_t rows = 0;                    ///< trajectory rows recorded before the phase
  std::size_t events = 0;                  ///< events recorded before the phase
  long rhs_evaluations = 0;                ///< before the phase
  long steps = 0;                          ///< before the phase
};

/// The outcome of a run.
struct RunResult {
  StopReason reason = StopReason::completed;
  RunStatus status = RunStatus::completed;
  std::size_t stop_phase = 0;       ///< the phase the run ended in
  std::string message;              ///< human-readable reason
  Trajectory trajectory;            ///< output rows at the interval and at every event
  std::vector<EventRecord> events;  ///< phase ends, then the stop
  VecX final_state;
  std::vector<double> propellant_left_kg;  ///< per stage tank at the end
  double final_time_s = 0.0;
  long rhs_evaluations = 0;
  long steps = 0;
  double wall_time_s = 0.0;
  /// One per phase started, when RunOptions::keep_checkpoints.
  std::vector<PhaseCheckpoint> checkpoints;
  /// One per phase flown: its velocity losses (sim/velocity_losses.hpp; zeros for a run that
  /// records grid columns only).
  std::vector<VelocityLosses> velocity_losses;
  /// Values of the whole run that its caller computed from it after the flight (an
  /// optimiser's range-safety margins, `range_safety.<zone>.margin`), by name [SI]; a run
  /// computes none itself.
  std::map<std::string, double> derived_values;
};

/// Options of a run that do not change its result.
struct RunOptions {
  /// Called at every output instant with the mission time, the phase index and the current
  /// output row (for progress displays). May be empty.
  std::function<void(double t_s, std::size_t phase, const std::vector<double>& row)> progress;
  /// When set, the rows of the output grid hold only `t` and these columns (indices into
  /// trajectory_columns(), see sample_columns), NaN elsewhere; the rows of phase starts and
  /// events stay whole. For runs read only at their events and on a few columns (an
  /// optimiser's); a trajectory to be written needs whole rows.
  std::optional<std::vector<std::size_t>> grid_columns;
  /// Keep a PhaseCheckpoint at every phase start (RunResult::checkpoints), so that runs which
  /// differ from this one only from some phase on can resume it there (resume_mission).
  bool keep_checkpoints = false;
};

/// Runs `model`'s mission from its initial state. Throws InputError for configuration errors
/// found at phase start (an unknown motor, a burnout end on a motor that is not burning);
/// numerical failures end the run with StopReason::numerical and the time in the message.
RunResult run_mission(const FlightModel& model, const RunOptions& options = {});

/// Flies `model`'s mission on from the start of phase `phase` as `base` reached it (base must
/// have kept its checkpoints), with base's rows and events before that phase: the same result,
/// bit for bit, as run_mission(model) when `model` flies exactly as base's model did before
/// `phase` (it differs only in that phase's and later phases' configurations). InputError
/// when base has no checkpoint of `phase`.
RunResult resume_mission(const FlightModel& model, const RunResult& base, std::size_t phase,
                         const RunOptions& options = {});

/// The text of a stop reason ("completed", "ground_impact", ...).
std::string to_string(StopReason reason);

/// The text of a run status ("completed", "incomplete", "failed").
std::string to_string(RunStatus status);

/// Phases, their buckets and each phase's block order, variables needing initial values and
/// loops, as `simspace plan` prints them.
std::string describe_plan(const FlightModel& model);

}  // namespace simspace::sim
