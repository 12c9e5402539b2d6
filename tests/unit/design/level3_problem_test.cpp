// The level-3 problem files a design writes (docs/design.md, "Level 3"): the orbit posed as
// constraints that are smooth at the target, the limits, and the profile's variables driving
// each stage's propellant and dry mass together.

#include <gtest/gtest.h>

#include <string>

#include "simspace/design/level3_problem.hpp"

namespace simspace::design {
namespace {

DesignRequirements requirements(double perigee_m, double apogee_m) {
  DesignRequirements r;
  r.file = "req.yaml";
  r.payload_kg = 100.0;
  r.payload_lower_kg = 25.0;
  r.payload_upper_kg = 400.0;
  r.target.perigee_altitude_m = perigee_m;
  r.target.apogee_altitude_m = apogee_m;
  r.target.inclination_rad = 0.5;
  for (double eps : {0.1, 0.2}) {
    StageRequirement s;
    s.name = eps == 0.1 ? "lower" : "upper";
    s.structural_ratio = eps;
    r.stages.push_back(s);
  }
  r.trajectory.push_back({"kick", "phases[1].guidance.pitch_kick.angle", "2 deg", "9 deg", "", {}});
  r.limits.max_dynamic_pressure_pa = 50e3;
  r.limits.min_propellant_reserve_kg = 20.0;
  r.level3.push_back(Level3Pass{});
  return r;
}

Level3State state_of(const DesignRequirements& r) {
  Level3State s;
  s.stages = {{8000.0, 889.0}, {2000.0, 500.0}};
  s.payload_kg = 100.0;
  s.initial.assign(r.trajectory.size(), "");
  return s;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Level3Problem, ANearCircularTargetIsASemiMajorAxisAndAnEccentricityBound) {
  const DesignRequirements r = requirements(400e3, 400.5e3);
  const std::string t = level3_problem_text(r, r.level3[0], state_of(r), "m.yaml", Level3Step::trajectory);
  EXPECT_TRUE(has(t, "variable: orbit_a, at: end, equals: 6778.387000 km"));  // 6378.137 + 400.25
  EXPECT_TRUE(has(t, "variable: orbit_e, at: end, max:"));
  EXPECT_FALSE(has(t, "perigee_altitude"));
  EXPECT_TRUE(has(t, "variable: orbit_i"));
  EXPECT_TRUE(has(t, "objective: {maximise: payload}"));
  EXPECT_TRUE(has(t, "variable: qbar, max: 50 kPa"));
  EXPECT_TRUE(has(t, "variable: propellant, at: end, min: 20 kg"));
}

TEST(Level3Problem, AnEllipticTargetIsItsPerigeeAndApogee) {
  const DesignRequirements r = requirements(200e3, 800e3);
  const std::string t = level3_problem_text(r, r.level3[0], state_of(r), "m.yaml", Level3Step::trajectory);
  EXPECT_TRUE(has(t, "variable: perigee_altitude, at: end, equals: 200.000000 km"));
  EXPECT_TRUE(has(t, "variable: apogee_altitude, at: end, equals: 800.000000 km"));
  EXPECT_FALSE(has(t, "orbit_e"));
}

TEST(Level3Problem, TheProfileMovesEachStagesDryMassWithItsPropellantAndMinimisesLiftOffMass) {
  const DesignRequirements r = requirements(400e3, 400e3);
  const std::string t = level3_problem_text(r, r.level3[0], state_of(r), "m.yaml", Level3Step::profile);
  // dry = eps / (1 - eps) propellant: 1/9 and 1/4.
  EXPECT_TRUE(has(t, "{key: \"vehicle.stages[0].dry.mass\", coefficient: 0.111111111111}"));
  EXPECT_TRUE(has(t, "{key: \"vehicle.stages[1].dry.mass\", coefficient: 0.25}"));
  EXPECT_TRUE(has(t, "mode: offset"));
  EXPECT_TRUE(has(t, "objective: {minimise: mass, at: start"));
  EXPECT_TRUE(has(t, "\"vehicle.items[0].mass\": 100 kg"));  // the payload held
  EXPECT_FALSE(has(t, "variable: orbit_i"));  // the inclination is the trajectory's
  EXPECT_FALSE(has(t, "pitch_kick"));         // the trajectory values are held
}

}  // namespace
}  // namespace simspace::design

namespace simspace::design {
namespace {

TEST(Level3Problem, TheJointStepFreesTheTrajectoryAndTheLoadsTogetherAgainstTheWholeOrbit) {
  const DesignRequirements r = requirements(400e3, 400e3);
  const std::string t = level3_problem_text(r, r.level3[0], state_of(r), "m.yaml", Level3Step::joint);
  EXPECT_TRUE(has(t, "pitch_kick"));                               // V'
  EXPECT_TRUE(has(t, "vehicle.stages[1].propellant.mass"));        // V''
  EXPECT_FALSE(has(t, "name: payload,"));                          // held at the requirement
  EXPECT_TRUE(has(t, "\"vehicle.items[0].mass\": 100 kg"));
  EXPECT_TRUE(has(t, "objective: {minimise: mass, at: start"));
  EXPECT_TRUE(has(t, "variable: orbit_i"));                        // the azimuth is free again
}

}  // namespace
}  // namespace simspace::design
