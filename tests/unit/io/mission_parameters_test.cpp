/// Parameter handles (io/mission_parameters.hpp): a value applied through a handle gives the
/// mission a build from the edited tree gives, a phase's key rebuilds only that phase, and a
/// rejected value leaves the handles usable.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/mission_parameters.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;

constexpr double k_deg = std::numbers::pi / 180.0;

fs::path slv3() { return testing::source_dir() / "examples" / "slv3" / "mission.yaml"; }

/// The SLV-3 mission in 3-DOF up to the end of its pitch-over (fast, and steered by the key
/// under test).
ConfigNode short_slv3() {
  const std::vector<std::string> set{"simulation.dof=3", "simulation.max_time=40 s"};
  return load_config(slv3(), set);
}

/// The final state of a flight of `mission`.
sim::RunResult fly(std::shared_ptr<const sim::MissionConfig> mission) {
  const sim::FlightModel model(std::move(mission));
  return sim::run_mission(model);
}

/// The same tree with `key` set to `value_si` written in `si_unit` (rad for an angle: a plain
/// number is not an angle), built from scratch.
std::shared_ptr<sim::MissionConfig> built_with(ConfigNode tree, const std::string& key,
                                               double value_si, const char* si_unit) {
  node_at_path(tree, key, SourceLocation{"test", 0, key})
      .merge(
          ConfigNode::make_scalar(fmt::format("{:.17g} {}", value_si, si_unit), SourceLocation{}));
  return build_mission(tree);
}

void expect_same_flight(const sim::RunResult& a, const sim::RunResult& b) {
  ASSERT_EQ(a.trajectory.rows.size(), b.trajectory.rows.size());
  // Bit for bit: the two missions are built from the same tree values.
  EXPECT_EQ(a.trajectory.rows.back(), b.trajectory.rows.back());
}

TEST(MissionParameters, APhaseKeyGivesTheFlightOfAMissionBuiltFromTheEditedTree) {
  const std::string key = "phases[1].guidance.pitch_kick.angle";
  MissionParameters params(short_slv3(), {key}, "problem.yaml");
  const auto before = params.mission();
  const auto mission = params.apply(std::vector<double>{12.0 * k_deg});
  // Only the phase that holds the key was built again; the vehicle is the same object.
  EXPECT_EQ(mission->vehicle, before->vehicle);
  EXPECT_NE(mission->phases[1].steering, before->phases[1].steering);
  EXPECT_EQ(mission->phases[2].steering, before->phases[2].steering);
  expect_same_flight(fly(mission), fly(built_with(short_slv3(), key, 12.0 * k_deg, "rad")));
  // The kick angle changed the flight (the test would pass trivially otherwise).
  EXPECT_NE(fly(mission).trajectory.rows.back(), fly(before).trajectory.rows.back());
}

TEST(MissionParameters, AKeyOutsideThePhasesRebuildsTheMission) {
  const std::string key = "launch.azimuth";
  MissionParameters params(short_slv3(), {key}, "problem.yaml");
  const auto before = params.mission();
  const auto mission = params.apply(std::vector<double>{100.0 * k_deg});
  EXPECT_NE(mission->vehicle, before->vehicle);
  EXPECT_DOUBLE_EQ(mission->launch.azimuth_rad, 100.0 * k_deg);
  expect_same_flight(fly(mission), fly(built_with(short_slv3(), key, 100.0 * k_deg, "rad")));
}

TEST(MissionParameters, AnUnchangedValueCostsNoBuild) {
  MissionParameters params(short_slv3(), {"phases[1].guidance.pitch_kick.angle"}, "p.yaml");
  const auto first = params.apply(std::vector<double>{14.0 * k_deg});
  EXPECT_EQ(params.apply(std::vector<double>{14.0 * k_deg}), first);
}

TEST(MissionParameters, ARejectedValueThrowsAndTheHandlesStayUsable) {
  const std::string key = "phases[1].guidance.pitch_kick.rate";
  MissionParameters params(short_slv3(), {key}, "problem.yaml");
  EXPECT_THROW(params.apply(std::vector<double>{std::nan("")}), InputError);
  const auto mission = params.apply(std::vector<double>{2.0 * k_deg});
  expect_same_flight(fly(mission), fly(built_with(short_slv3(), key, 2.0 * k_deg, "rad/s")));
}

TEST(MissionParameters, BadKeysAndCountsAreInputErrors) {
  EXPECT_THROW(MissionParameters(short_slv3(), {"phases[1].guidance"}, "p.yaml"), InputError);
  MissionParameters params(short_slv3(), {"launch.azimuth"}, "p.yaml");
  EXPECT_THROW(params.apply(std::vector<double>{1.0, 2.0}), InputError);
}

}  // namespace
}  // namespace simspace::io

namespace simspace::io {
namespace {

TEST(MissionParameters, APhaseAddressedByNameIsThePhaseOfThatIndex) {
  // phases[pitch_kick] is phases[1] of the SLV-3 mission: the same handle, the same phase.
  const ConfigNode tree = short_slv3();
  const std::string name = tree.at("phases").element(1).at("name").as_string();
  const std::string by_name = "phases[" + name + "].guidance.pitch_kick.angle";
  MissionParameters params(short_slv3(), {by_name}, "problem.yaml");
  EXPECT_EQ(params.phase_of(0), 1);
  const auto mission = params.apply(std::vector<double>{12.0 * k_deg});
  expect_same_flight(fly(mission), fly(built_with(short_slv3(), "phases[1].guidance.pitch_kick.angle",
                                                  12.0 * k_deg, "rad")));
  // An override by name reaches the same node.
  ConfigNode edited = short_slv3();
  apply_override(edited, by_name + "=12 deg");
  EXPECT_EQ(edited.at("phases").element(1).at("guidance").at("pitch_kick").at("angle").as_string(),
            "12 deg");
  EXPECT_EQ(canonical_path(edited, by_name, SourceLocation{}), "phases[1].guidance.pitch_kick.angle");
}

TEST(MissionParameters, AnUnknownElementNameListsTheNames) {
  ConfigNode tree = short_slv3();
  try {
    apply_override(tree, "phases[no_such_phase].end.time=1 s");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no element named 'no_such_phase'"), std::string::npos) << what;
    EXPECT_NE(what.find(tree.at("phases").element(0).at("name").as_string()), std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace simspace::io
