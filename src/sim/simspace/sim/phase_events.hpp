#pragma once
/// The events of one phase (paper §2.6): its end conditions and every burnout of a burning
/// motor, as witness functions g(t, x) that the integrator locates on its dense output
/// (ode::Event: altitude, Mach, speed, flight-path angle, apogee, any scalar flight variable,
/// a liquid tank running dry, ground impact) or as instants known in advance (a time end, a
/// solid motor's end of burn), at which the integration is stopped exactly.

#include <string>
#include <vector>

#include "simspace/ode/integrate.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"

namespace simspace::sim {

/// What an event means to the run: the EventRecord it becomes, less its time and sample.
struct EventTag {
  EventKind kind = EventKind::end_condition;
  bool ends_phase = false;  ///< an end condition of the phase (a burnout may be one)
  std::string name;         ///< as reported, e.g. "end.altitude", "burnout(stage1_motor)"
  int motor = -1;           ///< the motor that burns out, if any
  int event = -1;           ///< the in-phase event (PhaseConfig::events index), if any
};

/// A known-in-advance instant: the integration stops exactly there.
struct ScheduledEvent {
  double t_s;
  EventTag tag;
};

/// The witness functions and scheduled instants of a phase, given what is burning now.
struct PhaseEvents {
  std::vector<ode::Event> events;
  std::vector<EventTag> tags;  ///< one per event
  std::vector<ScheduledEvent> scheduled;
};

/// The events of `phase` with the discrete state `ds` (what burns now). The witnesses of
/// flight variables evaluate `system`, which must outlive them. InputError (key
/// phases.<name>.end...) for a burnout end on a motor that is not burning or an end variable
/// that is not a scalar.
PhaseEvents make_phase_events(FlightSystem& system, const PhaseConfig& phase,
                              const DiscreteState& ds);

/// Adds the conditions of `phase`'s in-phase events not yet fired (`fired[k]` != 0 for event
/// k) to `out`, tagged EventKind::phase_event with their index.
void add_in_phase_events(FlightSystem& system, const PhaseConfig& phase, const DiscreteState& ds,
                         const std::vector<char>& fired, PhaseEvents& out);

/// "phases.<name>.<what>", the key of an error about a phase.
std::string phase_key(const PhaseConfig& phase, const char* what);

}  // namespace simspace::sim
