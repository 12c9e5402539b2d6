/// The `simspace` program end to end: exit codes, error messages naming file, line and key, and
/// outputs that are complete or clearly partial.

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include <signal.h>
#include <sys/types.h>

#include "simspace_testing.hpp"

namespace simspace::testing {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string output;  ///< stdout and stderr together
};

/// Concatenates the pieces of a command line (ostringstream: GCC 12 warns falsely on
/// literal + std::string temporaries at -O3).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

/// A path in single quotes, for the shell.
std::string q(const std::filesystem::path& p) {
  return cat("'", p.string(), "'");
}

/// Runs the program with `args` (a shell fragment), capturing its output and exit status.
Outcome run_cli(const std::string& args) {
  const std::string cmd = cat(q(cli_path()), " ", args, " 2>&1");
  Outcome out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) out.output += buf.data();
  const int raw = pclose(pipe);
  out.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

/// A scratch folder for one test, removed at the end.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           cat("simspace_cli_", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The NESC vehicles and environment, reachable by include from the scratch folder.
    examples_ = source_dir() / "examples" / "nesc";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes a mission that includes the NESC earth and sphere files, followed by `body`.
  fs::path write_mission(const std::string& body) {
    const fs::path file = dir_ / "mission.yaml";
    std::ofstream out(file);
    out << "name: cli test\n"
        << "include: ['" << (examples_ / "earth.yaml").string() << "', '"
        << (examples_ / "vehicles" / "sphere.yaml").string() << "']\n"
        << body;
    return file;
  }

  static constexpr const char* k_valid_body =
      "launch:\n"                                                            // line 3
      "  site: {latitude: 0 deg, longitude: 0 deg, altitude: 0 m}\n"         // line 4
      "initial:\n"                                                           // line 5
      "  position: {latitude: 0 deg, longitude: 0 deg, altitude: 1000 m}\n"  // line 6
      "phases:\n"                                                            // line 7
      "  - name: drop\n"                                                     // line 8
      "    aerodynamics: sphere\n"                                           // line 9
      "    end: {time: 5 s}\n";                                              // line 10

  fs::path dir_;
  fs::path examples_;
};

TEST_F(CliTest, RunWritesCompleteOutputsWithUnits) {
  const fs::path mission = write_mission(k_valid_body);
  const Outcome r = run_cli(cat("run ", q(mission), " -o ", q(dir_ / "out")));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream csv(dir_ / "out" / "trajectory.csv");
  std::string header;
  ASSERT_TRUE(std::getline(csv, header));
  EXPECT_EQ(header.rfind("t [s],phase,altitude [m],latitude [deg]", 0), 0u) << header;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "trajectory.partial.csv"));
}

TEST_F(CliTest, ExportDmlWritesAVehicleThatFlies) {
  const Outcome r = run_cli(
      cat("export-dml ", q(examples_ / "vehicles" / "sphere.yaml"), " -o ", q(dir_ / "dml")));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "dml" / "sphere_dry.dml"));
  EXPECT_TRUE(fs::exists(dir_ / "dml" / "sphere_aero.dml"));
  const fs::path mission = dir_ / "mission.yaml";
  std::ofstream(mission) << "name: exported\ninclude: ['" << (examples_ / "earth.yaml").string()
                         << "', '" << (dir_ / "dml" / "vehicle.yaml").string() << "']\n"
                         << k_valid_body;
  const Outcome check = run_cli(cat("check ", q(mission)));
  EXPECT_EQ(check.status, 0) << check.output;
}

TEST_F(CliTest, ExportDmlRefusesAModelItCannotWriteWithExit2) {
  // A DAVE-ML model is exported by copying its file, not by export-dml. The example reads the
  // NESC model where it lies, beside the source tree (its own relative path): skipped, as the
  // other tests of the reference data are, when that folder is not there.
  SIMSPACE_REQUIRE_VALIDATION_FILE(examples_ / "vehicles" /
                                   "../../../../shared/validation/nesc/models/brick_inertia.dml");
  const Outcome r = run_cli(
      cat("export-dml ", q(examples_ / "vehicles" / "brick_dml.yaml"), " -o ", q(dir_ / "dml")));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("already a DAVE-ML model"), std::string::npos) << r.output;
}

TEST_F(CliTest, UnknownKeyNamesFileLineAndKey) {
  const fs::path mission = write_mission(cat(k_valid_body, "    guidanse: none\n"));  // line 11
  const Outcome r = run_cli(cat("run ", q(mission), " -o ", q(dir_ / "out")));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(cat(mission.string(), ":11")), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("guidanse"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "trajectory.csv"));
}

TEST_F(CliTest, NegativeMassIsAnInputError) {
  const fs::path mission = write_mission(k_valid_body);
  const Outcome r = run_cli(cat("check ", q(mission), " --set 'vehicle.stages[0].dry.mass=-1 kg'"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("vehicle.stages[0].dry.mass"), std::string::npos) << r.output;
}

TEST_F(CliTest, UnknownIntegratorListsTheNames) {
  const fs::path mission =
      write_mission(cat(k_valid_body, "    integrator: {method: rk5}\n"));  // line 11
  const Outcome r = run_cli(cat("check ", q(mission)));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(cat(mission.string(), ":11")), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dopri5"), std::string::npos) << r.output;
}

TEST_F(CliTest, MissingKeyIsNamed) {
  const fs::path mission = write_mission(
      "initial:\n  position: {latitude: 0 deg, longitude: 0 deg, altitude: 1000 m}\n"
      "phases:\n  - name: drop\n    end: {time: 5 s}\n");
  const Outcome r = run_cli(cat("check ", q(mission)));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("launch"), std::string::npos) << r.output;
}

TEST_F(CliTest, NonMonotonicTableNamesItsEntry) {
  const fs::path mission = write_mission(
      cat(k_valid_body, "    guidance: {euler_angles: {times: [0 s, 2 s, 1 s]}}\n"));  // line 11
  const Outcome r = run_cli(cat("check ", q(mission)));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(cat(mission.string(), ":11")), std::string::npos) << r.output;
}

TEST_F(CliTest, FailureMidFlightLeavesOnlyAPartialTrajectory) {
  // With ground impact not stopping the run, the sphere falls below the atmosphere model's
  // floor (-5 km): the run fails there, exits 1, and writes trajectory.partial.csv only.
  const fs::path mission = write_mission(
      cat(k_valid_body, "simulation: {stop_at_ground_impact: false, max_time: 200 s}\n"));
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "trajectory.csv") << "stale\n";  // an earlier run's file must go
  const Outcome r =
      run_cli(cat("run ", q(mission), " -o ", q(out), " --set 'phases[0].end.time=200 s'"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("-5000"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "trajectory.partial.csv"));
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
  std::ifstream summary(out / "summary.json");
  std::stringstream ss;
  ss << summary.rdbuf();
  EXPECT_NE(ss.str().find("\"status\": \"failed\""), std::string::npos) << ss.str();
}

TEST_F(CliTest, EnvRejectsUnknownModelAndBadAltitude) {
  Outcome r = run_cli("env --atmosphere us77");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--atmosphere"), std::string::npos) << r.output;
  r = run_cli("env --altitude 'ten km'");
  EXPECT_EQ(r.status, 2) << r.output;
  r = run_cli("env --altitude 1200000");
  EXPECT_EQ(r.status, 2) << r.output;
}

TEST_F(CliTest, PlanShowsBlockOrder) {
  const fs::path mission = write_mission(k_valid_body);
  const Outcome r = run_cli(cat("plan ", q(mission)));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("earth_position"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("translational_motion"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rotational_motion"), std::string::npos) << r.output;
}

TEST_F(CliTest, OptimizeLevel1StagingWritesTheStagesAndSummary) {
  const fs::path problem = source_dir() / "examples" / "optimize" / "staging_two_stage.yaml";
  const Outcome r = run_cli(cat("optimize ", q(problem), " --level 1 -o ", q(dir_ / "out")));
  ASSERT_EQ(r.status, 0) << r.output;
  // The case to the kilogram: 39,827 + 1,946 kg, lift-off 41,873 kg.
  EXPECT_NE(r.output.find("41873.228"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("39826.933"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1946.295"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "staging.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(CliTest, OptimizeSetsAProblemKeyAndSolvesWithSensitivities) {
  const fs::path problem =
      source_dir() / "examples" / "optimize" / "flat_earth_linear_tangent.yaml";
  const Outcome r = run_cli(cat("optimize ", q(problem), " --set solver.derivatives=sensitivities",
                                " -o ", q(dir_ / "out")));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("sensitivity runs (one per gradient)"), std::string::npos) << r.output;
  std::ifstream in(dir_ / "out" / "summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("\"derivatives\": \"sensitivities\""), std::string::npos) << summary;
  // A misspelt mode is refused at its key.
  const Outcome bad = run_cli(cat("optimize ", q(problem), " --set solver.derivatives=exact",
                                  " -o ", q(dir_ / "bad")));
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("derivatives"), std::string::npos) << bad.output;
}

TEST_F(CliTest, OptimizeRejectsAnUnknownProblemKeyWithExit2) {
  const fs::path file = dir_ / "problem.yaml";
  std::ofstream(file) << "staging:\n  payload: 100 kg\n  ideal_velocity: 6 km/s\n"
                         "  stages: [{exhaust_speed: 1500 m/s, structural_ratio: 0.1}]\n"
                         "solver_typo: 1\n";
  const Outcome r = run_cli(cat("optimize ", q(file), " --level 1 -o ", q(dir_ / "out")));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("solver_typo"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("problem.yaml:5"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "staging.csv"));  // nothing written before the check
}

TEST_F(CliTest, OptimizeLevel2StagingWithLossesConverges) {
  const fs::path problem = source_dir() / "examples" / "optimize" / "sizing_level2.yaml";
  const Outcome r = run_cli(cat("optimize ", q(problem), " --level 2 -o ", q(dir_ / "out")));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("staging: optimal"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("level 2   1:"), std::string::npos) << r.output;  // progress lines
  EXPECT_TRUE(fs::exists(dir_ / "out" / "sizing_history.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
}

TEST_F(CliTest, OptimizeLevel2FliesTheTrajectoryNlpAndWritesAFlyableMission) {
  const fs::path problem =
      source_dir() / "examples" / "optimize" / "flat_earth_linear_tangent.yaml";
  const Outcome r = run_cli(cat("optimize ", q(problem), " --level 2 -o ", q(dir_ / "out")));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("iteration   1"), std::string::npos) << r.output;  // progress lines
  for (const char* f : {"mission.yaml", "history.csv", "summary.json", "trajectory.csv"}) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
  }
  const Outcome fly = run_cli(cat("run ", q(dir_ / "out" / "mission.yaml"), " -o ", q(dir_ / "fly")));
  EXPECT_EQ(fly.status, 0) << fly.output;
}

/// Reads a whole file ("" when it cannot be read).
std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A killed optimisation keeps the progress it printed: with stdout redirected to a file, each
// progress line reaches the file when it is printed, not when a buffer fills or the program
// exits. The Delta II problem solved by the method of multipliers takes minutes; its first
// progress line (iteration 0, after one run) is printed within a second of the start.
TEST_F(CliTest, OptimizeProgressLinesReachAFileWhileTheSolveRuns) {
  std::string problem =
      read_text(source_dir() / "examples" / "optimize" / "delta2_max_payload.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = problem.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    problem.replace(at, from.size(), to);
  };
  replace("mission: ../delta2/mission.yaml",
          cat("mission: '", (source_dir() / "examples" / "delta2" / "mission.yaml").string(), "'"));
  replace("method: \"nlopt:LD_SLSQP\"", "method: multipliers");
  std::ofstream(dir_ / "slow.yaml") << problem;
  const fs::path log = dir_ / "progress.txt";
  // In the background, under a time limit of its own in case this test stops before its kill.
  const std::string cmd = cat("timeout 300 ", q(cli_path()), " optimize ", q(dir_ / "slow.yaml"),
                              " -o ", q(dir_ / "out"), " > ", q(log), " 2>&1 & echo $! > ",
                              q(dir_ / "pid"));
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  // Long enough for a loaded machine to load the problem and fly one run, far shorter than
  // the solve, whose 8 KB of block-buffered progress would take minutes to appear.
  constexpr auto k_wait = std::chrono::seconds(15);
  const auto deadline = std::chrono::steady_clock::now() + k_wait;
  std::string text;
  while (std::chrono::steady_clock::now() < deadline) {
    text = read_text(log);
    if (text.find("iteration   0") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // Stop it as a user would (timeout passes the signal on), then look again.
  const pid_t pid = static_cast<pid_t>(std::stol(read_text(dir_ / "pid")));
  kill(pid, SIGTERM);
  for (int i = 0; i < 100 && kill(pid, 0) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  text = read_text(log);
  EXPECT_NE(text.find("level 2 trajectory NLP"), std::string::npos) << text;
  EXPECT_NE(text.find("iteration   0"), std::string::npos) << text;
  EXPECT_EQ(text.find("outputs:"), std::string::npos) << "the solve ended before the kill";
}

}  // namespace
}  // namespace simspace::testing
