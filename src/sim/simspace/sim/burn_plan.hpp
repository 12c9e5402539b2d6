#pragma once
/// The burns an explicit guidance predicts (guidance::BurnModel), read from the flight: the
/// liquid engines burning now, their thrust and flow and the propellant they have left; and,
/// for a guidance that looks across later phases (ExplicitGuidanceConfig::through_phase), each
/// later phase up to that one, from the mission's sequence: its transitions (jettisons,
/// cut-offs, ignitions, applied to a copy of the discrete state), the mass they drop, and
/// either a coast (no engine burning) of its time_in_phase or a burn of the engines burning
/// then, to its time_in_phase or to the depletion of their tanks. The last phase's burn is
/// the free one.
///
/// In-phase events of the later phases (a fairing dropped on a heat-flux level) are not
/// foreseen: their mass stays in the prediction, and the guidance cycles after them correct
/// for it.

#include <cstddef>
#include <optional>
#include <string>

#include "simspace/guidance/explicit_guidance.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {

/// Where the guided flight is: phase `phase` of the model's mission, `time_in_phase_s` after
/// its start, with discrete state `ds` and integrator state `x`; the guided flight goes on to
/// phase `through` (== phase for a single burn).
struct BurnPlanRequest {
  const FlightModel& model;
  std::size_t phase = 0;
  std::size_t through = 0;
  const DiscreteState& ds;
  const VecX& x;
  double time_in_phase_s = 0.0;
};

/// The burns from the request's state. Empty, with the reason in `why`, when they cannot be
/// predicted: a solid motor burning (the guidance's burns are liquid), no engine burning in a
/// phase that burns, or a later phase whose end is neither a time in phase nor a burnout.
std::optional<guidance::BurnModel> plan_burns(const BurnPlanRequest& request, std::string& why);

/// The index of the phase called `name`, which must come after `phase` in `mission`; an
/// InputError naming `key` (and listing the later phases) otherwise.
std::size_t later_phase_index(const MissionConfig& mission, std::size_t phase,
                              const std::string& name, const std::string& key);

}  // namespace simspace::sim
