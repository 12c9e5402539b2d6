#include "simspace/campaign/campaign_statistics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "simspace/core/constants.hpp"
#include "simspace/montecarlo/statistics.hpp"

namespace simspace::campaign {
namespace {

using nlohmann::json;
constexpr int k_polygon_points = 72;

/// Column k of the outputs (or inputs), in sample order.
std::vector<double> column(const SampleRows& rows, std::size_t k, bool inputs) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& [index, r] : rows) out.push_back(inputs ? r.inputs.at(k) : r.outputs.at(k));
  return out;
}

/// A double, or null when it is not finite (JSON has no NaN).
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json summary_json(const montecarlo::Summary& s) {
  json p = json::object();
  for (std::size_t i = 0; i < s.percentiles.size(); ++i) {
    p[montecarlo::k_percentile_labels[i]] = number(s.percentiles[i]);
  }
  return {{"count", s.count}, {"mean", number(s.mean)}, {"sd", number(s.sd)},
          {"min", number(s.min)}, {"max", number(s.max)}, {"percentiles", p}};
}

json distribution_json(const Dispersion& d) {
  const montecarlo::Distribution& x = d.distribution;
  const double u = d.unit.si;
  json j = {{"kind", montecarlo::to_string(x.kind)}};
  if (x.kind != montecarlo::Distribution::Kind::uniform) {
    j["mean_offset"] = x.mean / u;
    j["sd"] = x.sd / u;
  }
  if (x.kind != montecarlo::Distribution::Kind::normal) {
    j["min_offset"] = x.min / u;
    j["max_offset"] = x.max / u;
  }
  return j;
}

json limit_json(const Output& o, std::size_t k, const SampleRows& rows) {
  std::size_t outside = 0;
  for (const auto& [index, r] : rows) {
    const double v = r.outputs[k] * o.unit.si;
    const bool bad = !std::isfinite(v) || (o.limit->at_most ? v > o.limit->value_si
                                                            : v < o.limit->value_si);
    outside += bad ? 1 : 0;
  }
  const montecarlo::Interval ci = montecarlo::wilson_interval(outside, rows.size(), k_limit_z);
  return {{"output", o.name},
          {o.limit->at_most ? "at_most" : "at_least", o.limit->value_si / o.unit.si},
          {"unit", o.unit.text},
          {"samples", rows.size()},
          {"outside", outside},
          {"fraction", rows.empty() ? 0.0 : static_cast<double>(outside) / static_cast<double>(rows.size())},
          {"confidence", k_limit_confidence},
          {"interval", {ci.lower, ci.upper}}};
}

json ellipse_json(const montecarlo::CovarianceEllipse& e, const std::string& unit) {
  json levels = json::array();
  for (const montecarlo::EllipseLevel& l : e.levels) {
    levels.push_back({{"sigma", l.sigma}, {"probability", l.probability},
                      {"chi_square", l.chi_square}, {"semi_major", l.semi_major},
                      {"semi_minor", l.semi_minor}, {"inside_fraction", l.inside_fraction}});
  }
  return {{"count", e.count},
          {"unit", unit},
          {"mean", {e.mean.x(), e.mean.y()}},
          {"covariance", {{e.covariance(0, 0), e.covariance(0, 1)},
                          {e.covariance(1, 0), e.covariance(1, 1)}}},
          {"orientation_deg", e.orientation_rad / constants::k_deg},
          {"levels", levels}};
}

std::size_t output_named(const Campaign& c, const std::string& name) {
  for (std::size_t k = 0; k < c.outputs.size(); ++k) {
    if (c.outputs[k].name == name) return k;
  }
  return c.outputs.size();
}

/// The WGS-84 radii of curvature (N, M) at latitude `lat_rad`.
std::pair<double, double> radii(double lat_rad) {
  namespace w = constants::wgs84;
  const double s = std::sin(lat_rad);
  const double d = 1.0 - w::k_e2 * s * s;
  return {w::k_a_m / std::sqrt(d), w::k_a_m * (1.0 - w::k_e2) / (d * std::sqrt(d))};
}

double wrapped(double angle_rad) { return std::remainder(angle_rad, 2.0 * std::numbers::pi); }

ImpactEllipse impact_ellipse(const Campaign& c, const SampleRows& rows, const std::string& part) {
  const std::vector<double> lat = column(rows, output_named(c, "impact." + part + ".latitude"), false);
  const std::vector<double> lon = column(rows, output_named(c, "impact." + part + ".longitude"), false);
  ImpactEllipse ie;
  ie.part = part;
  double lon_ref = std::nan("");
  std::vector<double> dlat;
  std::vector<double> dlon;
  for (std::size_t i = 0; i < lat.size(); ++i) {
    if (!std::isfinite(lat[i]) || !std::isfinite(lon[i])) continue;
    if (!std::isfinite(lon_ref)) lon_ref = lon[i] * constants::k_deg;
    dlat.push_back(lat[i] * constants::k_deg);
    dlon.push_back(wrapped(lon[i] * constants::k_deg - lon_ref));
  }
  if (dlat.empty()) return ie;
  const montecarlo::Summary sl = montecarlo::summarise(dlat);
  const montecarlo::Summary so = montecarlo::summarise(dlon);
  ie.latitude_rad = sl.mean;
  ie.longitude_rad = wrapped(lon_ref + so.mean);
  const auto [n, m] = radii(ie.latitude_rad);
  std::vector<double> east;
  std::vector<double> north;
  for (std::size_t i = 0; i < dlat.size(); ++i) {
    east.push_back((dlon[i] - so.mean) * n * std::cos(ie.latitude_rad));
    north.push_back((dlat[i] - sl.mean) * m);
  }
  ie.ellipse = montecarlo::covariance_ellipse(east, north);
  return ie;
}

json inputs_json(const Campaign& c, const SampleRows& rows) {
  json inputs = json::array();
  for (std::size_t j = 0; j < c.dispersions.size(); ++j) {
    const Dispersion& d = c.dispersions[j];
    inputs.push_back({{"name", d.name}, {"key", d.key}, {"unit", d.unit.text},
                      {"nominal", d.nominal_si / d.unit.si}, {"distribution", distribution_json(d)},
                      {"statistics", summary_json(montecarlo::summarise(column(rows, j, true)))}});
  }
  return inputs;
}

json outputs_json(const Campaign& c, const SampleRows& rows) {
  json outputs = json::array();
  for (std::size_t k = 0; k < c.outputs.size(); ++k) {
    const Output& o = c.outputs[k];
    outputs.push_back({{"name", o.name}, {"unit", o.unit.text},
                       {"nominal", number(c.nominal_outputs.at(k))},
                       {"statistics", summary_json(montecarlo::summarise(column(rows, k, false)))}});
  }
  return outputs;
}

}  // namespace

std::vector<ImpactEllipse> impact_ellipses(const Campaign& c, const SampleRows& rows) {
  std::vector<ImpactEllipse> out;
  for (const std::string& part : c.impact_parts) out.push_back(impact_ellipse(c, rows, part));
  return out;
}

json campaign_statistics(const Campaign& c, const SampleRows& rows) {
  json status = json::object();
  for (SampleStatus s : {SampleStatus::ok, SampleStatus::limit_violated, SampleStatus::incomplete,
                         SampleStatus::failed}) {
    status[to_string(s)] = 0;
  }
  for (const auto& [index, r] : rows) status[to_string(r.status)] = status[to_string(r.status)].get<int>() + 1;
  json limits = json::array();
  for (std::size_t k = 0; k < c.outputs.size(); ++k) {
    if (c.outputs[k].limit) limits.push_back(limit_json(c.outputs[k], k, rows));
  }
  json ellipses = json::array();
  for (const EllipsePair& p : c.ellipses) {
    json e = ellipse_json(montecarlo::covariance_ellipse(column(rows, p.x, false), column(rows, p.y, false)),
                          c.outputs[p.x].unit.text + ", " + c.outputs[p.y].unit.text);
    e["name"] = p.name;
    e["x"] = c.outputs[p.x].name;
    e["y"] = c.outputs[p.y].name;
    ellipses.push_back(e);
  }
  json impacts = json::array();
  for (const ImpactEllipse& ie : impact_ellipses(c, rows)) {
    json e = ellipse_json(ie.ellipse, "m east, m north");
    e["part"] = ie.part;
    e["mean_latitude_deg"] = ie.latitude_rad / constants::k_deg;
    e["mean_longitude_deg"] = ie.longitude_rad / constants::k_deg;
    impacts.push_back(e);
  }
  return {{"samples", rows.size()},       {"seed", c.seed},
          {"nominal_status", c.nominal_status}, {"status", status},
          {"inputs", inputs_json(c, rows)}, {"outputs", outputs_json(c, rows)},
          {"limits", limits},             {"ellipses", ellipses},
          {"impact_ellipses", impacts}};
}

json impact_ellipses_geojson(const std::vector<ImpactEllipse>& ellipses) {
  json features = json::array();
  for (const ImpactEllipse& ie : ellipses) {
    if (ie.ellipse.count == 0) continue;
    const auto [n, m] = radii(ie.latitude_rad);
    for (const montecarlo::EllipseLevel& l : ie.ellipse.levels) {
      json ring = json::array();
      for (const Eigen::Vector2d& p : ie.ellipse.boundary(l, k_polygon_points)) {
        const double lat = ie.latitude_rad + p.y() / m;
        const double lon = wrapped(ie.longitude_rad + p.x() / (n * std::cos(ie.latitude_rad)));
        ring.push_back({lon / constants::k_deg, lat / constants::k_deg});
      }
      features.push_back(
          {{"type", "Feature"},
           {"geometry", {{"type", "Polygon"}, {"coordinates", json::array({ring})}}},
           {"properties", {{"part", ie.part}, {"sigma", l.sigma}, {"probability", l.probability},
                           {"semi_major_km", l.semi_major / 1000.0},
                           {"semi_minor_km", l.semi_minor / 1000.0}}}});
    }
  }
  return {{"type", "FeatureCollection"}, {"features", features}};
}

std::string statistics_table(const json& s) {
  std::string out = fmt::format("{:<28} {:>8} {:>13} {:>12} {:>13} {:>13} {:>13} {:>13} {:>13}\n",
                                "output", "unit", "mean", "sd", "min", "0.135 %", "50 %",
                                "99.865 %", "max");
  const auto cell = [](const json& v) {
    return v.is_number() ? fmt::format("{:>13.6g}", v.get<double>()) : fmt::format("{:>13}", "-");
  };
  for (const json* list : {&s["inputs"], &s["outputs"]}) {
    for (const json& o : *list) {
      const json& st = o["statistics"];
      out += fmt::format("{:<28.28} {:>8.8} {} {:>12.4g} {} {} {} {} {}\n", o["name"].get<std::string>(),
                         o["unit"].get<std::string>(), cell(st["mean"]),
                         st["sd"].is_number() ? st["sd"].get<double>() : 0.0, cell(st["min"]),
                         cell(st["percentiles"]["0.135"]), cell(st["percentiles"]["50"]),
                         cell(st["percentiles"]["99.865"]), cell(st["max"]));
    }
  }
  for (const json& l : s["limits"]) {
    out += fmt::format("limit {}: {} of {} samples outside ({:.4g} %, 95 % interval {:.4g}-{:.4g} %)\n",
                       l["output"].get<std::string>(), l["outside"].get<std::size_t>(),
                       l["samples"].get<std::size_t>(), 100.0 * l["fraction"].get<double>(),
                       100.0 * l["interval"][0].get<double>(), 100.0 * l["interval"][1].get<double>());
  }
  return out;
}

}  // namespace simspace::campaign
