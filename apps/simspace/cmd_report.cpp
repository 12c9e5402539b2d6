/// `simspace report OUT_DIR`: report.html from the files a run, an optimisation or a Monte Carlo
/// campaign wrote.

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "simspace/report/html_report.hpp"

namespace simspace::app {

void register_report_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write OUT_DIR/report.html (plots, map, tables) from a run's or a campaign's output folder");
  cmd->add_option("out_dir", *dir,
                  "Output folder of `simspace run`, `simspace optimize` or `simspace montecarlo`")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("-q,--quiet", *quiet, "Print nothing but errors");
  cmd->callback([dir, quiet] {
    const std::filesystem::path file = report::write_report(*dir);
    if (!*quiet) fmt::print("report: {}\n", file.string());
  });
}

}  // namespace simspace::app
