#pragma once
/// Writers for the results of a run: the trajectory as CSV (units in the header) and a JSON
/// summary (events with their states, maxima, burnout states, final orbit, propellant left,
/// wall time and right-hand-side evaluations).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "simspace/io/range_safety_outputs.hpp"
#include "simspace/safety/range_safety.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/sim/run.hpp"

namespace simspace::io {

/// Writes the trajectory: a header row "name [unit]" per column, in its written unit (with a
/// `phase` column after the time), then one row per sample, each stored SI value converted to
/// the written unit (ColumnInfo::written); numbers with 10 significant digits, NaN as empty.
/// `extra` columns (one value per row each, e.g. the IIP columns) follow the trajectory's own.
void write_trajectory_csv(const sim::Trajectory& trajectory, std::ostream& out,
                          std::span<const ExtraColumn> extra = {});

/// The JSON summary of a run (summary.json); trajectory values in their written units (key
/// suffixes and "unit" fields name them). With `safety`, the run's range-safety pass: its
/// `impacts` array and `range_safety` object too.
nlohmann::json run_summary(const sim::MissionConfig& mission, const sim::RunResult& result,
                           const safety::RangeSafetyResult* safety = nullptr);

/// The text of `j` as the outputs write it: indented by 2, and never failing (a string that is
/// not UTF-8, which the loaders refuse, would be written with U+FFFD in place of bad bytes).
std::string json_text(const nlohmann::json& j);

/// Files written by write_run_outputs.
struct OutputFiles {
  std::filesystem::path trajectory;  ///< trajectory.csv, or trajectory.partial.csv after a failure
  std::filesystem::path summary;     ///< summary.json
  /// impacts.csv, ground_track.geojson, ground_track.kml, when a range-safety pass was given.
  std::vector<std::filesystem::path> range_safety;
};

/// Creates `dir` if needed and checks that files can be written into it, before anything is
/// flown: InputError naming `option` (the command-line option that gave it, e.g. "-o") and the
/// folder otherwise.
void prepare_output_dir(const std::filesystem::path& dir, const std::string& option);

/// Writes trajectory.csv and summary.json into `dir` (created if needed), each through a
/// temporary file renamed at the end, so an interrupted write never leaves a file that looks
/// complete (a failed write removes its temporary file). A run that failed numerically writes
/// trajectory.partial.csv instead, and its summary says "status": "failed".
/// With `safety` (the run's range-safety pass, safety/range_safety.hpp): the IIP columns in
/// the trajectory, an `impacts` array in the summary, and impacts.csv (when parts were flown),
/// ground_track.geojson and ground_track.kml (when `ground_track`) beside them.
OutputFiles write_run_outputs(const std::filesystem::path& dir, const sim::MissionConfig& mission,
                              const sim::RunResult& result,
                              const safety::RangeSafetyResult* safety = nullptr,
                              bool ground_track = true);

}  // namespace simspace::io
