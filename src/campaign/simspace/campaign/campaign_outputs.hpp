#pragma once
/// The files rank 0 writes after the samples: statistics.json (results only),
/// impact_ellipses.geojson (when parts land) and summary.json (timings, hosts, counts).

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "simspace/campaign/campaign.hpp"
#include "simspace/campaign/campaign_runner.hpp"

namespace simspace::campaign {

/// Writes the files into `dir`, each through a temporary file renamed at the end; returns the
/// statistics written and the paths.
struct CampaignFiles {
  nlohmann::json statistics;
  std::vector<std::filesystem::path> paths;  ///< samples.csv first
};
CampaignFiles write_campaign_outputs(const std::filesystem::path& dir, const Campaign& campaign,
                                     const CampaignRun& run, int ranks);

}  // namespace simspace::campaign
