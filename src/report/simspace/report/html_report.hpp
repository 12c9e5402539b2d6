#pragma once
/// report.html: one self-contained page (docs/report.md) with the mission summary, plots against
/// time with the phase events marked, the altitude against downrange, the ground track, IIP
/// trace and impacts on a world map, the final orbit, and an optimisation's convergence; or a
/// Monte Carlo campaign's histograms, statistics, covariance ellipses and impact ellipses.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace simspace::report {

/// The page for `data` (read_run_folder): the libraries, the land map and `data` inlined, so
/// that it opens from disk with no network.
std::string report_html(const nlohmann::json& data);

/// Reads the folder `dir` and writes `dir`/report.html (through a temporary file); returns its
/// path. InputError as read_run_folder, or when the page cannot be written.
std::filesystem::path write_report(const std::filesystem::path& dir);

}  // namespace simspace::report
