#pragma once
/// Parameter handles: numeric mission keys (`phases[1].guidance.pitch_kick.angle`,
/// `launch.azimuth`, `vehicle.payload.mass`) resolved once against a mission's tree, so that a
/// design vector, a dispersed sample or a value set from a script is applied to the built
/// mission without parsing, looking up or building it anew. A value below `phases[i]` rebuilds
/// that phase alone (its guidance, end conditions and bucket: a few microseconds); any other
/// key (launch, vehicle, environment, phase_defaults) rebuilds the whole mission from the tree,
/// as `simspace run` would, since the other sections feed every phase.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/io/config_node.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/mission.hpp"

namespace simspace::io {

class MissionParameters {
 public:
  /// Builds the mission of `tree` (kept, and written into by apply) and resolves `keys` in it.
  /// `source` names the file the keys come from, for the location of errors. InputError when a
  /// key names no single number of the mission.
  MissionParameters(ConfigNode tree, std::vector<std::string> keys, std::string source,
                    std::shared_ptr<SharedModels> shared = nullptr);

  std::size_t size() const noexcept { return handles_.size(); }
  const std::string& key(std::size_t i) const { return handles_.at(i).key; }
  /// The phase index i of key `i` when it lies below phases[i] (it changes that phase alone),
  /// -1 when it changes the whole mission.
  long phase_of(std::size_t i) const { return handles_.at(i).phase; }
  /// The mission with the values last applied (the tree's own values before the first apply).
  std::shared_ptr<const sim::MissionConfig> mission() const noexcept { return build_.mission; }
  /// The tree with the values last applied.
  const ConfigNode& tree() const noexcept { return tree_; }
  /// The mission with what it was built from (its range-safety section among them).
  const MissionBuild& build() const noexcept { return build_; }

  /// The value of key `i` in the tree now [SI] (radians for an angle).
  double value_si(std::size_t i) const;
  /// `text` ("140 deg", "2.5e3 kg") as a value of key `i` [SI]: InputError at the key when its
  /// unit is of another dimension than the key's value in the mission (a key written as a plain
  /// number takes any quantity, as the mission would read it).
  double value_si(std::size_t i, std::string_view text) const;

  /// Writes `values_si` (one per key, SI) and returns the mission flown with them. Keys whose
  /// value did not change cost nothing. InputError when the count differs from size() or a
  /// value is rejected by the mission's checks (the previous mission is then kept).
  std::shared_ptr<const sim::MissionConfig> apply(std::span<const double> values_si);

 private:
  struct Handle {
    std::string key;
    ConfigNode* node = nullptr;  ///< the key's node in tree_ (stable: values only change)
    long phase = -1;             ///< the index i of a key below phases[i]; -1: another section
    double value = 0.0;          ///< the value last written (NaN before the first apply)
    std::string unit;            ///< the SI unit values are written in (exact_si_unit)
  };

  /// Builds the mission anew (`whole`) or only the phases in dirty_phases_.
  void rebuild(bool whole);

  ConfigNode tree_;
  std::string source_;
  std::shared_ptr<SharedModels> shared_;
  std::vector<Handle> handles_;
  MissionBuild build_;
  std::vector<std::size_t> dirty_phases_;  // reused by apply (no allocation once sized)
};

}  // namespace simspace::io
