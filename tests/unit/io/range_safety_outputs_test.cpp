// The range-safety writers: GeoJSON in RFC 7946 order (longitude, latitude), well-formed KML
// 2.2, impacts.csv and the IIP columns; and the range_safety: / debris: reader.

#include "simspace/io/range_safety_outputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <pugixml.hpp>
#include <sstream>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/range_safety_loader.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::io {
namespace {

constexpr double k_deg = constants::k_deg;
/// Degrees written with 8 decimals (KML) or as doubles (GeoJSON) and read back.
constexpr double k_written_deg_tol = 1e-7;

/// Two trajectory rows at (lat, lon) = (28.5, -80.6) and (28.6, -80.0) deg, a vacuum IIP trace
/// with an impact at both, and one landed part.
struct Fixture {
  sim::MissionConfig mission;
  sim::Trajectory trajectory;
  safety::RangeSafetyResult rs;

  Fixture() {
    mission.name = "test <mission> & co";
    const std::size_t width = sim::trajectory_columns().size();
    const std::size_t lat = sim::column_index("latitude"), lon = sim::column_index("longitude");
    for (const auto& [la, lo] : {std::pair{28.5, -80.6}, std::pair{28.6, -80.0}}) {
      std::vector<double> row(width, 0.0);
      row[lat] = la * k_deg;
      row[lon] = lo * k_deg;
      trajectory.rows.push_back(row);
      trajectory.phase_of_row.push_back(0);
      safety::ImpactPoint p;
      p.exists = true;
      p.latitude_rad = (la - 0.2) * k_deg;
      p.longitude_rad = (lo + 1.0) * k_deg;
      p.time_of_flight_s = 100.0;
      p.range_m = 5e4;
      rs.iip_vacuum.push_back({0.0, p});
    }
    trajectory.phase_names = {"boost"};
    safety::PartImpact part;
    part.part = "stage1";
    part.phase = "boost";
    part.impact = rs.iip_vacuum.back().impact;
    part.impact.speed_m_s = 80.0;
    part.impact.flight_path_angle_rad = -1.2;
    part.impact.impact_time_s = 300.0;
    rs.impacts.push_back(part);
  }
};

TEST(RangeSafetyOutputs, GeoJsonIsAFeatureCollectionInLongitudeLatitudeOrder) {
  const Fixture f;
  const nlohmann::json parsed =
      nlohmann::json::parse(ground_track_geojson(f.mission, f.trajectory, f.rs).dump());
  EXPECT_EQ(parsed["type"], "FeatureCollection");
  const auto& features = parsed["features"];
  ASSERT_EQ(features.size(), 3u);  // track, IIP trace, one impact
  const auto& track = features[0]["geometry"];
  EXPECT_EQ(track["type"], "LineString");
  EXPECT_NEAR(track["coordinates"][0][0].get<double>(), -80.6, k_written_deg_tol);  // lon
  EXPECT_NEAR(track["coordinates"][0][1].get<double>(), 28.5, k_written_deg_tol);   // lat
  const auto& iip = features[1]["geometry"];
  EXPECT_EQ(iip["type"], "MultiLineString");
  EXPECT_NEAR(iip["coordinates"][0][1][0].get<double>(), -79.0, k_written_deg_tol);
  EXPECT_NEAR(iip["coordinates"][0][1][1].get<double>(), 28.4, k_written_deg_tol);
  const auto& point = features[2];
  EXPECT_EQ(point["geometry"]["type"], "Point");
  EXPECT_NEAR(point["geometry"]["coordinates"][0].get<double>(), -79.0, k_written_deg_tol);
  EXPECT_EQ(point["properties"]["part"], "stage1");
}

TEST(RangeSafetyOutputs, KmlIsWellFormedKml22WithEscapedNames) {
  const Fixture f;
  std::ostringstream out;
  write_ground_track_kml(f.mission, f.trajectory, f.rs, out);
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_string(out.str().c_str());
  ASSERT_TRUE(ok) << ok.description();
  const pugi::xml_node kml = doc.child("kml");
  EXPECT_STREQ(kml.attribute("xmlns").value(), "http://www.opengis.net/kml/2.2");
  const pugi::xml_node document = kml.child("Document");
  EXPECT_STREQ(document.child_value("name"), "test <mission> & co");
  int placemarks = 0;
  for (auto p = document.child("Placemark"); p; p = p.next_sibling("Placemark")) ++placemarks;
  EXPECT_EQ(placemarks, 3);
  const std::string coordinates =
      document.child("Placemark").child("LineString").child_value("coordinates");
  double lon = 0, lat = 0;
  ASSERT_EQ(std::sscanf(coordinates.c_str(), "%lf,%lf", &lon, &lat), 2);
  EXPECT_NEAR(lon, -80.6, k_written_deg_tol);
  EXPECT_NEAR(lat, 28.5, k_written_deg_tol);
}

TEST(RangeSafetyOutputs, ImpactsCsvHasUnitsInItsHeaderAndOneRowPerPart) {
  const Fixture f;
  std::ostringstream out;
  write_impacts_csv(f.rs, out);
  std::istringstream in(out.str());
  std::string header, row, extra;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_NE(header.find("latitude [deg]"), std::string::npos);
  EXPECT_NE(header.find("impact_speed [m/s]"), std::string::npos);
  EXPECT_EQ(row.rfind("stage1,boost,", 0), 0u);
  EXPECT_NE(row.find(",28.4,"), std::string::npos);
  EXPECT_FALSE(std::getline(in, extra));
}

TEST(RangeSafetyOutputs, IipColumnsAreWrittenInDegreesSecondsAndMetres) {
  const Fixture f;
  const auto columns = iip_columns(f.rs);
  ASSERT_EQ(columns.size(), 4u);  // vacuum only: no drag trace
  EXPECT_EQ(columns[0].name, "iip_vacuum_latitude");
  EXPECT_EQ(columns[0].written_unit, "deg");
  EXPECT_NEAR(columns[0].values_si[0] / columns[0].written_unit_si, 28.3, 1e-12);
  EXPECT_EQ(columns[2].name, "iip_vacuum_time_of_flight");
  EXPECT_EQ(columns[3].name, "iip_vacuum_range");
}

TEST(RangeSafetyLoader, ReadsTheSectionAndTheDebrisOfStagesAndItems) {
  const ConfigNode root = parse_config(R"(
vehicle:
  stages:
    - name: s1
      debris: {reference_area: 2 m^2, drag: {mach: [0, 2], cd: [0.8, 1.2]}}
  items:
    - {name: shroud, debris: {drag_coefficient: 1.3}}
range_safety:
  iip: {drag: true}
  impacts: false
)",
                                       "rs.yaml");
  const safety::RangeSafetyConfig c = read_range_safety(root);
  EXPECT_TRUE(c.enabled);
  EXPECT_TRUE(c.iip_vacuum);
  EXPECT_TRUE(c.iip_drag);
  EXPECT_FALSE(c.impacts);
  ASSERT_EQ(c.debris.size(), 2u);
  EXPECT_DOUBLE_EQ(*c.debris.at("s1").reference_area_m2, 2.0);
  EXPECT_DOUBLE_EQ(c.debris.at("s1").drag_coefficient_at(1.0), 1.0);
  EXPECT_DOUBLE_EQ(c.debris_of("shroud").drag_coefficient_at(5.0), 1.3);
  EXPECT_DOUBLE_EQ(c.debris_of("other").drag_coefficient_at(5.0),
                   safety::k_tumbling_drag_coefficient);
  EXPECT_FALSE(read_range_safety(parse_config("name: x\n", "none.yaml")).enabled);
}

TEST(RangeSafetyLoader, ANegativeAreaNamesItsFileLineAndKey) {
  const ConfigNode root = parse_config(
      "vehicle:\n  stages:\n    - name: s1\n      debris: {reference_area: -2 m^2}\n", "bad.yaml");
  try {
    (void)read_range_safety(root);
    FAIL() << "a negative area was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.yaml");
    EXPECT_EQ(e.where().line, 4);
    EXPECT_NE(e.where().key.find("reference_area"), std::string::npos);
  }
}

}  // namespace
}  // namespace simspace::io
