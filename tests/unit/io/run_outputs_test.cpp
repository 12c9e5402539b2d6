/// summary.json's event lists from typed event records (sim::EventRecord::kind), on the Delta II
/// example: nine strap-on burnouts, six of which do not end their phase; the writers' units
/// (the trajectory holds SI, the files show each column in its written unit).

#include "simspace/io/run_outputs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

/// The Delta II example flown in 3-DOF.
struct Delta2Run {
  std::shared_ptr<const sim::MissionConfig> mission;
  sim::RunResult result;
};

Delta2Run delta2_three_dof() {
  const std::vector<std::string> three_dof{"simulation.dof=3"};
  Delta2Run d;
  d.mission = load_mission(testing::source_dir() / "examples/delta2/mission.yaml", three_dof);
  const sim::FlightModel model(d.mission);
  d.result = sim::run_mission(model);
  return d;
}

TEST(TrajectoryCsv, WritesEachStoredSiValueInItsColumnsWrittenUnit) {
  sim::Trajectory tr;
  tr.phase_names = {"ascent"};
  std::vector<double> row(sim::trajectory_columns().size(), 0.0);
  row[sim::column_index("t")] = 2.5;
  row[sim::column_index("altitude")] = 1234.5;
  row[sim::column_index("gamma_inertial")] = constants::k_pi / 4.0;  // rad
  row[sim::column_index("q")] = -constants::k_pi;                    // rad/s
  row[sim::column_index("orbit_i")] = std::nan("");
  tr.rows.push_back(row);
  tr.phase_of_row.push_back(0);
  std::ostringstream out;
  write_trajectory_csv(tr, out);
  std::istringstream in(out.str());
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_NE(header.find("gamma_inertial [deg]"), std::string::npos) << header;
  EXPECT_NE(header.find(",q [deg/s],"), std::string::npos) << header;
  EXPECT_NE(header.find("q_alpha [Pa deg]"), std::string::npos) << header;
  EXPECT_EQ(header.rfind("t [s],phase,altitude [m],latitude [deg]", 0), 0u) << header;
  // Cells in column order after "t,phase": split the line.
  std::vector<std::string> cells;
  std::istringstream cells_in(line);
  for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
  const auto cell = [&](const char* name) {
    const std::size_t k = sim::column_index(name);
    return cells.at(k == 0 ? 0 : k + 1);  // the phase name follows t
  };
  EXPECT_EQ(cell("t"), "2.5");
  EXPECT_EQ(cells.at(1), "ascent");
  EXPECT_EQ(cell("altitude"), "1234.5");
  EXPECT_EQ(cell("gamma_inertial"), "45");
  EXPECT_EQ(cell("q"), "-180");
  EXPECT_EQ(cell("orbit_i"), "");  // NaN: empty
}

TEST(RunSummary, StatesAreWrittenInTheColumnsWrittenUnits) {
  const Delta2Run d = delta2_three_dof();
  const sim::RunResult& r = d.result;
  ASSERT_EQ(r.reason, sim::StopReason::completed) << r.message;
  const nlohmann::json j = run_summary(*d.mission, r);
  const std::vector<double>& last = r.trajectory.rows.back();
  const double gamma_rad = last[sim::column_index("gamma_inertial")];
  const double i_rad = last[sim::column_index("orbit_i")];
  EXPECT_EQ(j.at("final_state").at("gamma_inertial_deg").get<double>(),
            gamma_rad / constants::k_deg);
  EXPECT_EQ(j.at("final_state").at("altitude_m").get<double>(),
            last[sim::column_index("altitude")]);
  EXPECT_EQ(j.at("final_orbit").at("inclination_deg").get<double>(), i_rad / constants::k_deg);
  EXPECT_EQ(j.at("maxima").at("q_alpha").at("unit"), "Pa deg");
  EXPECT_EQ(j.at("maxima").at("axial_load_factor").at("unit"), "g0");
}

TEST(RunSummary, ListsEveryBurnoutWhetherOrNotItEndsAPhase) {
  const Delta2Run d = delta2_three_dof();
  const sim::RunResult& r = d.result;
  ASSERT_EQ(r.reason, sim::StopReason::completed) << r.message;
  const nlohmann::json j = run_summary(*d.mission, r);
  std::set<std::string> burnt;
  int ending_a_phase = 0;
  for (const auto& b : j.at("burnouts")) {
    EXPECT_EQ(b.at("kind"), "burnout");
    burnt.insert(b.at("event").get<std::string>());
    if (b.at("ends_phase").get<bool>()) ++ending_a_phase;
  }
  // Six ground-lit and three air-lit GEMs and the core's RS-27A; the second stage's burns end
  // on time. Three of the burnouts end their phase (one per group, and the core).
  EXPECT_EQ(burnt.size(), 10u);
  EXPECT_EQ(ending_a_phase, 3);
  EXPECT_TRUE(burnt.count("burnout(gem_b3_motor)")) << j.at("burnouts").dump();
  EXPECT_TRUE(burnt.count("end.burnout(rs27a)")) << j.at("burnouts").dump();
  // Every event carries its kind; the last one ends the last phase.
  for (const auto& e : j.at("events")) EXPECT_TRUE(e.contains("kind"));
  EXPECT_EQ(j.at("events").back().at("kind"), "end_condition");
  EXPECT_TRUE(j.at("events").back().at("ends_phase").get<bool>());
}

// ---- Writing never leaves a temporary file behind ------------------------------------------

/// A short flight of a small mission, for the writers.
struct ShortRun {
  std::shared_ptr<sim::MissionConfig> mission;
  sim::RunResult result;
};

ShortRun short_run() {
  const std::string yaml = R"(name: short
launch: {site: {latitude: 0 deg, longitude: 0 deg}}
vehicle:
  stages:
    - name: s1
      dry: {mass: 100 kg, inertia: {xx: 10, yy: 10, zz: 10}}
simulation: {dof: 3, integrator: {method: rk4, step: 0.1 s}, max_time: 2 s}
phases:
  - {name: coast, guidance: vertical_rise, end: {time: 1 s}}
)";
  ShortRun r;
  r.mission = build_mission(parse_config(yaml, "short.yaml"));
  r.result = sim::run_mission(sim::FlightModel(r.mission));
  return r;
}

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(RunOutputs, AFailedWriteRemovesItsTemporaryFile) {
  const ShortRun r = short_run();
  const std::filesystem::path dir = scratch("simspace_run_outputs_failed_write");
  std::filesystem::create_directory(dir / "summary.json");  // the rename onto it fails
  EXPECT_ANY_THROW(write_run_outputs(dir, *r.mission, r.result));
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "trajectory.csv.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(RunOutputs, TextThatIsNotUtf8IsWrittenWithReplacementCharacters) {
  ShortRun r = short_run();
  r.mission->name = "bad \xff name";  // the loaders refuse this; a mission built in code may not
  const std::filesystem::path dir = scratch("simspace_run_outputs_bad_utf8");
  const OutputFiles files = write_run_outputs(dir, *r.mission, r.result);
  EXPECT_TRUE(std::filesystem::exists(files.summary));
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
  EXPECT_NE(json_text(run_summary(*r.mission, r.result)).find("bad \xef\xbf\xbd name"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace simspace::io
