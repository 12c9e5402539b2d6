// The NESC vehicles read directly from their DAVE-ML models (shared/validation/nesc/models/,
// examples/nesc/vehicles/*_dml.yaml, examples/nesc/two_stage/vehicle_dml.yaml) fly the NESC
// missions exactly as the YAML transcriptions of the same models do: cases 2 and 3 (brick),
// 9 (cannonball) and 17 (two-stage rocket), every trajectory row and column. And every example
// vehicle, exported as DAVE-ML (simspace export-dml) and read back, flies as it did.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/dave_ml_export.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/vehicle_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

namespace fs = std::filesystem;

/// Agreement of the two flights' states (expect_same_flight says how each is scaled). The models
/// compute the same numbers up to rounding: unit conversions (degrees to radians on the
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
std::vector<std::string> model_overrides(
    const std::vector<std::pair<std::string, std::string>>& keys) {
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
  const std::size_t include = text.find("\ninclude: [");
  const std::size_t at = text.find(yaml_vehicle, include);
  if (include == std::string::npos || at == std::string::npos ||
      text.find('\n', include + 1) < at) {
    ADD_FAILURE() << mission << " does not include " << yaml_vehicle;
    return nullptr;
  }
  text.replace(at, yaml_vehicle.size(), dml_vehicle);
  return io::build_mission(io::parse_config(text, mission, overrides));
}

/// A state-like group of trajectory columns and how its differences are scaled.
struct Group {
  std::vector<std::string_view> columns;
  bool per_row = false;  ///< scale by the row's own norm (position), else the run's largest
};

/// The integrated state seen through the trajectory: ECI position (relative to its norm at
/// each row), earth-relative velocity, body rates and mass (relative to their largest norm in
/// the run). Derived columns are left out: some are ill-conditioned where they are near zero
/// (downrange by a great circle, the incidence angles of a flight that stays in a plane), so
/// that the rounding differences of the state show in them as large relative ones.
const std::vector<Group> k_groups{{{"eci_x", "eci_y", "eci_z"}, true},
                                  {{"v_north", "v_east", "v_down"}, false},
                                  {{"p", "q", "r"}, false},
                                  {{"mass"}, false}};

double norm_of(const std::vector<double>& row, const std::vector<std::size_t>& index) {
  double sum = 0.0;
  for (const std::size_t i : index) sum += row[i] * row[i];
  return std::sqrt(sum);
}

/// The largest difference of `group` between two runs with the same rows, scaled as described.
double group_difference(const Group& group, const sim::Trajectory& a, const sim::Trajectory& b) {
  std::vector<std::size_t> index;
  for (const std::string_view name : group.columns) index.push_back(sim::column_index(name));
  double run_scale = 0.0;
  for (const auto& row : a.rows) run_scale = std::max(run_scale, norm_of(row, index));
  double worst = 0.0;
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    std::vector<double> diff = a.rows[r];
    for (const std::size_t i : index) diff[i] -= b.rows[r][i];
    const double scale = group.per_row ? norm_of(a.rows[r], index) : run_scale;
    const double d = norm_of(diff, index);
    worst = std::max(worst, scale > 0.0 ? d / scale : d);
  }
  return worst;
}

/// Both runs complete with the same rows and events (the rows include every event and the end);
/// every group of the state agrees to k_same_flight_rel at every row, and the events' times
/// to k_same_flight_rel of the run's duration.
void expect_same_flight(const sim::RunResult& yaml, const sim::RunResult& dml) {
  ASSERT_EQ(yaml.reason, sim::StopReason::completed) << yaml.message;
  ASSERT_EQ(dml.reason, sim::StopReason::completed) << dml.message;
  ASSERT_EQ(yaml.trajectory.rows.size(), dml.trajectory.rows.size());
  ASSERT_EQ(yaml.events.size(), dml.events.size());
  for (const Group& g : k_groups) {
    const double d = group_difference(g, yaml.trajectory, dml.trajectory);
    std::printf("%-8s largest relative difference %.3g\n", std::string(g.columns[0]).c_str(), d);
    EXPECT_LE(d, k_same_flight_rel) << g.columns[0];
  }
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
  fly_both("atmos_03_tumbling_brick_damping.yaml", "vehicles/brick.yaml", "vehicles/brick_dml.yaml",
           k_brick);
}

TEST(DaveMlNesc, Case09CannonballFliesAsTheYamlVehicle) {
  SIMSPACE_REQUIRE_VALIDATION_FILE(testing::validation_dir() / "nesc/models/cannonball_aero.dml");
  fly_both("atmos_09_eastward_cannonball.yaml", "vehicles/sphere.yaml", "vehicles/sphere_dml.yaml",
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

// ---- Export and re-import ------------------------------------------------------------------

/// Exports examples/`vehicle` (mass properties and aerodynamics as DAVE-ML) and flies
/// examples/`mission` with the exported vehicle in place of its include `include`.
void round_trip(const std::string& mission, const std::string& include,
                const std::string& vehicle) {
  const fs::path examples = testing::source_dir() / "examples";
  const io::VehicleModels models =
      io::read_vehicle(io::load_config(examples / vehicle).at("vehicle"));
  const fs::path dir =
      fs::temp_directory_path() /
      ("simspace_export_dml_" + fs::path(vehicle).parent_path().filename().string() + "_" +
       fs::path(vehicle).stem().string());
  fs::remove_all(dir);
  io::export_dave_ml(models, dir);
  const fs::path file = examples / mission;
  const sim::FlightModel original(io::load_mission(file));
  const sim::FlightModel exported(
      load_dml_mission(file, include, (dir / "vehicle.yaml").string(), {}));
  expect_same_flight(sim::run_mission(original), sim::run_mission(exported));
}

TEST(DaveMlExport, BrickFliesIdenticallyAfterExportAndReimport) {
  round_trip("nesc/atmos_03_tumbling_brick_damping.yaml", "vehicles/brick.yaml",
             "nesc/vehicles/brick.yaml");
}

TEST(DaveMlExport, SphereFliesIdenticallyAfterExportAndReimport) {
  round_trip("nesc/atmos_09_eastward_cannonball.yaml", "vehicles/sphere.yaml",
             "nesc/vehicles/sphere.yaml");
}

TEST(DaveMlExport, TwoStageRocketFliesIdenticallyAfterExportAndReimport) {
  round_trip("nesc/two_stage/mission.yaml", "vehicle.yaml", "nesc/two_stage/vehicle.yaml");
}

TEST(DaveMlExport, Slv3FliesIdenticallyAfterExportAndReimport) {
  round_trip("slv3/mission.yaml", "vehicle.yaml", "slv3/vehicle.yaml");
}

TEST(DaveMlExport, Delta2FliesIdenticallyAfterExportAndReimport) {
  round_trip("delta2/mission.yaml", "vehicle.yaml", "delta2/vehicle.yaml");
}

}  // namespace
}  // namespace simspace
