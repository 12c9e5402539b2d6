#pragma once
/// The output folder of a run (trajectory.csv, summary.json, and when written impacts.csv,
/// ground_track.geojson), of an optimisation (with history.csv) or of a Monte Carlo campaign
/// (campaign_folder.hpp), gathered into the data a report shows.

#include <filesystem>
#include <nlohmann/json.hpp>

namespace simspace::report {

/// Most trajectory rows a report plots: longer trajectories are thinned to every n-th row
/// (the first, the last and each phase's first row always kept).
inline constexpr std::size_t k_max_plotted_rows = 4000;

/// The report's data from the files in `dir`: `summary` (summary.json), `trajectory` (the
/// plotted columns of trajectory.csv in their written units: t, altitude, downrange, speeds,
/// flight-path angles, qbar, axial load factor, mass, angles of attack, Mach; `units`),
/// `ground_track` (ground_track.geojson), `impacts` (impacts.csv rows) and `history`
/// (history.csv columns) when present. A campaign's folder (statistics.json in it) gives
/// read_campaign_folder's data instead. InputError naming the folder when it holds none of
/// trajectory.csv, summary.json and statistics.json, and naming a file that cannot be read.
nlohmann::json read_run_folder(const std::filesystem::path& dir);

}  // namespace simspace::report
