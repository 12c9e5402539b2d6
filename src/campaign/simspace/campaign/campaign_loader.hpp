#pragma once
/// Campaign files (docs/montecarlo.md, "The campaign file"): read, checked, and the nominal
/// flight flown, before any sample is. Bad input throws InputError naming the file, the line
/// and the key: an unknown key path, a standard deviation < 0, a truncation that excludes the
/// mean, zero samples, an output column the run does not have.

#include <cstdint>
#include <filesystem>
#include <optional>

#include "simspace/campaign/campaign.hpp"

namespace simspace::campaign {

/// What the command line overrides in the file (`--samples`, `--seed`).
struct CampaignOverrides {
  std::optional<long long> samples;
  std::optional<std::uint64_t> seed;
};

/// Loads and checks `file`, flies the nominal mission (every offset zero) for the outputs'
/// nominal values and the parts whose impacts are summarised.
Campaign load_campaign(const std::filesystem::path& file, const CampaignOverrides& overrides = {});

}  // namespace simspace::campaign
