#pragma once
/// Flying one phase (paper §2.6): its transitions (jettison, cut off, ignite), its integrator,
/// its events; the trajectory rows it gives and the typed records of the events that happened
/// in it (summary.json's `events` and `burnouts` are written from these, by kind).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simspace/ode/stepper.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/guidance_cycle.hpp"
#include "simspace/sim/phase_events.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/velocity_losses.hpp"

namespace simspace::sim {

/// What flying one phase gave.
struct PhaseOutcome {
  std::vector<EventRecord> events;  ///< in the order they happened
  /// Set when the run stops in this phase (completed on the last phase's end, ground impact,
  /// maximum time, numerical failure); empty when the next phase follows.
  std::optional<StopReason> stop;
  std::string message;  ///< why it stopped
  long rhs_evaluations = 0;
  long steps = 0;
  Mat3 start_attitude = Mat3::Identity();  ///< the attitude the phase started from
  VelocityLosses losses;  ///< over the phase's rows (zero for runs of grid columns only)
};

/// Flies the phases of one run, one at a time, on one FlightSystem and discrete state.
class PhaseRunner {
 public:
  /// `system`, `ds` and `trajectory` (which receives the rows) must outlive the runner.
  PhaseRunner(FlightSystem& system, DiscreteState& ds, Trajectory& trajectory,
              const RunOptions& options);

  /// Flies phase `p` from (t, x), which it advances to the phase's end. InputError for a
  /// configuration error found at phase start; numerical failures are a StopReason::numerical
  /// outcome with the time in the message.
  /// `start_attitude`, when given, is the attitude the phase starts from (a resumed run's);
  /// otherwise the motion model derives it from x and the last evaluation.
  PhaseOutcome fly(std::size_t p, double& t, VecX& x, const Mat3* start_attitude = nullptr);

 private:
  /// One integrate call, from (t, x) to the next event or scheduled instant. Returns false
  /// when the phase is over (it ended or the run stopped).
  bool integrate_to_next_event(const PhaseConfig& phase, ode::Stepper& stepper, double& t,
                               VecX& x, PhaseOutcome& out);
  /// Applies the events that happened at t (burnouts first) and records them.
  bool handle_events(const PhaseConfig& phase, std::vector<EventTag> happened, double t,
                     const VecX& x, PhaseOutcome& out);
  /// Stops the run at the phase's step limit (SimulationConfig::max_steps_per_phase).
  void stop_at_step_limit(PhaseOutcome& out, const PhaseConfig& phase, double t, const VecX& x);
  void stop(PhaseOutcome& out, StopReason reason, std::string message, double t, const VecX& x,
            const PhaseConfig& phase, EventKind kind, const char* name);
  /// Records a row at (t, x); `grid`: a row of the output grid (RunOptions::grid_columns).
  void record(double t, const VecX& x, bool grid = false);
  /// ", before its end (phases[i].end)" for a phase with end conditions, else "".
  std::string before_its_end(const PhaseConfig& phase) const;
  void record_event(PhaseOutcome& out, const PhaseConfig& phase, const EventTag& tag, double t,
                    const VecX& x);
  /// Liquid motors ignited on an empty tank burn out at once.
  void shut_down_empty_tanks(const VecX& x);
  /// The explicit guidance's next cycle and, for a phase ending on it, its cut-off.
  void add_guidance_instants(const PhaseConfig& phase, PhaseEvents& ev) const;
  /// Shuts down every motor burning (the explicit guidance's cut-off).
  void shut_down_burning();
  /// Applies in-phase event `k`'s actions at t; a jettison builds the phase's blocks again
  /// (the attached configuration is part of them).
  void fire_in_phase_event(const PhaseConfig& phase, std::size_t k, double t);
  /// Fires at the phase start the in-phase events whose condition already holds there: a
  /// rising (falling) crossing already above (below) its value, a time already past.
  void fire_events_already_met(const PhaseConfig& phase, double t, const VecX& x,
                               PhaseOutcome& out);

  FlightSystem& system_;
  const FlightModel& model_;
  DiscreteState& ds_;
  Trajectory& trajectory_;
  const RunOptions& options_;
  std::size_t phase_index_ = 0;
  bool last_phase_ = false;
  std::optional<GuidanceCycle> guidance_;  ///< the current phase's explicit guidance, if any
  std::unique_ptr<PhaseComputation> computation_;  ///< the current phase's blocks
  std::vector<char> fired_;  ///< per in-phase event of the current phase: fired already
  std::optional<LossIntegrator> losses_;  ///< the current phase's, for runs of whole rows
};

/// Applies a phase's transitions (paper §2.6: jettison, cut off, ignite) at time t.
/// InputError (phases.<name>.ignite) for a motor of a stage already jettisoned.
void apply_transitions(const vehicle::Vehicle& vehicle, const PhaseConfig& phase, double t_s,
                       DiscreteState& ds);

}  // namespace simspace::sim
