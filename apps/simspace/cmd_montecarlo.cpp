/// `simspace montecarlo CAMPAIGN.yaml -o DIR [-j N] [--samples N] [--seed S] [--resume]
/// [--report] [-q]`: a Monte Carlo campaign of dispersed flights on every thread, and across MPI
/// ranks under mpirun (docs/montecarlo.md); with --report, report.html of the campaign too.
/// Exit status: 0 when every sample was flown and recorded (whatever became of each: samples.csv
/// records it), 1 a run-time failure of the campaign (a file that cannot be written, a lost
/// rank), 2 bad input.

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "simspace/campaign/campaign_loader.hpp"
#include "simspace/campaign/campaign_outputs.hpp"
#include "simspace/campaign/campaign_runner.hpp"
#include "simspace/campaign/campaign_statistics.hpp"
#include "simspace/campaign/cluster.hpp"
#include "simspace/report/html_report.hpp"

namespace simspace::app {
namespace {

struct MonteCarloOptions {
  std::string file;
  std::string out_dir;
  int threads = 0;
  long long samples = -1;  // -1: as the file says
  std::string seed;        // "": as the file says
  bool resume = false;
  bool report = false;  // also write report.html into the output folder
  bool quiet = false;
};

campaign::CampaignOverrides overrides_of(const MonteCarloOptions& o) {
  campaign::CampaignOverrides ov;
  if (o.samples >= 0) ov.samples = o.samples;
  if (!o.seed.empty()) {
    std::size_t used = 0;
    unsigned long long seed = 0;
    try {
      seed = std::stoull(o.seed, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != o.seed.size() || o.seed.front() == '-') {
      throw InputError("--seed", "expected an integer from 0 to 2^64 - 1, got '" + o.seed + "'");
    }
    ov.seed = seed;
  }
  return ov;
}

int montecarlo(const MonteCarloOptions& o) {
  const campaign::Cluster cluster;
  const campaign::Campaign c = campaign::load_campaign(o.file, overrides_of(o));
  const std::filesystem::path dir =
      o.out_dir.empty() ? std::filesystem::path("out") / std::filesystem::path(o.file).stem()
                        : std::filesystem::path(o.out_dir);
  const campaign::RunnerOptions options{dir, o.threads, o.resume, o.quiet};
  if (cluster.root() && !o.quiet) {
    fmt::print("{}: {} samples, {} dispersions, {} outputs, {} rank(s) x {} thread(s)\n", o.file,
               c.samples, c.dispersions.size(), c.outputs.size(), cluster.size(),
               campaign::thread_count(o.threads, cluster));
  }
  const campaign::CampaignRun run = campaign::run_campaign(c, options, cluster);
  if (!cluster.root()) return 0;
  const campaign::CampaignFiles files = campaign::write_campaign_outputs(dir, c, run, cluster.size());
  if (!o.quiet) {
    fmt::print("{} samples flown ({} resumed) in {:.2f} s\n\n{}", run.flown, run.resumed,
               run.wall_time_s, campaign::statistics_table(files.statistics));
    fmt::print("outputs:");
    for (const std::filesystem::path& p : files.paths) fmt::print(" {}", p.string());
    fmt::print("\n");
  }
  if (o.report) {
    const std::filesystem::path page = report::write_report(dir);
    if (!o.quiet) fmt::print("report: {}\n", page.string());
  }
  return 0;
}

}  // namespace

void register_montecarlo_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<MonteCarloOptions>();
  CLI::App* cmd = app.add_subcommand("montecarlo", "Fly a Monte Carlo campaign of dispersed missions");
  cmd->add_option("campaign", opts->file, "Campaign file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->out_dir, "Output folder (default out/<campaign>)");
  cmd->add_option("-j,--threads", opts->threads, "Threads per process (default: all cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--samples", opts->samples, "Number of samples, overriding the file");
  cmd->add_option("--seed", opts->seed, "Seed, overriding the file");
  cmd->add_flag("--resume", opts->resume, "Keep DIR/samples.csv and fly only the missing samples");
  cmd->add_flag("--report", opts->report,
                "Also write report.html into the output folder (simspace report)");
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing but errors");
  cmd->callback([opts, &exit_code] { exit_code = montecarlo(*opts); });
}

}  // namespace simspace::app
