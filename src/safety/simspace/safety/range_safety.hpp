#pragma once
/// The range-safety pass over a finished run (docs/range-safety.md): the IIP of every
/// trajectory row, in vacuum and with drag when asked, and the ballistic flights of the
/// jettisoned parts. A pass after the run, so that the simulator and the optimiser's runs do
/// not pay for it.

#include <optional>
#include <vector>

#include "simspace/safety/casualty.hpp"
#include "simspace/safety/impacts.hpp"
#include "simspace/safety/range_safety_config.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/sim/run.hpp"

namespace simspace::safety {

/// What the pass computed.
struct RangeSafetyResult {
  std::vector<IipSample> iip_vacuum;  ///< one per trajectory row (empty when not asked)
  std::vector<IipSample> iip_drag;    ///< one per trajectory row (empty when not asked)
  std::vector<PartImpact> impacts;    ///< one per jettisoned part, in separation order
  ZoneReport zones;                   ///< the zones' margins and violations (none: empty)
  Zones zones_checked;                ///< the zones themselves, for the maps
  std::optional<CasualtyReport> casualties;  ///< with a population grid
};

/// The zones of `config` checked against the vacuum IIP trace (the drag trace where the
/// vacuum one was not asked for) and the parts' impacts.
ZoneReport check_run_zones(const RangeSafetyConfig& config, const RangeSafetyResult& result);

/// The casualty expectation of the parts' impacts and of a failure along the IIP trace
/// (needs config.population).
CasualtyReport run_casualties(const RangeSafetyConfig& config, const RangeSafetyResult& result);

/// The environment of `mission` as a ballistic flight needs it (borrows its models).
BallisticEnvironment ballistic_environment(const sim::EnvironmentConfig& env);

/// The ECI state of trajectory row `row` (SI): eci position, and the inertial velocity from
/// the row's NED earth-relative velocity at its latitude and longitude.
BallisticState row_state(const sim::MissionConfig& mission, const std::vector<double>& row);

/// The vacuum IIP of every row of `trajectory`.
std::vector<IipSample> vacuum_iip_trace(const ImpactPredictor& predictor,
                                        const sim::MissionConfig& mission,
                                        const sim::Trajectory& trajectory);

/// The drag-included IIP of every row: the row's mass, and the aerodynamic model of the row's
/// phase at zero incidence (AxialDrag), or of the latest earlier phase that has one (a phase
/// flown above the atmosphere names none); vacuum when no phase before has one.
std::vector<IipSample> drag_iip_trace(const ImpactPredictor& predictor,
                                      const sim::MissionConfig& mission,
                                      const sim::Trajectory& trajectory);

/// The ballistic flights of every part dropped by the phases `result` started (it must have
/// kept its checkpoints: RunOptions::keep_checkpoints; InputError otherwise).
std::vector<PartImpact> fly_jettisoned_parts(const ImpactPredictor& predictor,
                                             const sim::MissionConfig& mission,
                                             const sim::RunResult& result,
                                             const RangeSafetyConfig& config);

/// Everything `config` asks for.
RangeSafetyResult analyse_run(const sim::MissionConfig& mission, const sim::RunResult& result,
                              const RangeSafetyConfig& config);

}  // namespace simspace::safety
