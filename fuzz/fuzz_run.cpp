/// libFuzzer target: a mission that `check` accepts is flown in 3-DOF, as `simspace run --dof 3`
/// does. Accepted missions must fly to an outcome (completed, incomplete or failed with a
/// message) or fail with an InputError; anything else is a defect (docs/fuzzing.md). To keep
/// each input short, missions that would take more than k_max_steps fixed steps, or more than
/// k_max_time_s of flight, are cut to those bounds.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "fuzz_input.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"

namespace {

constexpr double k_max_time_s = 2000.0;
constexpr double k_max_steps = 2e5;

/// Whether every phase's step is coarse enough for the step budget over `max_time_s`.
bool affordable(const simspace::sim::MissionConfig& m, double max_time_s) {
  return std::all_of(m.phases.begin(), m.phases.end(), [&](const auto& p) {
    const auto& o = p.integrator.options;
    return max_time_s / o.step_s <= k_max_steps && max_time_s / o.min_step_s <= 1e3 * k_max_steps;
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const simspace::fuzz::FuzzInput input = simspace::fuzz::split_input(data, size);
  const std::string overrides[] = {"simulation.dof=3"};
  std::shared_ptr<simspace::sim::MissionConfig> mission;
  try {
    mission = simspace::io::build_mission(
        simspace::io::parse_config(input.yaml, input.file, overrides));
  } catch (const simspace::InputError&) {
    return -1;  // rejected: not added to the corpus of this target
  }
  mission->simulation.max_time_s = std::min(mission->simulation.max_time_s, k_max_time_s);
  mission->simulation.output_interval_s =
      std::max(mission->simulation.output_interval_s, mission->simulation.max_time_s / 1e4);
  if (!affordable(*mission, mission->simulation.max_time_s)) return -1;
  try {
    const simspace::sim::FlightModel model(mission);
    (void)simspace::sim::run_mission(model);
  } catch (const simspace::InputError&) {
    // a configuration error found at a phase start
  }
  return 0;
}
