#include "simspace/campaign/sample_flight.hpp"

#include <cmath>
#include <exception>
#include <limits>

#include "simspace/core/error.hpp"
#include "simspace/io/range_safety_values.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::campaign {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

/// The impact of part `part` in `rs`, or null.
const safety::ImpactPoint* impact_of(const safety::RangeSafetyResult& rs, const std::string& part) {
  for (const safety::PartImpact& p : rs.impacts) {
    if (p.part == part && p.impact.exists) return &p.impact;
  }
  return nullptr;
}

/// An output of a finished run [SI]; NaN where the run has none (a part that did not land).
double output_si(const Output& o, const sim::RunResult& run, const safety::RangeSafetyResult* rs) {
  switch (o.kind) {
    case Output::Kind::value:
      return trajopt::read_run_value(run, o.value);
    case Output::Kind::path:
      return trajopt::path_extreme(run, o.path);
    case Output::Kind::impact_latitude:
    case Output::Kind::impact_longitude: {
      const safety::ImpactPoint* p = rs != nullptr ? impact_of(*rs, o.part) : nullptr;
      if (p == nullptr) return k_nan;
      return o.kind == Output::Kind::impact_latitude ? p->latitude_rad : p->longitude_rad;
    }
  }
  return k_nan;
}

bool violates(const Output& o, double value_si) {
  if (!o.limit) return false;
  if (!std::isfinite(value_si)) return true;
  return o.limit->at_most ? value_si > o.limit->value_si : value_si < o.limit->value_si;
}


/// The mission tree the samples are built from: the campaign's, without its `range_safety:`
/// section, which the campaign read once (Campaign::range_safety) and a sample's build would
/// only read again (its zones, its population file: half the cost of a whole rebuild).
io::ConfigNode flight_tree(const Campaign& campaign) {
  io::ConfigNode tree = campaign.mission_tree;
  tree.erase("range_safety");
  return tree;
}

}  // namespace

safety::RangeSafetyConfig impacts_only(const safety::RangeSafetyConfig& mission) {
  return {.enabled = true, .iip_vacuum = false, .iip_drag = false, .impacts = true,
          .footprint = false, .ground_track = false, .debris = mission.debris, .zones = {},
          .population = std::nullopt, .failure = std::nullopt};
}

std::vector<std::string> dispersion_keys(const Campaign& campaign) {
  std::vector<std::string> keys;
  for (const Dispersion& d : campaign.dispersions) keys.push_back(d.key);
  return keys;
}

SampleFlight::SampleFlight(const Campaign& campaign)
    : campaign_(campaign),
      parameters_(flight_tree(campaign), dispersion_keys(campaign), campaign.file.string(),
                  campaign.shared),
      impact_pass_(impacts_only(campaign.range_safety)),
      value_pass_(io::config_for_values(campaign.range_safety, campaign.derived_names)),
      offsets_(campaign.dispersions.size()),
      values_(campaign.dispersions.size()) {}

std::vector<double> sample_inputs(const Campaign& campaign, std::uint64_t index) {
  std::vector<double> offsets(campaign.dispersions.size());
  campaign.sampler->draw(campaign.seed, index, offsets);
  for (std::size_t j = 0; j < offsets.size(); ++j) {
    const Dispersion& d = campaign.dispersions[j];
    offsets[j] = (d.nominal_si + offsets[j]) / d.unit.si;
  }
  return offsets;
}

SampleRecord SampleFlight::fly(std::uint64_t index) {
  campaign_.sampler->draw(campaign_.seed, index, offsets_);
  return fly_offsets(index, offsets_);
}

SampleRecord SampleFlight::fly_offsets(std::uint64_t index, std::span<const double> offsets_si) {
  SampleRecord r;
  r.index = index;
  r.outputs.assign(campaign_.outputs.size(), k_nan);
  for (std::size_t j = 0; j < campaign_.dispersions.size(); ++j) {
    const Dispersion& d = campaign_.dispersions[j];
    values_[j] = d.nominal_si + offsets_si[j];
    r.inputs.push_back(values_[j] / d.unit.si);
  }
  try {
    const std::shared_ptr<const sim::MissionConfig> mission = parameters_.apply(values_);
    sim::RunResult run = sim::run_mission(sim::FlightModel(mission), campaign_.run_options);
    r.status = run.status == sim::RunStatus::completed    ? SampleStatus::ok
               : run.status == sim::RunStatus::incomplete ? SampleStatus::incomplete
                                                          : SampleStatus::failed;
    if (r.status != SampleStatus::ok) r.message = run.message;
    read_outputs(*mission, run, r);
  } catch (const std::exception& e) {
    // A value the mission rejects (a mass below zero) or a model refusing its input: the
    // sample is recorded as failed with the reason, never dropped.
    r.status = SampleStatus::failed;
    r.message = e.what();
  }
  return r;
}

void SampleFlight::read_outputs(const sim::MissionConfig& mission, sim::RunResult& run,
                                SampleRecord& r) const {
  io::add_range_safety_values(campaign_.derived_names, value_pass_, mission, run);
  std::optional<safety::RangeSafetyResult> rs;
  if (!campaign_.impact_parts.empty()) rs = safety::analyse_run(mission, run, impact_pass_);
  bool violated = false;
  for (std::size_t k = 0; k < campaign_.outputs.size(); ++k) {
    const Output& o = campaign_.outputs[k];
    const double v = output_si(o, run, rs ? &*rs : nullptr);
    violated = violated || violates(o, v);
    r.outputs[k] = v / o.unit.si;
  }
  if (violated && r.status == SampleStatus::ok) r.status = SampleStatus::limit_violated;
}

}  // namespace simspace::campaign
