#pragma once
/// The subcommands of the `simspace` program. Each registers its options on the parent
/// application and runs from its callback; errors propagate as exceptions to main, which turns
/// them into a message and an exit status.

#include <CLI/CLI.hpp>
#include "simspace/io/config_node.hpp"

#include <filesystem>
#include <string>

namespace simspace::app {

/// Exit status of a run that was flown but did not complete its mission (docs/outputs.md).
inline constexpr int k_exit_incomplete = 3;

/// `simspace env`: evaluates atmosphere and gravity models at a list of altitudes.
void register_env_command(CLI::App& app);

/// `simspace run`, `plan` and `check`: mission files (check also takes problem files).
/// `exit_code` receives the status of a run: 0 completed, 3 not completed, 1 failed.
void register_mission_commands(CLI::App& app, int& exit_code);

/// `simspace export-dml VEHICLE -o DIR`: the vehicle's aerodynamic models and mass properties
/// as DAVE-ML files, with a vehicle file that reads them back.
void register_export_command(CLI::App& app);
/// `simspace report OUT_DIR`: report.html from a run's or an optimisation's output folder.
void register_report_command(CLI::App& app);

/// `simspace optimize`: levels 1 and 2 of the optimisation hierarchy. `exit_code` is 1 when the
/// optimisation did not converge or a staging problem has no solution.
void register_optimize_command(CLI::App& app, int& exit_code);

/// `simspace design`: requirements to a vehicle and mission, levels 1-3 (cmd_design.cpp).
void register_design_command(CLI::App& app, int& exit_code);

/// True if a file's tree is a requirements file (`target:` and `stages:`).
bool is_requirements(const io::ConfigNode& root);

/// Reads a requirements file (throws InputError for bad input); returns what `simspace check`
/// prints after "ok".
std::string check_requirements(const std::filesystem::path& file);

/// `simspace montecarlo CAMPAIGN -o DIR`: a Monte Carlo campaign of dispersed flights
/// (docs/montecarlo.md). `exit_code` stays 0 when every sample was recorded.
void register_montecarlo_command(CLI::App& app, int& exit_code);

/// Whether the file read as `root` is a problem file (a top-level `staging:` or `mission:` key)
/// rather than a mission file.
bool is_problem(const io::ConfigNode& root);

/// Reads and checks a problem file as `simspace optimize` would (its mission included) without
/// solving it; returns what was checked, e.g. "level 2: 3 design variables, mission m.yaml".
std::string check_problem(const std::filesystem::path& file);

}  // namespace simspace::app
