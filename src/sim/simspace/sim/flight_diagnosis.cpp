#include "simspace/sim/flight_diagnosis.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>
#include <vector>

namespace simspace::sim {
namespace {

/// "vehicle.stages[s].motors[j] (name)" for every motor burning.
std::string burning_motors(const vehicle::Vehicle& veh, const flow::DiscreteState& ds) {
  std::vector<std::string> keys;
  std::size_t first_of_stage = 0;
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (i > 0 && veh.motor_stage(i) != veh.motor_stage(i - 1)) first_of_stage = i;
    if (!ds.burning(veh, i)) continue;
    keys.push_back(fmt::format("vehicle.stages[{}].motors[{}] ({})", veh.motor_stage(i),
                               i - first_of_stage, veh.motor(i).name()));
  }
  return keys.empty() ? std::string("vehicle.stages[*].motors (none burning)")
                      : fmt::format("{}", fmt::join(keys, ", "));
}

/// The keys of the phase's own models, or "" for the others.
std::string phase_keys(const MissionConfig& m, std::size_t p, std::string_view block) {
  const PhaseConfig& phase = m.phases.at(p);
  if (block == "aerodynamics" || block == "aero_moment" || block == "incidence_rates") {
    return fmt::format("phases[{}].aerodynamics (model '{}' of vehicle.aerodynamics)", p,
                       phase.aero ? phase.aero->name() : std::string("none"));
  }
  if (block == "guidance") return fmt::format("phases[{}].guidance", p);
  if (block == "control") {
    return fmt::format("phases[{}].control, simulation.actuator_time_constant", p);
  }
  if (block == "jet_damping") return fmt::format("phases[{}].jet_damping", p);
  return "";
}

}  // namespace

std::string block_input_keys(const MissionConfig& mission, std::size_t phase_index,
                             const flow::DiscreteState& ds, std::string_view block_name) {
  const EnvironmentConfig& env = mission.environment;
  if (block_name == "earth_position") return "environment.earth, environment.rotation_rate";
  if (block_name == "atmosphere") {
    return fmt::format("environment.atmosphere ({})",
                       env.atmosphere ? std::string(env.atmosphere->name()) : "none");
  }
  if (block_name == "wind") return "environment.wind";
  if (block_name == "gravity") return "environment.gravity";
  if (block_name == "mass_properties" || block_name == "mass_rate") {
    return "the mass properties of vehicle.stages and vehicle.items";
  }
  if (block_name == "propulsion") return burning_motors(*mission.vehicle, ds);
  return phase_keys(mission, phase_index, block_name);
}

}  // namespace simspace::sim
