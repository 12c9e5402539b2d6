#pragma once
/// Flies a campaign's missing samples on every thread of every rank and gathers the rows on
/// rank 0, which writes them to samples.csv as they arrive.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "simspace/campaign/campaign.hpp"
#include "simspace/campaign/cluster.hpp"
#include "simspace/campaign/samples_file.hpp"

namespace simspace::campaign {

struct RunnerOptions {
  std::filesystem::path out_dir;
  int threads = 0;      ///< per rank; 0: the host's hardware threads shared among its ranks
  bool resume = false;  ///< keep samples.csv's rows and fly only the missing samples
  bool quiet = false;   ///< no progress on stderr
};

/// One rank's account.
struct RankAccount {
  int rank = 0;
  std::string host;
  int threads = 1;
  std::size_t samples = 0;  ///< flown by this rank in this run
  double wall_time_s = 0.0;
};

/// What a run of the campaign did (complete on rank 0; the other ranks know only their own).
struct CampaignRun {
  SampleRows rows;             ///< every sample, by index (rank 0)
  std::size_t resumed = 0;     ///< rows read back from samples.csv
  std::size_t flown = 0;       ///< samples flown by this run, all ranks
  double wall_time_s = 0.0;    ///< of the flying, on rank 0
  std::vector<RankAccount> ranks;  ///< rank 0 first
};

/// The threads one rank flies on: `requested`, or when 0 the hardware threads of the host
/// divided among the ranks on it (at least one).
int thread_count(int requested, const Cluster& cluster);

/// Flies the campaign (rank 0 writes out_dir/samples.csv). On every rank; collective.
CampaignRun run_campaign(const Campaign& campaign, const RunnerOptions& options,
                         const Cluster& cluster);

}  // namespace simspace::campaign
