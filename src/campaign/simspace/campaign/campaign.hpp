#pragma once
/// A Monte Carlo campaign as loaded from its file (docs/montecarlo.md): the mission, the
/// dispersed keys and their distributions, the outputs summarised and their limits, the pairs
/// drawn as covariance ellipses. Plain data: the loader (campaign_loader.hpp) fills it and
/// checks it before any sample is flown.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_node.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/montecarlo/sampler.hpp"
#include "simspace/safety/range_safety_config.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace simspace::campaign {

/// A unit values are written in: one of it is `si` in SI.
struct WrittenUnit {
  std::string text;  ///< "kg", "deg", "-"
  double si = 1.0;
};

/// A mission key whose value is the nominal value plus a random offset.
struct Dispersion {
  std::string name;     ///< its column in samples.csv (default: the key)
  std::string key;      ///< mission key path, e.g. "vehicle.items[0].mass"
  double nominal_si = 0.0;                 ///< the mission's value of the key [SI]
  montecarlo::Distribution distribution;   ///< of the offset [SI]
  WrittenUnit unit;                        ///< samples.csv and statistics.json
  SourceLocation where;                    ///< its entry in the campaign file
};

/// Which side of a limit a sample must stay.
struct Limit {
  bool at_most = true;  ///< value <= limit; false: value >= limit
  double value_si = 0.0;
};

/// One output of every sample.
struct Output {
  enum class Kind {
    value,      ///< a trajectory column at an instant, or a range-safety value (`value`)
    path,       ///< the largest (or smallest) value of a column over the flight (`path`)
    impact_latitude,   ///< geodetic latitude of a jettisoned part's impact [rad]
    impact_longitude,  ///< its longitude [rad]
  };
  std::string name;  ///< column in samples.csv, key in statistics.json
  Kind kind = Kind::value;
  trajopt::RunValue value;         ///< Kind::value
  trajopt::PathConstraint path;    ///< Kind::path: column, sense (at_most: maximum), phases
  std::string part;                ///< Kind::impact_*: the part
  WrittenUnit unit;                ///< the column's written unit
  std::optional<Limit> limit;      ///< samples outside it are counted (and flagged)
};

/// Two outputs drawn as covariance ellipses.
struct EllipsePair {
  std::string name;
  std::size_t x = 0;  ///< index into Campaign::outputs
  std::size_t y = 0;
};

/// A campaign, checked.
struct Campaign {
  std::filesystem::path file;          ///< the campaign file
  std::filesystem::path mission_file;  ///< the mission it flies
  io::ConfigNode mission_tree;         ///< the mission with the campaign's `set:` applied
  std::uint64_t seed = 1;
  std::size_t samples = 0;  ///< >= 1
  std::vector<Dispersion> dispersions;
  std::shared_ptr<const montecarlo::Sampler> sampler;  ///< their distributions and correlations
  std::vector<Output> outputs;
  std::vector<EllipsePair> ellipses;
  /// Parts whose impacts are outputs (impact.<part>.latitude / longitude), each also an
  /// ellipse in east and north about the mean impact (statistics.json, impact_ellipses.geojson).
  std::vector<std::string> impact_parts;
  /// The range-safety section of the mission, and the names of the range-safety values read.
  safety::RangeSafetyConfig range_safety;
  std::vector<std::string> derived_names;
  sim::RunOptions run_options;  ///< what every sample's run keeps
  /// Models every sample's build shares (the US76 grid), filled by the first build.
  std::shared_ptr<io::SharedModels> shared = std::make_shared<io::SharedModels>();
  /// The outputs of the nominal flight (every offset zero), in written units.
  std::vector<double> nominal_outputs;
  std::string nominal_status;
};

}  // namespace simspace::campaign
