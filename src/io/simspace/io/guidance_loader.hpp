#pragma once
/// The `guidance:` and `control:` keys of a phase (docs/mission-format.md): steering laws by
/// name with their parameters, an optional superimposed spin, and the attitude control laws
/// (paper §2.3, §3.1; docs/guidance.md).

#include <memory>

#include "simspace/guidance/control.hpp"
#include "simspace/guidance/orbit_target.hpp"
#include "simspace/guidance/steering.hpp"
#include "simspace/io/config_node.hpp"

namespace simspace::io {

/// The steering law written at `node`: none | vertical_rise | gravity_turn | hold_attitude |
/// pitch_rate | pitch_kick | linear_tangent | bilinear_tangent | euler_angles | euler_rates,
/// each as a bare name or {name: parameters}, with an optional `spin:` beside it. Laws that
/// point along the launch azimuth take `launch_azimuth_rad` (launch.azimuth). Returns nullptr
/// for `none`. Throws InputError with file, line and key for bad input.
std::shared_ptr<const guidance::SteeringLaw> read_steering(const ConfigNode& node,
                                                           double launch_azimuth_rad);

/// The explicit guidance of a phase's `guidance:` node ({explicit: {target, cycle, freeze,
/// roll, predictor_step, tolerance, max_iterations}}), or nullptr when it has none.
std::shared_ptr<const guidance::ExplicitGuidanceConfig> read_explicit_guidance(
    const ConfigNode& node);

/// The control law written at `node`: none | ideal_torque | pd | tvc | tvc_and_roll_jets.
/// Returns nullptr for `none`.
std::shared_ptr<const guidance::ControlLaw> read_control(const ConfigNode& node);

}  // namespace simspace::io
