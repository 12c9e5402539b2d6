/// The `simspace` program: a thin shell over the libraries. Exit status: 0 success, 1 a run
/// that failed numerically, 2 bad input (the message names file, line and key).

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "commands.hpp"
#include "simspace/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"simspace: simulation and optimisation of launch-vehicle ascent"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "simspace 0.1.0");
  int exit_code = 0;
  simspace::app::register_env_command(app);
  simspace::app::register_mission_commands(app, exit_code);
  simspace::app::register_optimize_command(app, exit_code);
  simspace::app::register_export_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const simspace::InputError& e) {
    fmt::print(stderr, "simspace: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "simspace: error: {}\n", e.what());
    return 1;
  }
  return exit_code;
}
