#include "simspace/sim/flight_diagnosis.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>
#include <vector>

namespace simspace::sim {
namespace {

/// `key`, with where it was written when the mission knows ("environment.atmosphere at
/// mission.yaml:6") and `note` in parentheses.
std::string located(const MissionConfig& m, const std::string& key, const std::string& note = "") {
  std::string out = key;
  const auto it = m.input_locations.find(key);
  if (it != m.input_locations.end() && !it->second.file.empty()) {
    out += it->second.line > 0 ? fmt::format(" at {}:{}", it->second.file, it->second.line)
                               : fmt::format(" at {}", it->second.file);
  }
  return note.empty() ? out : fmt::format("{} ({})", out, note);
}

/// The keys of every motor burning.
std::string burning_motors(const MissionConfig& m, const flow::DiscreteState& ds) {
  const vehicle::Vehicle& veh = *m.vehicle;
  std::vector<std::string> keys;
  std::size_t first_of_stage = 0;
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (i > 0 && veh.motor_stage(i) != veh.motor_stage(i - 1)) first_of_stage = i;
    if (!ds.burning(veh, i)) continue;
    keys.push_back(located(
        m, fmt::format("vehicle.stages[{}].motors[{}]", veh.motor_stage(i), i - first_of_stage),
        veh.motor(i).name()));
  }
  return keys.empty() ? std::string("vehicle.stages[*].motors (none burning)")
                      : fmt::format("{}", fmt::join(keys, ", "));
}

/// The keys of the phase's own models, or "" for the others.
std::string phase_keys(const MissionConfig& m, std::size_t p, std::string_view block) {
  const PhaseConfig& phase = m.phases.at(p);
  const std::string prefix = fmt::format("phases[{}].", p);
  if (block == "aerodynamics" || block == "aero_moment" || block == "incidence_rates") {
    if (!phase.aero) return located(m, prefix + "aerodynamics");
    return fmt::format("{}, {}", located(m, prefix + "aerodynamics"),
                       located(m, "vehicle.aerodynamics." + phase.aero->name(),
                               "model '" + phase.aero->name() + "'"));
  }
  if (block == "guidance") return located(m, prefix + "guidance");
  if (block == "control") {
    return fmt::format("{}, simulation.actuator_time_constant", located(m, prefix + "control"));
  }
  if (block == "jet_damping") return located(m, prefix + "jet_damping");
  return "";
}

}  // namespace

std::string block_input_keys(const MissionConfig& mission, std::size_t phase_index,
                             const flow::DiscreteState& ds, std::string_view block_name) {
  const EnvironmentConfig& env = mission.environment;
  if (block_name == "earth_position") {
    return fmt::format("{}, {}", located(mission, "environment.earth"),
                       located(mission, "environment.rotation_rate"));
  }
  if (block_name == "atmosphere") {
    return located(mission, "environment.atmosphere",
                   env.atmosphere ? std::string(env.atmosphere->name()) : "none");
  }
  if (block_name == "wind") return located(mission, "environment.wind");
  if (block_name == "gravity") return located(mission, "environment.gravity");
  if (block_name == "mass_properties" || block_name == "mass_rate") {
    return "the mass properties of vehicle.stages and vehicle.items";
  }
  if (block_name == "propulsion") return burning_motors(mission, ds);
  return phase_keys(mission, phase_index, block_name);
}

}  // namespace simspace::sim
