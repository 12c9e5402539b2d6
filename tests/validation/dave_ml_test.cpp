// The NESC vehicles read directly from their DAVE-ML models (shared/validation/nesc/models/,
// examples/nesc/vehicles/*_dml.yaml, examples/nesc/two_stage/vehicle_dml.yaml) fly the NESC
// missions exactly as the YAML transcriptions of the same models do: cases 2 and 3 (brick),
// 9 (cannonball) and 17 (two-stage rocket), every trajectory row and column.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

namespace fs = std::filesystem;

/// Agreement of the two flights, relative to each column's largest magnitude over the run. The
/// models compute the same numbers up to rounding: unit conversions (degrees to radians on the
/// coefficient's input instead of on the table's breakpoints, slug to kg), the stage-1 mass
/// table sampled from the model instead of read from a 12-digit CSV (1e-12 relative), Isp
/// recovered from thrust / flow. Those 1e-16 .. 1e-12 differences grow through 200 s of
/// unguided flight by at most a few orders of magnitude; 1e-9 is the brief's criterion.
constexpr double k_same_flight_rel = 1e-9;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `--set` overrides pointing the vehicle's DAVE-ML files at the validation folder (the example
/// files assume it beside the source tree; the build may name another).
std::vector<std::string> model_overrides(const std::vector<std::pair<std::string, std::string>>& keys) {
  std::vector<std::string> out;
  for (const auto& [key, file] : keys) {
    out.push_back(key + "=" + (testing::validation_dir() / "nesc/models" / file).string());
  }
  return out;
}

/// The mission `mission` with its `include` of `yaml_vehicle` replaced by `dml_vehicle`.
std::shared_ptr<sim::MissionConfig> load_dml_mission(const fs::path& mission,
                                                     const std::string& yaml_vehicle,
                                                     const std::string& dml_vehicle,
                                                     const std::vector<std::string>& overrides) {
  std::string text = read_text(mission);
  const std::size_t at = text.find(yaml_vehicle);
  EXPECT_NE(at, std::string::npos) << mission << " does not include " << yaml_vehicle;
  text.replace(at, yaml_vehicle.size(), dml_vehicle);
  return io::build_mission(io::parse_config(text, mission, overrides));
}

/// The largest |a - b| / (largest |a| of the column) over the rows, per column; asserts that
/// both runs completed with the same rows.
void expect_same_flight(const sim::RunResult& yaml, const sim::RunResult& dml) {
  ASSERT_EQ(yaml.reason, sim::StopReason::completed) << yaml.message;
  ASSERT_EQ(dml.reason, sim::StopReason::completed) << dml.message;
  ASSERT_EQ(yaml.trajectory.rows.size(), dml.trajectory.rows.size());
  ASSERT_EQ(yaml.events.size(), dml.events.size());
  const auto columns = sim::trajectory_columns();
  double worst = 0.0;
  std::string worst_column;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    double scale = 0.0;
    for (const auto& row : yaml.trajectory.rows) {
      if (std::isfinite(row[c])) scale = std::max(scale, std::abs(row[c]));
    }
    for (std::size_t r = 0; r < yaml.trajectory.rows.size(); ++r) {
      const double a = yaml.trajectory.rows[r][c];
      const double b = dml.trajectory.rows[r][c];
      if (std::isnan(a) && std::isnan(b)) continue;
      const double rel = scale > 0.0 ? std::abs(a - b) / scale : std::abs(a - b);
      if (!(rel <= worst)) {
        worst = std::isnan(rel) ? HUGE_VAL : rel;
        worst_column = std::string(columns[c].name);
      }
    }
  }
  std::printf("largest difference: %.3g of the column's range (%s)\n", worst,
              worst_column.c_str());
  EXPECT_LE(worst, k_same_flight_rel) << "column " << worst_column;
  for (std::size_t e = 0; e < yaml.events.size(); ++e) {
    EXPECT_NEAR(dml.events[e].t_s, yaml.events[e].t_s, k_same_flight_rel * yaml.final_time_s)
        << "event " << e;
  }
}

void fly_both(const std::string& mission, const std::string& yaml_vehicle,
              const std::string& dml_vehicle,
              const std::vector<std::pair<std::string, std::string>>& model_files) {
  const fs::path file = testing::source_dir() / "examples/nesc" / mission;
  const sim::FlightModel yaml(io::load_mission(file));
  const sim::FlightModel dml(
      load_dml_mission(file, yaml_vehicle, dml_vehicle, model_overrides(model_files)));
  expect_same_flight(sim::run_mission(yaml), sim::run_mission(dml));
}

const std::vector<std::pair<std::string, std::string>> k_brick{
    {"vehicle.stages[0].dave_ml.file", "brick_inertia.dml"},
    {"vehicle.aerodynamics[0].dave_ml.file", "brick_aero.dml"}};

TEST(DaveMlNesc, Case02TumblingBrickFliesAsTheYamlVehicle) {
  SIMSPACE_REQUIRE_VALIDATION_FILE(testing::validation_dir() / "nesc/models/brick_inertia.dml");
  fly_both("atmos_02_tumbling_brick.yaml", "vehicles/brick.yaml", "vehicles/brick_dml.yaml",
           k_brick);
}

TEST(DaveMlNesc, Case03DampedBrickFliesAsTheYamlVehicle) {
  SIMSPACE_REQUIRE_VALIDATION_FILE(testing::validation_dir() / "nesc/models/brick_aero.dml");
  fly_both("atmos_03_tumbling_brick_damping.yaml", "vehicles/brick.yaml",
           "vehicles/brick_dml.yaml", k_brick);
}

TEST(DaveMlNesc, Case09CannonballFliesAsTheYamlVehicle) {
  SIMSPACE_REQUIRE_VALIDATION_FILE(testing::validation_dir() / "nesc/models/cannonball_aero.dml");
  fly_both("atmos_09_eastward_cannonball.yaml", "vehicles/sphere.yaml",
           "vehicles/sphere_dml.yaml",
           {{"vehicle.stages[0].dave_ml.file", "cannonball_inertia.dml"},
            {"vehicle.aerodynamics[0].dave_ml.file", "cannonball_aero.dml"}});
}

TEST(DaveMlNesc, Case17TwoStageRocketFliesAsTheYamlVehicle) {
  const std::string package = "two-stage_package/";
  SIMSPACE_REQUIRE_VALIDATION_FILE(testing::validation_dir() / "nesc/models" / package /
                                   "twostage_aero.dml");
  fly_both("two_stage/mission.yaml", "vehicle.yaml", "vehicle_dml.yaml",
           {{"vehicle.stages[0].dave_ml.file", package + "twostage_inertia.dml"},
            {"vehicle.stages[1].dave_ml.file", package + "twostage_inertia.dml"},
            {"vehicle.stages[0].motors[0].dave_ml.file", package + "twostage_prop.dml"},
            {"vehicle.stages[1].motors[0].dave_ml.file", package + "twostage_prop.dml"},
            {"vehicle.aerodynamics[0].dave_ml.file", package + "twostage_aero.dml"},
            {"vehicle.aerodynamics[1].dave_ml.file", package + "twostage_aero.dml"}});
}

}  // namespace
}  // namespace simspace
