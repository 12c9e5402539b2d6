#include "simspace/io/sizing_study.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "simspace/core/error.hpp"
#include "simspace/hste/sizing_study.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/loader_support.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;
constexpr const char* k_file = "problem.yaml";

/// Published answers are quoted to the kilogram.
constexpr double k_kilogram = 0.5;

/// The issue's case: two equal stages, c = 1500 m/s, eps = 1/11, 100 kg to 6 km/s; the
/// second stage gives its Isp instead (1500 / g0 = 152.957 s).
constexpr const char* k_two_stage = R"(staging:
  objective: min_liftoff_mass
  payload: 100 kg
  ideal_velocity: 6 km/s
  stages:
    - {exhaust_speed: 1500 m/s, structural_ratio: 0.0909090909}
    - {isp: 152.9574319 s, structural_ratio: 0.0909090909}
)";

/// A two-stage vehicle with a trajectory section (the level-1 sizing test's vehicle).
constexpr const char* k_with_trajectory = R"(staging:
  payload: 1000 kg
  ideal_velocity: 9500 m/s
  stages:
    - {isp: 300 s, structural_ratio: 0.09}
    - {isp: 340 s, structural_ratio: 0.10}
  trajectory:
    atmosphere: {exponential: {density: 1.225 kg/m^3, scale_height: 7.2 km}}
    profile: {vertical_rise: 10 s, pitch_over: 10 s, kick: 2 deg}
    target: {altitude: 200 km, flight_path_angle: 0 deg}
    stages:
      - {thrust_to_weight: 1.7, isp_sea_level: 270 s, reference_area: 3 m^2, drag_coefficient: 0.3}
      - {thrust_to_weight: 0.9, isp_sea_level: 300 s, reference_area: 3 m^2, drag_coefficient: 0.3}
    search: {initial_step: 256 m/s, min_step: 2 m/s}
)";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("simspace_sizing_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

int line_count(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) ++n;
  return n;
}

/// Reads the study of a `staging:` section, runs it as `simspace optimize` does (the solvers'
/// errors at the section) and writes its outputs.
nlohmann::json read_run_write(const ConfigNode& section, int level, const fs::path& dir,
                              std::ostream& log) {
  const hste::SizingStudy study = read_sizing_study(section, level);
  const hste::SizingStudyResult result =
      located(section, [&] { return hste::run_sizing_study(study); });
  return write_sizing_study(study, result, dir, log);
}

/// Runs the study on `yaml` and checks that every key was read.
nlohmann::json run(const std::string& yaml, int level, const fs::path& dir, std::ostream& log) {
  const ConfigNode root = parse_config(yaml, k_file);
  nlohmann::json j = read_run_write(root.at("staging"), level, dir, log);
  root.require_all_used();
  return j;
}

InputError error_of(const std::string& yaml, int level = 1) {
  std::ostringstream log;
  try {
    run(yaml, level, fresh_dir("errors"), log);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", "none");
}

TEST(SizingStudy, IssueCaseThroughTheProblemFile) {
  const fs::path dir = fresh_dir("issue");
  std::ostringstream log;
  const nlohmann::json j = run(k_two_stage, 1, dir, log);
  EXPECT_EQ(j["status"], "optimal");
  EXPECT_NEAR(j["stages"][0]["stage_mass_kg"].get<double>(), 39827.0, k_kilogram);
  EXPECT_NEAR(j["stages"][1]["stage_mass_kg"].get<double>(), 1946.0, k_kilogram);
  EXPECT_NEAR(j["liftoff_mass_kg"].get<double>(), 41873.0, k_kilogram);
  ASSERT_TRUE(fs::exists(dir / "staging.csv"));
  EXPECT_FALSE(fs::exists(dir / "sizing_history.csv"));  // no trajectory: no history
  EXPECT_EQ(first_line(dir / "staging.csv"),
            "stage,delta_v [m/s],mass_ratio [-],payload_fraction [-],payload_ratio [-],"
            "initial_mass [kg],stage_mass [kg],propellant [kg],structure [kg]");
  EXPECT_EQ(line_count(dir / "staging.csv"), 3);  // header + one row per stage
  EXPECT_NE(log.str().find("analytic staging"), std::string::npos);
}

TEST(SizingStudy, LevelOneAndTwoWithATrajectory) {
  std::ostringstream log1;
  const fs::path d1 = fresh_dir("level1");
  const nlohmann::json l1 = run(k_with_trajectory, 1, d1, log1);
  ASSERT_EQ(l1["status"], "optimal") << l1["message"];
  EXPECT_TRUE(l1["trajectory"]["converged"].get<bool>());
  EXPECT_TRUE(fs::exists(d1 / "sizing_history.csv"));
  EXPECT_EQ(first_line(d1 / "sizing_history.csv"),
            "iteration,ideal_velocity [m/s],liftoff_mass [kg],newton_converged,"
            "propellant_fraction [-],feasible");
  const int evaluations = l1["evaluations"].get<int>();
  EXPECT_EQ(line_count(d1 / "sizing_history.csv"), evaluations + 1);

  std::ostringstream log2;
  const fs::path d2 = fresh_dir("level2");
  const nlohmann::json l2 = run(k_with_trajectory, 2, d2, log2);
  ASSERT_EQ(l2["status"], "optimal") << l2["message"];
  const int iterations = l2["iterations"].get<int>();
  EXPECT_GE(iterations, 2);
  EXPECT_EQ(line_count(d2 / "sizing_history.csv"), iterations + 1);
  EXPECT_NE(first_line(d2 / "staging.csv").find("burn_time_eq56 [s]"), std::string::npos);
  EXPECT_NE(first_line(d2 / "sizing_history.csv").find("stage2_mass [kg]"), std::string::npos);
  // One progress line per outer iteration.
  int progress = 0;
  for (std::size_t at = log2.str().find("level 2 "); at != std::string::npos;
       at = log2.str().find("level 2 ", at + 1)) {
    ++progress;
  }
  EXPECT_EQ(progress, iterations);
  // Losses move velocity to the efficient stage: level 2 is lighter for the same orbit.
  EXPECT_LT(l2["liftoff_mass_kg"].get<double>(), l1["liftoff_mass_kg"].get<double>());
  EXPECT_GT(l2["stages"][0]["gravity_loss_m_s"].get<double>(), 0.0);
}

TEST(SizingStudy, InfeasibleVelocityIsAStatusNotNaN) {
  std::string yaml = k_two_stage;
  yaml.replace(yaml.find("6 km/s"), 6, "8 km/s");  // above 2 * 1500 ln 11 = 7.19 km/s
  std::ostringstream log;
  const nlohmann::json j = run(yaml, 1, fresh_dir("infeasible"), log);
  EXPECT_EQ(j["status"], "infeasible_velocity");
  EXPECT_FALSE(j["message"].get<std::string>().empty());
  EXPECT_EQ(j["liftoff_mass_kg"].get<double>(), 0.0);
  EXPECT_TRUE(j["stages"].empty());
}

TEST(SizingStudy, BadInputNamesFileLineAndKey) {
  {
    std::string yaml = k_two_stage;
    yaml += "  margin: 3 kg\n";
    const ConfigNode root = parse_config(yaml, k_file);
    std::ostringstream log;
    read_run_write(root.at("staging"), 1, fresh_dir("unknown"), log);
    try {
      root.require_all_used();
      ADD_FAILURE() << "unknown key accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key, "staging.margin");
      EXPECT_EQ(e.where().line, 8);
    }
  }
  {
    std::string yaml = k_two_stage;
    yaml.erase(yaml.find("  payload: 100 kg\n"), 18);
    const InputError e = error_of(yaml);
    EXPECT_EQ(e.where().key, "staging.payload");
    EXPECT_EQ(e.where().file, k_file);
  }
  {
    std::string yaml = k_two_stage;
    yaml.replace(yaml.rfind("0.0909090909"), 12, "-0.1");
    const InputError e = error_of(yaml);
    EXPECT_EQ(e.where().key, "staging.stages[1].structural_ratio");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(std::string(e.what()).find("(0, 1)"), std::string::npos);
  }
  {
    const InputError e = error_of(k_two_stage, 2);  // level 2 needs a trajectory
    EXPECT_NE(std::string(e.what()).find("trajectory"), std::string::npos);
    EXPECT_EQ(e.where().file, k_file);  // at the staging section
    EXPECT_EQ(e.where().line, 1);
  }
}

}  // namespace
}  // namespace simspace::io
