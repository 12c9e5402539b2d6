#pragma once
/// Flies the samples of a campaign on one thread: its own parameter handles on its own copy of
/// the mission tree (io::MissionParameters: a dispersed phase key rebuilds that phase alone,
/// any other key the mission), sharing only the campaign's read-only models.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "simspace/campaign/campaign.hpp"
#include "simspace/campaign/sample_record.hpp"
#include "simspace/io/mission_parameters.hpp"
#include "simspace/safety/range_safety.hpp"

namespace simspace::campaign {

class SampleFlight {
 public:
  /// Handles on a copy of `campaign.mission_tree` (which is built once here). `campaign` must
  /// outlive this object.
  explicit SampleFlight(const Campaign& campaign);

  /// Sample `index`: offsets drawn by the campaign's sampler under its seed, the mission
  /// flown with nominal + offset on every dispersed key, the outputs read. Never throws for
  /// what a sample does: a rejected value or a failed run is the record's status.
  SampleRecord fly(std::uint64_t index);

  /// The flight with the given offsets [SI] (one per dispersion): fly's second half, and the
  /// nominal flight (offsets zero).
  SampleRecord fly_offsets(std::uint64_t index, std::span<const double> offsets_si);

 private:
  void read_outputs(const sim::MissionConfig& mission, sim::RunResult& run, SampleRecord& r) const;

  const Campaign& campaign_;
  io::MissionParameters parameters_;
  safety::RangeSafetyConfig impact_pass_;  ///< the parts' impacts only
  safety::RangeSafetyConfig value_pass_;   ///< what the range-safety values need
  std::vector<double> offsets_;
  std::vector<double> values_;
};

/// The dispersed values of sample `index` in their written units (what samples.csv holds),
/// without flying it.
std::vector<double> sample_inputs(const Campaign& campaign, std::uint64_t index);

/// The range-safety pass that flies only the jettisoned parts to the ground (no IIP trace,
/// footprints, zones or files), with the mission's debris data.
safety::RangeSafetyConfig impacts_only(const safety::RangeSafetyConfig& mission);

/// The keys of the campaign's dispersions, in order.
std::vector<std::string> dispersion_keys(const Campaign& campaign);

}  // namespace simspace::campaign
