#pragma once
/// What a run-time numerical failure is reported with: the mission keys behind each block of
/// a phase's computation, and the first non-finite value of an evaluation. A NaN or an
/// infinity is reported where it is first produced (the block, its variable, the phase and
/// the time, the keys that configure the block), not where a later block trips over it (the
/// atmosphere's "altitude is NaN", an aerodynamic model's "non-finite flight condition").

#include <cstddef>
#include <string>
#include <string_view>

#include "simspace/flow/discrete_state.hpp"
#include "simspace/sim/mission.hpp"

namespace simspace::sim {

/// The keys of the mission file that configure block `block_name` in phase `phase_index`
/// with discrete state `ds` (the motors burning): "environment.atmosphere (us76)",
/// "phases[2].aerodynamics at mission.yaml:40", "vehicle.stages[0].motors[0] (motor1)", with the
/// file and line of each key when MissionConfig::input_locations has them; "" for
/// the blocks that only combine the others' outputs.
std::string block_input_keys(const MissionConfig& mission, std::size_t phase_index,
                             const flow::DiscreteState& ds, std::string_view block_name);

}  // namespace simspace::sim
