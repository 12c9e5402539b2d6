#pragma once
/// The output folder of a Monte Carlo campaign (`simspace montecarlo`, docs/montecarlo.md:
/// statistics.json, samples.csv, summary.json, and when written impact_ellipses.geojson),
/// gathered into the data the report's Monte Carlo section shows.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace simspace::report {

/// Most samples a report's scatter plots and impact maps show: a campaign of more samples is
/// thinned to every n-th sample by index, n = ceil(samples / k_max_shown_samples); the samples
/// that are not `ok` are all kept as long as they are no more than k_max_shown_samples.
inline constexpr std::size_t k_max_shown_samples = 2000;

/// Most bins of an output's histogram (Rice's rule, ceil(2 n^(1/3)), from 5 up to this).
inline constexpr std::size_t k_max_histogram_bins = 60;

/// True when `dir` holds a campaign's statistics.json.
bool is_campaign_folder(const std::filesystem::path& dir);

/// The report's data from a campaign's folder: `montecarlo` holds `statistics`
/// (statistics.json as written), `seed` (its seed as text), `summary` (summary.json: wall time,
/// samples per second, ranks), `samples` (the outputs' values per column in their written units,
/// with each shown sample's index and status, thinned as k_max_shown_samples says: `rows`, `shown`,
/// `stride`), `histograms` (per output, from every sample: first bin's lower edge, bin width,
/// counts) and `impact_ellipses` (impact_ellipses.geojson) when present. InputError naming the file
/// when one cannot be read, is not JSON, or statistics.json lacks its counts and outputs.
nlohmann::json read_campaign_folder(const std::filesystem::path& dir);

}  // namespace simspace::report
