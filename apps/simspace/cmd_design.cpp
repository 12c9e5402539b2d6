/// `simspace design REQUIREMENTS.yaml [-o DIR]`: the optimisation hierarchy as one job, from
/// requirements to a vehicle and mission flown in 6-DOF (docs/design.md).

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "simspace/design/design_job.hpp"
#include "simspace/design/requirements.hpp"
#include "simspace/io/run_outputs.hpp"

namespace simspace::app {
namespace {

struct DesignOptions {
  std::string file;
  std::string out_dir;
  bool quiet = false;
};

int design(const DesignOptions& o) {
  const design::DesignRequirements req = design::read_requirements(o.file);
  const std::filesystem::path dir = o.out_dir.empty()
                                        ? std::filesystem::path("out") / std::filesystem::path(o.file).stem()
                                        : std::filesystem::path(o.out_dir);
  io::prepare_output_dir(dir, "-o");
  if (!o.quiet) {
    fmt::print("{}: {} stages, levels 1, 2 and 3 ({} passes per cycle, at most {} cycles)\n",
               req.name, req.stages.size(), req.level3.size(), req.max_cycles);
    std::fflush(stdout);
  }
  const design::DesignResult r = design::run_design(req, dir, [&](const std::string& line) {
    if (o.quiet) return;
    fmt::print("{}\n", line);
    std::fflush(stdout);  // line by line into a file or a pipe too
  });
  if (!o.quiet) {
    fmt::print("{}: {}\n", r.met ? "design met" : "design NOT met", r.message);
    fmt::print("{} 6-DOF runs in level 3, {:.1f} s\n", r.six_dof_runs, r.seconds);
    fmt::print("outputs: {}\n", (dir / "vehicle.yaml").string());
    for (const char* f : {"mission.yaml", "mission_template.yaml", "levels.csv", "summary.json", "level3/"}) {
      fmt::print("         {}\n", (dir / f).string());
    }
  }
  if (!r.met) fmt::print(stderr, "simspace: the design does not meet its requirements: {}\n", r.message);
  return r.met ? 0 : 1;
}

}  // namespace

bool is_requirements(const io::ConfigNode& root) {
  return root.is_map() && root.has("target") && root.has("stages");
}

std::string check_requirements(const std::filesystem::path& file) {
  const design::DesignRequirements req = design::read_requirements(file);
  return fmt::format("requirements: {} stages, {} free trajectory values, {} level-3 passes, "
                     "mission template {}",
                     req.stages.size(), req.trajectory.size(), req.level3.size(),
                     req.mission_template.string());
}

void register_design_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<DesignOptions>();
  CLI::App* cmd = app.add_subcommand(
      "design", "Design a vehicle and its ascent from requirements: levels 1, 2 and 3 in one job");
  cmd->add_option("requirements", opts->file, "Requirements file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->out_dir, "Output folder (default out/<requirements>)");
  cmd->add_flag("-q,--quiet", opts->quiet, "Print nothing but errors");
  cmd->callback([opts, &exit_code] { exit_code = design(*opts); });
}

}  // namespace simspace::app
