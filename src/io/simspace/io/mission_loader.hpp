#pragma once
/// Mission files -> sim::MissionConfig: the user-facing format of docs/mission-format.md, read
/// top to bottom as the story of a flight (environment, vehicle, launch, initial state,
/// simulation settings, then the phases, each with its bucket: paper §2.6, the MATS bucket
/// concept). Every model is built and checked here; every key must be used.

#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "simspace/io/config_node.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/io/vehicle_loader.hpp"
#include "simspace/safety/range_safety_config.hpp"
#include "simspace/sim/mission.hpp"

namespace simspace::io {

/// Loads a mission file (with include: and --set overrides, see config_loader.hpp), builds
/// every model, and checks that every key was used (an unused key is an InputError naming
/// file, line and key). Every other bad input is an InputError naming file, line and key too.
std::shared_ptr<sim::MissionConfig> load_mission(const std::filesystem::path& file,
                                                 std::span<const std::string> set_overrides = {});

/// Same from an already loaded tree (tests). Marks the keys it reads in `root` and calls
/// `root.require_all_used()` at the end.
/// `shared`, if given, lends models that need not be rebuilt (see SharedModels).
std::shared_ptr<sim::MissionConfig> build_mission(const ConfigNode& root,
                                                  SharedModels* shared = nullptr);

/// A mission built from a tree, with what its phases were built from, so that one phase can
/// be built anew after a value below it changed (MissionParameters) without the rest.
struct MissionBuild {
  std::shared_ptr<sim::MissionConfig> mission;
  VehicleModels models;
  /// The `simulation:` section's integrator, which a phase without its own takes.
  sim::IntegratorConfig default_integrator;
  /// The `range_safety:` section and the parts' `debris:` keys (io/range_safety_loader.hpp),
  /// which the run's range-safety pass reads (safety/range_safety.hpp).
  safety::RangeSafetyConfig range_safety;
};

/// build_mission, keeping the vehicle's models.
MissionBuild build_mission_parts(const ConfigNode& root, SharedModels* shared = nullptr);

/// Phase `index` of `build` built again from `root` (the tree `build` came from, with changed
/// values below phases[index]). The phase's checks run again; the other sections are reused.
sim::PhaseConfig rebuild_phase(const ConfigNode& root, const MissionBuild& build,
                               std::size_t index);

}  // namespace simspace::io
