#pragma once
/// What a run's range-safety pass computes (the mission file's `range_safety:` section,
/// docs/range-safety.md), and the drag data of the vehicle's jettisonable parts.

#include <map>
#include <optional>
#include <string>

#include "simspace/safety/casualty.hpp"
#include "simspace/safety/debris.hpp"
#include "simspace/safety/zones.hpp"

namespace simspace::safety {

/// The `range_safety:` section. Absent section: enabled = false, and a run writes nothing of
/// range safety.
struct RangeSafetyConfig {
  bool enabled = false;      ///< the section was given
  bool iip_vacuum = true;    ///< vacuum IIP columns (iip: {vacuum: true})
  bool iip_drag = false;     ///< drag-included IIP columns (iip: {drag: true})
  bool impacts = true;       ///< fly every jettisoned part to the ground (impacts: true)
  bool footprint = true;     ///< its along/cross-range footprint (footprint: true)
  bool ground_track = true;  ///< ground_track.geojson and ground_track.kml (ground_track: true)
  /// The `debris:` data of the vehicle's stages and items, by part name; a part without an
  /// entry takes the tumbling default (DebrisConfig{}).
  std::map<std::string, DebrisConfig> debris;
  /// Corridors, keep-out zones and drop zones (`corridors`, `keep_out`, `drop_zones`).
  Zones zones;
  /// The population density grid (`population`); casualty expectation needs one.
  std::optional<PopulationGrid> population;
  /// A failure in flight (`failure`), for the failure term of the casualty expectation.
  std::optional<FailureModel> failure;
  /// How many standard deviations a part's footprint half-width spans (`footprint_sigmas`).
  double footprint_sigmas = 3.0;

  /// The debris data of part `name` (the default when it has none).
  DebrisConfig debris_of(const std::string& name) const;
};

}  // namespace simspace::safety
