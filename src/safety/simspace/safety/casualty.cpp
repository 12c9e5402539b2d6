#include "simspace/safety/casualty.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::safety {
namespace {

constexpr double k_deg = std::numbers::pi / 180.0;
/// Relative tolerance on the spacing of grid coordinates (and for telling them apart).
constexpr double k_spacing_tol = 1e-6;

/// Strata per axis of the dispersion rule (see casualty.hpp).
constexpr std::size_t k_strata = 32;

/// The standard normal quantile of p in (0, 1), by bisection on the CDF 0.5 erfc(-x / sqrt 2)
/// (to 2^-60 of the bracket [-12, 12]; used once, to build the rule's nodes).
double normal_quantile(double p) {
  double lo = -12.0, hi = 12.0;
  for (int i = 0; i < 64; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::numbers::sqrt2) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The nodes of the equal-probability rule: the quantiles (k + 1/2) / k_strata.
const std::array<double, k_strata>& stratum_nodes() {
  static const std::array<double, k_strata> nodes = [] {
    std::array<double, k_strata> out{};
    for (std::size_t k = 0; k < k_strata; ++k) {
      out[k] = normal_quantile((static_cast<double>(k) + 0.5) / static_cast<double>(k_strata));
    }
    return out;
  }();
  return nodes;
}

/// The distinct values of `v` sorted, merging those within k_spacing_tol of the spread.
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const double tol = k_spacing_tol * std::max(1e-9, v.back() - v.front());
  std::vector<double> out;
  for (double x : v) {
    if (out.empty() || x - out.back() > tol) out.push_back(x);
  }
  return out;
}

/// Whether `values` (sorted, at least 2) are evenly spaced.
bool evenly_spaced(const std::vector<double>& values) {
  const double step = (values.back() - values.front()) / static_cast<double>(values.size() - 1);
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (std::abs(values[i] - values[i - 1] - step) > k_spacing_tol * step + 1e-12) return false;
  }
  return true;
}

std::size_t index_of(const std::vector<double>& values, double x) {
  const auto it = std::lower_bound(values.begin(), values.end(),
                                   x - k_spacing_tol * (values.back() - values.front()));
  return static_cast<std::size_t>(it - values.begin());
}

std::optional<PopulationFault> check_values(const std::vector<PopulationPoint>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PopulationPoint& p = points[i];
    if (!std::isfinite(p.people_per_m2) || p.people_per_m2 < 0.0) {
      return PopulationFault{i, fmt::format("a population density must be finite and >= 0, got "
                                            "{:g} per km^2",
                                            p.people_per_m2 * 1e6)};
    }
    if (!std::isfinite(p.centre.lat_rad) || std::abs(p.centre.lat_rad) > std::numbers::pi / 2 ||
        !std::isfinite(p.centre.lon_rad)) {
      return PopulationFault{i, "a cell's latitude must be within [-90 deg, 90 deg] and its "
                                "longitude finite"};
    }
  }
  return std::nullopt;
}

}  // namespace

double casualty_area_m2(double debris_area_m2) {
  const double root = std::sqrt(k_person_area_m2) + std::sqrt(std::max(0.0, debris_area_m2));
  return root * root;
}

namespace {

/// The grid the points fill: its distinct latitudes and longitudes and each point's cell
/// (i * lon.size() + j).
struct GridIndex {
  std::vector<double> lat, lon;
  std::vector<std::size_t> cell;
};

/// The index of `points`, or the first fault that keeps them from filling a regular grid.
GridIndex index_points(const std::vector<PopulationPoint>& points,
                       std::optional<PopulationFault>& fault) {
  GridIndex g;
  if ((fault = check_values(points))) return g;
  std::vector<double> lats, lons;
  for (const PopulationPoint& p : points) {
    lats.push_back(p.centre.lat_rad);
    lons.push_back(p.centre.lon_rad);
  }
  g.lat = distinct(lats);
  g.lon = distinct(lons);
  if (g.lat.size() < 2 || g.lon.size() < 2) {
    fault = PopulationFault{0, "a population grid needs at least two latitudes and two "
                               "longitudes (its cells' size follows from their spacing)"};
    return g;
  }
  if (!evenly_spaced(g.lat) || !evenly_spaced(g.lon)) {
    fault = PopulationFault{0, fmt::format("the grid's {} are not evenly spaced",
                                           evenly_spaced(g.lat) ? "longitudes" : "latitudes")};
    return g;
  }
  std::vector<int> seen(g.lat.size() * g.lon.size(), -1);
  for (std::size_t k = 0; k < points.size(); ++k) {
    g.cell.push_back(index_of(g.lat, lats[k]) * g.lon.size() + index_of(g.lon, lons[k]));
    if (seen[g.cell[k]] >= 0) {
      fault = PopulationFault{k, fmt::format("this cell repeats point {}", seen[g.cell[k]] + 1)};
      return g;
    }
    seen[g.cell[k]] = static_cast<int>(k);
  }
  const auto hole = std::find(seen.begin(), seen.end(), -1);
  if (hole != seen.end()) {
    const auto cell = static_cast<std::size_t>(hole - seen.begin());
    fault = PopulationFault{points.size(),
                            fmt::format("the grid has a hole: no cell at latitude {:g} deg, "
                                        "longitude {:g} deg",
                                        g.lat[cell / g.lon.size()] / k_deg,
                                        g.lon[cell % g.lon.size()] / k_deg)};
  }
  return g;
}

}  // namespace

std::optional<PopulationFault> PopulationGrid::check(const std::vector<PopulationPoint>& points) {
  std::optional<PopulationFault> fault;
  (void)index_points(points, fault);
  return fault;
}

PopulationGrid::PopulationGrid(const std::vector<PopulationPoint>& points) {
  std::optional<PopulationFault> fault;
  const GridIndex g = index_points(points, fault);
  if (fault) throw InputError(fmt::format("[{}]", fault->point), fault->message);
  n_lat_ = g.lat.size();
  n_lon_ = g.lon.size();
  lat0_rad_ = g.lat.front();
  lon0_rad_ = g.lon.front();
  dlat_rad_ = (g.lat.back() - g.lat.front()) / static_cast<double>(n_lat_ - 1);
  dlon_rad_ = (g.lon.back() - g.lon.front()) / static_cast<double>(n_lon_ - 1);
  density_.assign(n_lat_ * n_lon_, 0.0);
  for (std::size_t k = 0; k < points.size(); ++k) density_[g.cell[k]] = points[k].people_per_m2;
}

std::optional<std::size_t> PopulationGrid::cell_of(const GeoPoint& p) const {
  const double i = std::round((p.lat_rad - lat0_rad_) / dlat_rad_);
  const double d_lon = std::remainder(p.lon_rad - lon0_rad_, 2.0 * std::numbers::pi);
  const double j = std::round(d_lon / dlon_rad_);
  if (!(i >= 0.0 && i < static_cast<double>(n_lat_) && j >= 0.0 &&
        j < static_cast<double>(n_lon_))) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(i) * n_lon_ + static_cast<std::size_t>(j);
}

bool PopulationGrid::covers(const GeoPoint& p) const { return cell_of(p).has_value(); }

bool PopulationGrid::far_from(const GeoPoint& p, double radius_m) const {
  const double d_lat = radius_m / constants::k_earth_mean_radius_m;
  const double lat_lo = lat0_rad_ - 0.5 * dlat_rad_;
  const double lat_hi = lat0_rad_ + (static_cast<double>(n_lat_) - 0.5) * dlat_rad_;
  if (p.lat_rad + d_lat < lat_lo || p.lat_rad - d_lat > lat_hi) return true;
  const double cos_lat = std::cos(std::max(std::abs(p.lat_rad) + d_lat, 0.0));
  if (cos_lat < 0.05) return false;  // near a pole every longitude is close
  const double d_lon = d_lat / cos_lat;
  const double from_west = std::remainder(p.lon_rad - (lon0_rad_ - 0.5 * dlon_rad_),
                                          2.0 * std::numbers::pi);
  const double width = static_cast<double>(n_lon_) * dlon_rad_;
  return from_west + d_lon < 0.0 || from_west - d_lon > width;
}

double PopulationGrid::density_at(const GeoPoint& p) const {
  const std::optional<std::size_t> cell = cell_of(p);
  return cell ? density_[*cell] : 0.0;
}

double mean_density_per_m2(const PopulationGrid& grid, const GeoPoint& centre,
                           const ImpactDispersion& d) {
  if (d.sigma_along_m <= 0.0 && d.sigma_cross_m <= 0.0) return grid.density_at(centre);
  // Every node lies within |u|max sqrt(2) max(sigma) of the centre: none on the grid, none to
  // sum (most of an IIP trace, far out at sea, ends here).
  const std::array<double, k_strata>& node = stratum_nodes();
  const double reach_m = std::abs(node.front()) * std::numbers::sqrt2 *
                         std::max(d.sigma_along_m, d.sigma_cross_m);
  if (grid.far_from(centre, reach_m * (1.0 + 1e-3))) return 0.0;
  const double r = constants::k_earth_mean_radius_m;
  const double cb = std::cos(d.bearing_rad), sb = std::sin(d.bearing_rad);
  const double cos_lat = std::max(1e-6, std::cos(centre.lat_rad));
  double sum = 0.0;
  for (const double u_along : node) {
    for (const double u_cross : node) {
      const double along = u_along * d.sigma_along_m;
      const double cross = u_cross * d.sigma_cross_m;
      const double north = along * cb - cross * sb;
      const double east = along * sb + cross * cb;
      sum += grid.density_at({centre.lat_rad + north / r, centre.lon_rad + east / (r * cos_lat)});
    }
  }
  return sum / static_cast<double>(k_strata * k_strata);
}

namespace {

/// The time [s] each trace sample stands for: half the gaps to its neighbours.
std::vector<double> sample_spans_s(std::span<const TraceSample> trace) {
  std::vector<double> dt(trace.size(), 0.0);
  for (std::size_t i = 0; i + 1 < trace.size(); ++i) {
    const double half = 0.5 * (trace[i + 1].t_s - trace[i].t_s);
    dt[i] += half;
    dt[i + 1] += half;
  }
  return dt;
}

void add_failure(const PopulationGrid& grid, std::span<const TraceSample> trace,
                 const FailureModel& f, CasualtyReport& r) {
  const std::vector<double> dt = sample_spans_s(trace);
  const double span_s = trace.empty() ? 0.0 : trace.back().t_s - trace.front().t_s;
  const ImpactDispersion d{f.sigma_m, f.sigma_m, 0.0};
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const double ec =
        trace[i].exists ? f.casualty_area_m2 * mean_density_per_m2(grid, trace[i].iip, d) : 0.0;
    r.failure_conditional.push_back(ec);
    if (span_s > 0.0) r.failure_expected += f.probability * dt[i] / span_s * ec;
  }
}

}  // namespace

CasualtyReport expected_casualties(const PopulationGrid& grid,
                                   std::span<const DebrisImpact> impacts,
                                   std::span<const TraceSample> trace,
                                   const std::optional<FailureModel>& failure) {
  CasualtyReport r;
  for (const DebrisImpact& i : impacts) {
    const double rho = mean_density_per_m2(grid, i.point, i.dispersion);
    r.parts.push_back({i.part, i.casualty_area_m2, rho, i.casualty_area_m2 * rho,
                       grid.covers(i.point)});
    r.total += r.parts.back().expected;
  }
  if (failure) add_failure(grid, trace, *failure, r);
  r.total += r.failure_expected;
  return r;
}

}  // namespace simspace::safety
