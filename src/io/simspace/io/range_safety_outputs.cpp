#include "simspace/io/range_safety_outputs.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <functional>

#include "simspace/core/constants.hpp"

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
  return {{"type", "FeatureCollection"}, {"features", features}};
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_ground_track_kml(const sim::MissionConfig& mission, const sim::Trajectory& trajectory,
                            const safety::RangeSafetyResult& rs, std::ostream& out) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
      << "<name>" << xml_escaped(mission.name) << "</name>\n"
      << "<Style id=\"track\"><LineStyle><color>ff00ffff</color><width>2</width></LineStyle>"
         "</Style>\n"
      << "<Style id=\"iip\"><LineStyle><color>ff0000ff</color><width>2</width></LineStyle>"
         "</Style>\n";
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
  out << "</Document>\n</kml>\n";
}

}  // namespace simspace::io
