#include "simspace/campaign/campaign_outputs.hpp"

#include <fstream>
#include <stdexcept>

#include "simspace/campaign/campaign_statistics.hpp"
#include "simspace/io/run_outputs.hpp"

namespace simspace::campaign {
namespace {

using nlohmann::json;

void write_json(const std::filesystem::path& file, const json& j) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << io::json_text(j) << "\n";
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, file);
}

json summary_json(const Campaign& c, const CampaignRun& run, int ranks) {
  json accounts = json::array();
  for (const RankAccount& a : run.ranks) {
    accounts.push_back({{"rank", a.rank}, {"host", a.host}, {"threads", a.threads},
                        {"samples", a.samples}, {"wall_time_s", a.wall_time_s}});
  }
  const double rate = run.wall_time_s > 0.0 ? static_cast<double>(run.flown) / run.wall_time_s : 0.0;
  return {{"campaign", c.file.string()},
          {"mission", c.mission_file.string()},
          {"samples", c.samples},
          {"seed", c.seed},
          {"flown", run.flown},
          {"resumed", run.resumed},
          {"ranks", ranks},
          {"wall_time_s", run.wall_time_s},
          {"samples_per_s", rate},
          {"processes", accounts}};
}

}  // namespace

CampaignFiles write_campaign_outputs(const std::filesystem::path& dir, const Campaign& c,
                                     const CampaignRun& run, int ranks) {
  CampaignFiles files;
  files.paths.push_back(dir / "samples.csv");
  files.statistics = campaign_statistics(c, run.rows);
  write_json(dir / "statistics.json", files.statistics);
  files.paths.push_back(dir / "statistics.json");
  if (!c.impact_parts.empty()) {
    write_json(dir / "impact_ellipses.geojson", impact_ellipses_geojson(impact_ellipses(c, run.rows)));
    files.paths.push_back(dir / "impact_ellipses.geojson");
  }
  json summary = summary_json(c, run, ranks);
  summary["status"] = files.statistics["status"];
  write_json(dir / "summary.json", summary);
  files.paths.push_back(dir / "summary.json");
  return files;
}

}  // namespace simspace::campaign
