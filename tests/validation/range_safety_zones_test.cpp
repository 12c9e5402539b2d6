// Range-safety zones on the SLV-3 example: a corridor violation is reported when the launch
// azimuth is wrong, and an optimisation with a keep-out constraint moves the IIP and the spent
// second stage out of the zone (docs/range-safety.md, "Zones").

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "simspace_testing.hpp"

namespace simspace {
namespace {

namespace fs = std::filesystem;

/// Margins within this of zero count as on the edge [m] (the problem's tolerance, 0.05 km).
constexpr double k_margin_tolerance_m = 50.0;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

/// Runs the CLI with `args`, stderr to `err`; returns its exit status.
int cli(const std::string& args, const fs::path& err) {
  const std::string cmd = fmt::format("'{}' {} 2> '{}'", testing::cli_path().string(), args,
                                      err.string());
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string text_of(const fs::path& file) {
  std::ostringstream s;
  s << std::ifstream(file).rdbuf();
  return s.str();
}

nlohmann::json zone(const nlohmann::json& summary, const std::string& name) {
  for (const auto& z : summary["range_safety"]["zones"]) {
    if (z["zone"] == name) return z;
  }
  return nullptr;
}

TEST(RangeSafetyZones, TheNominalSlv3FlightStaysInItsZones) {
  const fs::path out = fresh_dir("simspace_zones_nominal");
  const std::string mission = (testing::source_dir() / "examples/slv3/mission.yaml").string();
  ASSERT_EQ(cli(fmt::format("run '{}' --dof 3 -q -o '{}'", mission, out.string()), out.string() + ".err"), 0);
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_TRUE(s["range_safety"]["violations"].empty());
  EXPECT_GT(zone(s, "bay_of_bengal")["margin_m"].get<double>(), 0.0);
  EXPECT_GT(zone(s, "sri_lanka")["margin_m"].get<double>(), 100e3);
  // Stage 1 lands inside its drop zone, some 18 km from the box's nearest edge.
  EXPECT_GT(zone(s, "stage1_box")["margin_m"].get<double>(), 10e3);
  EXPECT_TRUE(s["range_safety"]["casualties"]["within_limit"].get<bool>());
  // The maps draw the zones: a GeoJSON Polygon and a KML Placemark named sri_lanka.
  const nlohmann::json geo = nlohmann::json::parse(std::ifstream(out / "ground_track.geojson"));
  bool polygon = false;
  for (const auto& f : geo["features"]) {
    polygon = polygon || (f["properties"]["name"] == "sri_lanka" &&
                          f["geometry"]["type"] == "Polygon" &&
                          f["geometry"]["coordinates"][0].size() == 8u);
  }
  EXPECT_TRUE(polygon);
  EXPECT_NE(text_of(out / "ground_track.kml").find("<name>sri_lanka</name>"), std::string::npos);
  fs::remove_all(out);
}

TEST(RangeSafetyZones, AWrongAzimuthIsReportedAsACorridorViolation) {
  const fs::path out = fresh_dir("simspace_zones_wrong_azimuth");
  const fs::path err = out.string() + ".err";
  const std::string mission = (testing::source_dir() / "examples/slv3/mission.yaml").string();
  // 105 deg instead of 135: the IIP leaves the 125-145 deg band soon after lift-off.
  const int rc = cli(fmt::format("run '{}' --dof 3 -q -o '{}' --set 'launch.azimuth=105 deg' "
                                 "--set range_safety.iip.drag=false",
                                 mission, out.string()),
                     err);
  EXPECT_EQ(rc, 0) << "a violation is a finding, not a failure of the flight";
  const std::string stderr_text = text_of(err);
  EXPECT_NE(stderr_text.find("corridor 'bay_of_bengal'"), std::string::npos) << stderr_text;
  const nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  const auto& violations = s["range_safety"]["violations"];
  ASSERT_EQ(violations.size(), 1u) << violations.dump();
  EXPECT_EQ(violations[0]["zone"], "bay_of_bengal");
  EXPECT_EQ(violations[0]["what"], "iip");
  // 20 deg outside the band at hundreds of km: far more than 100 km off its edge.
  EXPECT_LT(violations[0]["worst_margin_m"].get<double>(), -100e3);
  EXPECT_LT(zone(s, "bay_of_bengal")["margin_m"].get<double>(), -100e3);
  fs::remove_all(out);
  fs::remove(err);
}

TEST(RangeSafetyZones, AKeepOutConstraintMovesTheImpactOutOfTheZone) {
  const fs::path dir = testing::source_dir() / "examples/optimize";
  // Nominally the IIP and the second stage come down inside the exclusion box.
  const fs::path nominal = fresh_dir("simspace_keep_out_nominal");
  ASSERT_EQ(cli(fmt::format("run '{}' --dof 3 -q -o '{}' --set range_safety.iip.drag=false",
                            (dir / "slv3_keep_out_mission.yaml").string(), nominal.string()),
                nominal.string() + ".err"),
            0);
  const nlohmann::json before = nlohmann::json::parse(std::ifstream(nominal / "summary.json"));
  EXPECT_LT(zone(before, "exclusion_box")["margin_m"].get<double>(), -20e3);
  bool stage2_inside = false;
  for (const auto& v : before["range_safety"]["violations"]) {
    stage2_inside = stage2_inside || (v["zone"] == "exclusion_box" && v["what"] == "stage2");
  }
  EXPECT_TRUE(stage2_inside);
  // The optimiser finds the least azimuth that clears it.
  const fs::path out = fresh_dir("simspace_keep_out_optimum");
  ASSERT_EQ(cli(fmt::format("optimize '{}' -q -o '{}'", (dir / "slv3_keep_out.yaml").string(),
                            out.string()),
                out.string() + ".err"),
            0)
      << text_of(out.string() + ".err");
  const nlohmann::json opt = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_TRUE(opt["converged"].get<bool>());
  // Flown again from its mission.yaml, the optimum is clear of the zone, on its edge.
  const fs::path flown = fresh_dir("simspace_keep_out_flown");
  ASSERT_EQ(cli(fmt::format("run '{}' --dof 3 -q -o '{}' --set range_safety.iip.drag=false "
                            "--set 'simulation.integrator={{method: rk4, step: 0.5 s}}' "
                            "--set 'phases[8].integrator={{step: 5 s}}'",
                            (out / "mission.yaml").string(), flown.string()),
                flown.string() + ".err"),
            0);
  const nlohmann::json after = nlohmann::json::parse(std::ifstream(flown / "summary.json"));
  const double margin = zone(after, "exclusion_box")["margin_m"].get<double>();
  EXPECT_GT(margin, -k_margin_tolerance_m);
  EXPECT_LT(margin, 10e3) << "the least azimuth puts the flight on the zone's edge";
  for (const auto& v : after["range_safety"]["violations"]) {
    EXPECT_NE(v["what"], "stage2") << v.dump();
  }
  for (const fs::path& d : {nominal, out, flown}) {
    fs::remove_all(d);
    fs::remove(d.string() + ".err");
  }
}

}  // namespace
}  // namespace simspace
