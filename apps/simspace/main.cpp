/// The `simspace` program: a thin shell over the libraries. Exit status (docs/outputs.md):
/// 0 success (a mission completed), 1 a run that failed numerically or an optimisation that did
/// not converge, 2 bad input (the message names file, line and key, or the argument), 3 a
/// mission flown but not completed.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <string_view>

#include "commands.hpp"
#include "simspace/core/error.hpp"
#include "simspace/core/version.hpp"

namespace {

/// The first argument when it is neither an option nor one of `app`'s subcommands.
const char* unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return nullptr;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == argv[1]) return nullptr;
  }
  return argv[1];
}

std::string command_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"simspace: simulation and optimisation of launch-vehicle ascent"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("simspace ") + simspace::k_version);
  int exit_code = 0;
  simspace::app::register_env_command(app);
  simspace::app::register_mission_commands(app, exit_code);
  simspace::app::register_optimize_command(app, exit_code);
  simspace::app::register_design_command(app, exit_code);
  simspace::app::register_export_command(app);
  simspace::app::register_montecarlo_command(app, exit_code);
  simspace::app::register_report_command(app);
  if (const char* name = unknown_command(app, argc, argv)) {
    fmt::print(stderr, "simspace: error: unknown command '{}': expected one of {} (simspace --help)\n",
               std::string_view(name).substr(0, 80), command_names(app));
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other command-line error is bad input.
    if (e.get_exit_code() == 0) return app.exit(e);
    const bool command = argc > 1 && argv[1][0] != '-';
    fmt::print(stderr, "simspace: error: {} (simspace {}--help)\n", e.what(),
               command ? std::string(argv[1]) + " " : std::string());
    return 2;
  } catch (const simspace::InputError& e) {
    fmt::print(stderr, "simspace: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "simspace: error: {}\n", e.what());
    return 1;
  }
  return exit_code;
}
