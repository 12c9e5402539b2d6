#pragma once
/// The subcommands of the `simspace` program. Each registers its options on the parent
/// application and runs from its callback; errors propagate as exceptions to main, which turns
/// them into a message and an exit status.

#include <CLI/CLI.hpp>

namespace simspace::app {

/// `simspace env`: evaluates atmosphere and gravity models at a list of altitudes.
void register_env_command(CLI::App& app);

/// `simspace run`, `plan` and `check`: mission files. `exit_code` receives the status of a run
/// (non-zero when it failed numerically).
void register_mission_commands(CLI::App& app, int& exit_code);

/// `simspace export-dml VEHICLE -o DIR`: the vehicle's aerodynamic models and mass properties
/// as DAVE-ML files, with a vehicle file that reads them back.
void register_export_command(CLI::App& app);
/// `simspace optimize`: levels 1 and 2 of the optimisation hierarchy. `exit_code` is 1 when the
/// optimisation did not converge or a staging problem has no solution.
void register_optimize_command(CLI::App& app, int& exit_code);

}  // namespace simspace::app
