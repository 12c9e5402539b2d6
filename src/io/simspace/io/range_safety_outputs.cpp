#include "simspace/io/range_safety_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "simspace/core/constants.hpp"
#include "simspace/core/text.hpp"

namespace simspace::io {
namespace {

using constants::k_deg;
using safety::IipSample;
using safety::ImpactPoint;

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string cell(double v) {
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string();
}

/// The four IIP columns of one trace called `prefix` ("iip_vacuum").
void add_trace_columns(const std::vector<IipSample>& trace, const std::string& prefix,
                       std::vector<ExtraColumn>& out) {
  if (trace.empty()) return;
  using Field = std::function<double(const ImpactPoint&)>;
  const struct {
    const char* name;
    const char* unit;
    double unit_si;
    Field field;
  } fields[] = {
      {"latitude", "deg", k_deg, [](const ImpactPoint& p) { return p.latitude_rad; }},
      {"longitude", "deg", k_deg, [](const ImpactPoint& p) { return p.longitude_rad; }},
      {"time_of_flight", "s", 1.0, [](const ImpactPoint& p) { return p.time_of_flight_s; }},
      {"range", "m", 1.0, [](const ImpactPoint& p) { return p.range_m; }},
  };
  for (const auto& f : fields) {
    ExtraColumn c{fmt::format("{}_{}", prefix, f.name), f.unit, f.unit_si, {}};
    c.values_si.reserve(trace.size());
    for (const IipSample& s : trace) c.values_si.push_back(f.field(s.impact));
    out.push_back(std::move(c));
  }
}

/// The runs of consecutive samples with an impact, as lists of [lon, lat] in degrees.
std::vector<std::vector<std::array<double, 2>>> impact_runs(const std::vector<IipSample>& trace) {
  std::vector<std::vector<std::array<double, 2>>> runs;
  bool open = false;
  for (const IipSample& s : trace) {
    if (!s.impact.exists) {
      open = false;
      continue;
    }
    if (!open) runs.emplace_back();
    open = true;
    runs.back().push_back({s.impact.longitude_rad / k_deg, s.impact.latitude_rad / k_deg});
  }
  std::erase_if(runs, [](const auto& run) { return run.size() < 2; });  // a line needs two
  return runs;
}

/// The ground track as [lon, lat] in degrees.
std::vector<std::array<double, 2>> ground_track(const sim::Trajectory& tr) {
  const std::size_t lat = sim::column_index("latitude"), lon = sim::column_index("longitude");
  std::vector<std::array<double, 2>> out;
  for (const auto& row : tr.rows) {
    if (std::isfinite(row[lat]) && std::isfinite(row[lon])) {
      out.push_back({row[lon] / k_deg, row[lat] / k_deg});
    }
  }
  return out;
}

nlohmann::json part_properties(const safety::PartImpact& p) {
  return {{"part", p.part},
          {"phase", p.phase},
          {"mass_kg", p.mass_kg},
          {"separation_time_s", p.separation_time_s},
          {"impact_time_s", number_or_null(p.impact.impact_time_s)},
          {"impact_speed_m_s", number_or_null(p.impact.speed_m_s)},
          {"flight_path_angle_deg", number_or_null(p.impact.flight_path_angle_rad / k_deg)},
          {"range_m", number_or_null(p.impact.range_m)},
          {"along_range_half_width_m", number_or_null(p.footprint.along_range_half_width_m)},
          {"cross_range_half_width_m", number_or_null(p.footprint.cross_range_half_width_m)}};
}

std::string kml_coordinates(const std::vector<std::array<double, 2>>& points) {
  std::string out;
  for (const auto& p : points) out += fmt::format("{:.8f},{:.8f},0 ", p[0], p[1]);
  return out;
}

void kml_line(std::ostream& out, const std::vector<std::array<double, 2>>& points) {
  out << "<LineString><tessellate>1</tessellate><altitudeMode>clampToGround</altitudeMode>"
      << "<coordinates>" << kml_coordinates(points) << "</coordinates></LineString>\n";
}

}  // namespace

std::vector<ExtraColumn> iip_columns(const safety::RangeSafetyResult& rs) {
  std::vector<ExtraColumn> out;
  add_trace_columns(rs.iip_vacuum, "iip_vacuum", out);
  add_trace_columns(rs.iip_drag, "iip_drag", out);
  if (rs.casualties && !rs.casualties->failure_conditional.empty()) {
    out.push_back({"failure_casualties", "1", 1.0, rs.casualties->failure_conditional});
  }
  return out;
}

void write_impacts_csv(const safety::RangeSafetyResult& rs, std::ostream& out) {
  out << "part,phase,separation_time [s],impact_time [s],latitude [deg],longitude [deg],"
         "impact_speed [m/s],flight_path_angle [deg],range [m],mass [kg],"
         "along_range_half_width [m],cross_range_half_width [m]\n";
  for (const safety::PartImpact& p : rs.impacts) {
    const ImpactPoint& i = p.impact;
    out << p.part << ',' << p.phase << ',' << cell(p.separation_time_s) << ','
        << cell(i.impact_time_s) << ',' << cell(i.latitude_rad / k_deg) << ','
        << cell(i.longitude_rad / k_deg) << ',' << cell(i.speed_m_s) << ','
        << cell(i.flight_path_angle_rad / k_deg) << ',' << cell(i.range_m) << ',' << cell(p.mass_kg)
        << ',' << cell(p.footprint.along_range_half_width_m) << ','
        << cell(p.footprint.cross_range_half_width_m) << '\n';
  }
}

nlohmann::json impacts_json(const safety::RangeSafetyResult& rs) {
  nlohmann::json out = nlohmann::json::array();
  for (const safety::PartImpact& p : rs.impacts) {
    nlohmann::json j = part_properties(p);
    j["lands"] = p.impact.exists;
    j["latitude_deg"] = number_or_null(p.impact.latitude_rad / k_deg);
    j["longitude_deg"] = number_or_null(p.impact.longitude_rad / k_deg);
    j["reference_area_m2"] = p.reference_area_m2;
    out.push_back(std::move(j));
  }
  return out;
}

namespace {

nlohmann::json violation_json(const safety::ZoneViolation& v) {
  return {{"zone", v.zone},          {"kind", v.kind},
          {"what", v.what},          {"t_start_s", number_or_null(v.t_start_s)},
          {"t_end_s", number_or_null(v.t_end_s)}, {"worst_margin_m", number_or_null(v.worst_m)}};
}

nlohmann::json casualties_json(const safety::CasualtyReport& c) {
  nlohmann::json parts = nlohmann::json::array();
  for (const safety::CasualtyReport::Part& p : c.parts) {
    parts.push_back({{"part", p.part},
                     {"casualty_area_m2", p.casualty_area_m2},
                     {"density_per_km2", p.density_per_m2 * 1e6},
                     {"expected_casualties", p.expected},
                     {"inside_population_grid", p.covered}});
  }
  double worst_failure = 0.0;
  for (const double e : c.failure_conditional) worst_failure = std::max(worst_failure, e);
  return {{"parts", parts},
          {"failure_expected_casualties", c.failure_expected},
          {"failure_conditional_max", worst_failure},
          {"expected_casualties", c.total},
          {"limit", c.limit},
          {"within_limit", c.within_limit()}};
}

/// A zone as drawn on the maps: its name, kind, margin and ring ([lon, lat] in degrees,
/// closed).
struct ZoneShape {
  std::string name;
  std::string kind;
  double margin_m = 0.0;
  std::vector<std::array<double, 2>> ring;
};

std::vector<std::array<double, 2>> ring_of(const safety::GeoPolygon& polygon) {
  std::vector<std::array<double, 2>> ring;
  for (const safety::GeoPoint& v : polygon.vertices()) {
    ring.push_back({v.lon_rad / k_deg, v.lat_rad / k_deg});
  }
  return ring;
}

/// A corridor band drawn as the sector from its site between its two azimuths, out to
/// until_range (1,000 km when unlimited), its arc in 1 deg steps.
std::vector<std::array<double, 2>> band_ring(const safety::Corridor& c) {
  const double range_m = std::isfinite(c.until_range_m) ? c.until_range_m : 1.0e6;
  const double width =
      std::remainder(c.azimuth_max_rad - c.azimuth_min_rad, 2.0 * std::numbers::pi);
  const int steps = std::max(1, static_cast<int>(std::ceil(width / k_deg)));
  std::vector<std::array<double, 2>> ring = {{c.site.lon_rad / k_deg, c.site.lat_rad / k_deg}};
  for (int k = 0; k <= steps; ++k) {
    const double azimuth = c.azimuth_min_rad + width * k / steps;
    const safety::GeoPoint p = safety::destination(c.site, azimuth, range_m);
    ring.push_back({p.lon_rad / k_deg, p.lat_rad / k_deg});
  }
  ring.push_back(ring.front());
  return ring;
}

/// Every zone of the pass, corridors (a band as its sector), keep-out zones, drop zones.
std::vector<ZoneShape> zone_shapes(const safety::RangeSafetyResult& rs) {
  const auto margin_of = [&](const std::string& zone) {
    for (const auto& m : rs.zones.margins) {
      if (m.zone == zone) return m.margin_m;
    }
    return std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<ZoneShape> out;
  for (const safety::Corridor& c : rs.zones_checked.corridors) {
    out.push_back({c.name, "corridor", margin_of(c.name),
                   c.polygon ? ring_of(*c.polygon) : band_ring(c)});
  }
  for (const safety::KeepOutZone& z : rs.zones_checked.keep_out) {
    out.push_back({z.name, "keep_out", margin_of(z.name), ring_of(z.polygon)});
  }
  for (const safety::DropZone& z : rs.zones_checked.drop_zones) {
    out.push_back({z.name, "drop_zone", margin_of(z.name), ring_of(z.polygon)});
  }
  return out;
}

/// The zones as GeoJSON Polygon features, their kind and margin in the properties.
void add_zone_features(const safety::RangeSafetyResult& rs, nlohmann::json& features) {
  for (const ZoneShape& z : zone_shapes(rs)) {
    nlohmann::json ring = nlohmann::json::array();
    for (const auto& p : z.ring) ring.push_back({p[0], p[1]});
    features.push_back(
        {{"type", "Feature"},
         {"geometry", {{"type", "Polygon"}, {"coordinates", nlohmann::json::array({ring})}}},
         {"properties",
          {{"name", z.name}, {"kind", z.kind}, {"margin_m", number_or_null(z.margin_m)}}}});
  }
}

/// The zones as KML Placemarks with a Polygon each, outlined, their margin described.
void write_kml_zones(const safety::RangeSafetyResult& rs, std::ostream& out) {
  for (const ZoneShape& z : zone_shapes(rs)) {
    out << "<Placemark><name>" << xml_escaped(z.name) << "</name><description>"
        << xml_escaped(std::isnan(z.margin_m)
                           ? z.kind + ", not checked"
                           : fmt::format("{}, margin {:.3f} km", z.kind, z.margin_m / 1000.0))
        << "</description><styleUrl>#zone</styleUrl><Polygon><outerBoundaryIs><LinearRing>"
        << "<coordinates>" << kml_coordinates(z.ring)
        << "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>\n";
  }
}

}  // namespace

nlohmann::json range_safety_json(const safety::RangeSafetyResult& rs) {
  nlohmann::json zones = nlohmann::json::array();
  for (const auto& m : rs.zones.margins) {
    zones.push_back({{"zone", m.zone}, {"kind", m.kind}, {"margin_m", number_or_null(m.margin_m)}});
  }
  nlohmann::json violations = nlohmann::json::array();
  for (const safety::ZoneViolation& v : rs.zones.violations) violations.push_back(violation_json(v));
  nlohmann::json out = {{"zones", zones}, {"violations", violations}};
  out["casualties"] = rs.casualties ? casualties_json(*rs.casualties) : nlohmann::json();
  return out;
}

std::vector<std::string> range_safety_findings(const safety::RangeSafetyResult& rs) {
  std::vector<std::string> out;
  for (safety::ZoneViolation v : rs.zones.violations) {
    std::replace(v.kind.begin(), v.kind.end(), '_', ' ');  // "keep out", "drop zone"
    if (std::isnan(v.worst_m)) {
      out.push_back(fmt::format("drop zone '{}': part '{}' does not land", v.zone, v.what));
    } else if (v.what == "iip") {
      out.push_back(fmt::format("{} '{}': the IIP is {:.3f} km on the wrong side from t = "
                                "{:.2f} s to {:.2f} s",
                                v.kind, v.zone, -v.worst_m / 1000.0, v.t_start_s, v.t_end_s));
    } else {
      out.push_back(fmt::format("{} '{}': part '{}' lands {:.3f} km on the wrong side (t = "
                                "{:.2f} s)",
                                v.kind, v.zone, v.what, -v.worst_m / 1000.0, v.t_start_s));
    }
  }
  if (rs.casualties && !rs.casualties->within_limit()) {
    out.push_back(fmt::format("expected casualties {:.3g} exceed the limit {:.0e} (14 CFR "
                              "450.101(a)(1))",
                              rs.casualties->total, rs.casualties->limit));
  }
  return out;
}

nlohmann::json ground_track_geojson(const sim::MissionConfig& mission,
                                    const sim::Trajectory& trajectory,
                                    const safety::RangeSafetyResult& rs) {
  nlohmann::json features = nlohmann::json::array();
  nlohmann::json track = nlohmann::json::array();
  for (const auto& p : ground_track(trajectory)) track.push_back({p[0], p[1]});
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "LineString"}, {"coordinates", track}}},
                      {"properties", {{"name", "ground track"}, {"mission", mission.name}}}});
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& run : impact_runs(rs.iip_vacuum)) {
    nlohmann::json line = nlohmann::json::array();
    for (const auto& p : run) line.push_back({p[0], p[1]});
    runs.push_back(std::move(line));
  }
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "MultiLineString"}, {"coordinates", runs}}},
                      {"properties", {{"name", "vacuum IIP trace"}}}});
  for (const safety::PartImpact& p : rs.impacts) {
    if (!p.impact.exists) continue;
    nlohmann::json props = part_properties(p);
    props["name"] = fmt::format("{} impact", p.part);
    features.push_back(
        {{"type", "Feature"},
         {"geometry",
          {{"type", "Point"},
           {"coordinates", {p.impact.longitude_rad / k_deg, p.impact.latitude_rad / k_deg}}}},
         {"properties", props}});
  }
  add_zone_features(rs, features);
  return {{"type", "FeatureCollection"}, {"features", features}};
}

void write_ground_track_kml(const sim::MissionConfig& mission, const sim::Trajectory& trajectory,
                            const safety::RangeSafetyResult& rs, std::ostream& out) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
      << "<name>" << xml_escaped(mission.name) << "</name>\n"
      << "<Style id=\"track\"><LineStyle><color>ff00ffff</color><width>2</width></LineStyle>"
         "</Style>\n"
      << "<Style id=\"iip\"><LineStyle><color>ff0000ff</color><width>2</width></LineStyle>"
         "</Style>\n"
      << "<Style id=\"zone\"><LineStyle><color>ffff00ff</color><width>2</width></LineStyle>"
         "<PolyStyle><color>40ff00ff</color></PolyStyle></Style>\n";
  out << "<Placemark><name>ground track</name><styleUrl>#track</styleUrl>\n";
  kml_line(out, ground_track(trajectory));
  out << "</Placemark>\n<Placemark><name>vacuum IIP trace</name><styleUrl>#iip</styleUrl>\n"
      << "<MultiGeometry>\n";
  for (const auto& run : impact_runs(rs.iip_vacuum)) kml_line(out, run);
  out << "</MultiGeometry></Placemark>\n";
  for (const safety::PartImpact& p : rs.impacts) {
    if (!p.impact.exists) continue;
    out << "<Placemark><name>" << xml_escaped(p.part + " impact") << "</name><description>"
        << xml_escaped(fmt::format("separation {:.2f} s, impact {:.2f} s, {:.0f} m/s, range "
                                   "{:.1f} km",
                                   p.separation_time_s, p.impact.impact_time_s, p.impact.speed_m_s,
                                   p.impact.range_m / 1000.0))
        << "</description><Point><coordinates>"
        << fmt::format("{:.8f},{:.8f},0", p.impact.longitude_rad / k_deg,
                       p.impact.latitude_rad / k_deg)
        << "</coordinates></Point></Placemark>\n";
  }
  write_kml_zones(rs, out);
  out << "</Document>\n</kml>\n";
}

}  // namespace simspace::io
