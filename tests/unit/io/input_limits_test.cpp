// Hostile and mistaken input is refused with its file, line and key, and within bounds
// (docs/mission-format.md, "Limits"): files that are not regular or too large, YAML alias
// bombs and deep nesting, second documents, text that is not UTF-8, CSV files with a NUL byte
// or a column no table reads, and simulation settings that would ask for unbounded rows or
// steps. Each test writes a small valid mission into a fresh folder and changes one thing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/core/input_file.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/mission.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;

/// A valid mission whose thrust curve is read from thrust.csv (line 13: `thrust_curve:`).
constexpr const char* k_mission = R"(name: limits
include: [extra.yaml]
launch:
  site: {latitude: 0 deg, longitude: 0 deg, altitude: 0 m}
vehicle:
  stages:
    - name: s1
      dry: {mass: 100 kg, inertia: {xx: 10, yy: 10, zz: 10}}
      propellant: {mass: 50 kg}
      motors:
        - name: m1
          type: solid
          thrust_curve: {file: thrust.csv}
simulation:
  integrator: {method: rk4, step: 0.01 s}
  output: {interval: 1 s}
  max_time: 10 s
phases:
  - name: burn
    ignite: [m1]
    guidance: vertical_rise
    end: {time: 2 s}
)";

constexpr const char* k_thrust = "time [s], thrust [kN]\n0, 1\n1, 1\n2, 0\n";

/// A fresh folder holding mission.yaml, an empty extra.yaml and thrust.csv; removed after.
class InputLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("simspace_limits_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("mission.yaml", k_mission);
    write("extra.yaml", "");
    write("thrust.csv", k_thrust);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  /// mission.yaml with the first `from` replaced by `to`.
  void edit(const std::string& from, const std::string& to) const {
    std::string text = k_mission;
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    write("mission.yaml", text.replace(at, from.size(), to));
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// The InputError of loading mission.yaml (fails the test if it loads).
  InputError error(std::vector<std::string> overrides = {}) const {
    try {
      load_mission(dir_ / "mission.yaml", overrides);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "mission.yaml loaded without an error";
    return InputError("", "none");
  }

  fs::path dir_;
};

/// Checks that `e` is located at file `file`, line `line`, key `key`, and says `reason`.
void expect_at(const InputError& e, const std::string& file, int line, const std::string& key,
               const std::string& reason) {
  EXPECT_EQ(e.where().file, file) << e.what();
  EXPECT_EQ(e.where().line, line) << e.what();
  EXPECT_EQ(e.where().key, key) << e.what();
  EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
}

std::string alias_bomb() {
  std::string text = "description:\n  l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int level = 1; level < 9; ++level) {
    const std::string below = "*l" + std::to_string(level - 1);
    text += "  l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 9; ++i) text += (i == 0 ? "" : ", ") + below;
    text += "]\n";
  }
  return text;
}

TEST_F(InputLimits, AnAliasBombStopsAtTheNodeLimitNamingFileAndLine) {
  write("extra.yaml", alias_bomb());
  const InputError e = error();
  EXPECT_EQ(e.where().file, path("extra.yaml")) << e.what();
  EXPECT_GT(e.where().line, 1) << e.what();
  EXPECT_EQ(e.where().key.rfind("description.l", 0), 0u) << e.what();
  EXPECT_NE(e.message().find("k_max_config_nodes"), std::string::npos) << e.what();
}

TEST_F(InputLimits, ASharedAliasWithinTheLimitIsExpandedAtItsPlace) {
  write("extra.yaml", "description: {a: &a [1, 2], b: *a}\n");
  const ConfigNode root = load_config(path("mission.yaml"));
  const ConfigNode& b = root.at("description").at("b");
  EXPECT_EQ(b.where().key, "description.b");
  EXPECT_EQ(b.element(1).where().key, "description.b[1]");
  EXPECT_EQ(b.element(1).as_int(), 2);
}

TEST_F(InputLimits, DeepNestingIsADepthErrorWithALocationNotABadFile) {
  for (const int depth : {100, 5000}) {
    write("extra.yaml", "\ndescription: " + std::string(static_cast<std::size_t>(depth), '[') +
                            std::string(static_cast<std::size_t>(depth), ']') + "\n");
    const InputError e = error();
    EXPECT_EQ(e.where().file, path("extra.yaml")) << e.what();
    EXPECT_EQ(e.where().line, 2) << e.what();
    EXPECT_NE(e.message().find("k_max_config_depth"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("bad file"), std::string::npos) << e.what();
  }
}

TEST_F(InputLimits, AnIncludeOfADeviceOrADirectoryIsRefusedAtTheIncludeKey) {
  fs::create_directory(dir_ / "folder.yaml");
  for (const std::string& target : {std::string("/dev/zero"), path("folder.yaml")}) {
    edit("include: [extra.yaml]", "include: [extra.yaml, " + target + "]");
    const InputError e = error();
    expect_at(e, path("mission.yaml"), 2, "include[1]", "only regular files are read");
    EXPECT_NE(e.message().find(target), std::string::npos) << e.what();
  }
}

TEST_F(InputLimits, ACsvFileThatIsADeviceADirectoryOrMissingIsRefusedAtItsFileKey) {
  fs::create_directory(dir_ / "folder.csv");
  fs::create_symlink("/dev/zero", dir_ / "zero.csv");
  const std::string key = "vehicle.stages[0].motors[0].thrust_curve.file";
  for (const std::string name : {"zero.csv", "folder.csv", "thrust_typo.csv"}) {
    edit("thrust.csv", name);
    const InputError e = error();
    expect_at(e, path("mission.yaml"), 13, key, name);
  }
  edit("thrust.csv", "zero.csv");
  EXPECT_NE(error().message().find("a character device"), std::string::npos);
}

TEST_F(InputLimits, AFileLargerThanTheLimitIsRefusedUnread) {
  { std::ofstream(dir_ / "huge.csv") << k_thrust; }
  fs::resize_file(dir_ / "huge.csv", k_max_input_file_bytes + 1);  // sparse: nothing written
  edit("thrust.csv", "huge.csv");
  const InputError e = error();
  expect_at(e, path("mission.yaml"), 13, "vehicle.stages[0].motors[0].thrust_curve.file",
            "k_max_input_file_bytes");
}

TEST_F(InputLimits, ACsvFileWithANulByteIsAnErrorAtItsLine) {
  using namespace std::string_literals;
  write("thrust.csv", "time [s], thrust [kN]\n0, 1\n1, 1\x00\x01zz\n2, 0\n"s);
  const InputError e = error();
  EXPECT_EQ(e.where().file, path("thrust.csv")) << e.what();
  EXPECT_EQ(e.where().line, 3) << e.what();
  EXPECT_NE(e.message().find("NUL"), std::string::npos) << e.what();
  // The key that named the table is in the message.
  EXPECT_NE(e.message().find("mission.yaml:13"), std::string::npos) << e.what();
}

TEST_F(InputLimits, ACsvColumnThatNoTableReadsIsRefusedAtTheFileKey) {
  write("thrust.csv", "time [s], thrust [kN], thrust_sl [kN]\n0, 1, 1\n2, 0, 0\n");
  const InputError e = error();
  expect_at(e, path("mission.yaml"), 13, "vehicle.stages[0].motors[0].thrust_curve.file",
            "column 'thrust_sl'");
}

TEST_F(InputLimits, ASecondYamlDocumentIsRefusedAtItsStart) {
  write("extra.yaml", "description: one\n---\nname: two\n");
  const InputError e = error();
  EXPECT_EQ(e.where().file, path("extra.yaml")) << e.what();
  EXPECT_EQ(e.where().line, 2) << e.what();
  EXPECT_NE(e.message().find("second YAML document"), std::string::npos) << e.what();
}

TEST_F(InputLimits, TextThatIsNotUtf8IsRefusedAtItsKey) {
  edit("name: limits",
       "name: \"lim\xff"
       "its\"");
  expect_at(error(), path("mission.yaml"), 1, "name", "not UTF-8");
  edit("name: limits",
       "name: limits\nna\xfe"
       "me: x");
  EXPECT_NE(error().message().find("a key that is not UTF-8"), std::string::npos);
  write("mission.yaml", k_mission);
  write("thrust.csv", "time [s], thr\xc3\x28ust [kN]\n0, 1\n2, 0\n");
  const InputError csv = error();
  EXPECT_EQ(csv.where().file, path("thrust.csv")) << csv.what();
  EXPECT_EQ(csv.where().line, 1) << csv.what();
}

TEST_F(InputLimits, ALongBadValueIsEchoedCut) {
  edit("max_time: 10 s", "max_time: 10 " + std::string(1'000'000, 'x'));
  const InputError e = error();
  EXPECT_EQ(e.where().key, "simulation.max_time") << e.what();
  EXPECT_LT(std::string(e.what()).size(), 1000u);
  EXPECT_NE(e.message().find("more bytes)"), std::string::npos) << e.what();
}

TEST_F(InputLimits, AnOutputGridOfTooManyRowsIsRefusedNamingTheKeysAndTheLimit) {
  edit("interval: 1 s", "interval: 1e-9 s");
  expect_at(error(), path("mission.yaml"), 16, "simulation.output.interval", "k_max_output_rows");
  edit("max_time: 10 s", "max_time: 1e8 s");
  const InputError e = error({"simulation.integrator.method=dopri5"});
  expect_at(e, path("mission.yaml"), 16, "simulation.output.interval", "simulation.max_time");
  // Events only (interval 0) asks for no grid at all.
  edit("interval: 1 s", "interval: 0 s");
  EXPECT_NO_THROW(load_mission(dir_ / "mission.yaml"));
}

TEST_F(InputLimits, AFixedStepBelowMinStepOrTakingTooManyStepsIsRefused) {
  edit("step: 0.01 s", "step: 1e-12 s");
  expect_at(error(), path("mission.yaml"), 15, "simulation.integrator.step", "min_step");
  edit("max_time: 10 s", "max_time: 1e8 s");
  const InputError e = error({"simulation.output.interval=0"});
  expect_at(e, path("mission.yaml"), 15, "simulation.integrator.step", "k_max_steps_per_phase");
  EXPECT_NE(e.message().find("simulation.max_time"), std::string::npos) << e.what();
  // A phase's own fixed step is checked too, at the phase's key.
  write("mission.yaml", k_mission);
  const InputError phase = error({"phases[0].integrator={step: 1e-7 s}"});
  EXPECT_EQ(phase.where().key, "phases[0].integrator.step") << phase.what();
  EXPECT_NE(phase.message().find("k_max_steps_per_phase"), std::string::npos) << phase.what();
  // An adaptive method's step is only its first try: no step count follows from it.
  EXPECT_NO_THROW(load_mission(dir_ / "mission.yaml",
                               std::vector<std::string>{"simulation.integrator.method=dopri5"}));
}

TEST_F(InputLimits, TheLimitsAreFiniteAndSized) {
  EXPECT_EQ(k_max_input_file_bytes, 64u << 20);
  EXPECT_EQ(k_max_config_nodes, 1'000'000u);
  EXPECT_EQ(k_max_config_depth, 64u);
  EXPECT_EQ(sim::k_max_steps_per_phase, 10'000'000);
  EXPECT_EQ(sim::k_max_output_rows, 1'000'000.0);
  EXPECT_EQ(sim::SimulationConfig{}.max_steps_per_phase, sim::k_max_steps_per_phase);
}

}  // namespace
}  // namespace simspace::io
