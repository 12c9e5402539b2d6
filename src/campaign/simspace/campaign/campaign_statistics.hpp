#pragma once
/// The results of a campaign (docs/montecarlo.md, "statistics.json"): the summary of every
/// input and output, the fraction of samples outside each limit with its Wilson interval, the
/// covariance ellipses of the named pairs and of every part's impact point. A function of the
/// rows in sample order only: the same bytes for any number of threads or ranks, resumed or
/// not. Timings and hosts go to summary.json.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "simspace/campaign/campaign.hpp"
#include "simspace/campaign/samples_file.hpp"
#include "simspace/montecarlo/ellipse.hpp"

namespace simspace::campaign {

/// The normal quantile of the limits' confidence intervals: 95 % two-sided.
inline constexpr double k_limit_confidence = 0.95;
inline constexpr double k_limit_z = 1.959963984540054;

/// statistics.json.
nlohmann::json campaign_statistics(const Campaign& campaign, const SampleRows& rows);

/// A part's impact ellipse in metres east (x) and north (y) of the mean impact point, and that
/// point [rad]: each impact (lat, lon) is mapped to the plane tangent at the mean by
/// east = dlon N cos(lat0), north = dlat M, with the WGS-84 radii of curvature
/// N = a / sqrt(1 - e^2 sin^2 lat0) and M = a (1 - e^2) / (1 - e^2 sin^2 lat0)^(3/2) (within
/// a few metres for dispersions of tens of kilometres).
struct ImpactEllipse {
  std::string part;
  double latitude_rad = 0.0;   ///< mean impact latitude
  double longitude_rad = 0.0;  ///< mean impact longitude
  montecarlo::CovarianceEllipse ellipse;  ///< in m east / north
};

/// The impact ellipse of every part of the campaign.
std::vector<ImpactEllipse> impact_ellipses(const Campaign& campaign, const SampleRows& rows);

/// impact_ellipses.geojson: one Polygon feature (lon, lat in degrees, 72 points) per part and
/// level, properties part, sigma, probability, semi-axes in km.
nlohmann::json impact_ellipses_geojson(const std::vector<ImpactEllipse>& ellipses);

/// The printed table of statistics.json: per output its unit, mean, sd, min, the percentiles,
/// max; then each limit's fraction and interval.
std::string statistics_table(const nlohmann::json& statistics);

}  // namespace simspace::campaign
