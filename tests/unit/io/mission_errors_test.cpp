// Every kind of bad mission input is an InputError that names the file, the line and the key
// of the offending entry (docs/mission-format.md, "Errors"). Each test edits one line of a
// small valid mission and checks the three parts of the location and the reason.

#include <gtest/gtest.h>

#include <string>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

constexpr const char* k_file = "errors.yaml";

/// A valid mission; each test replaces one of its lines. Line numbers are 1-based.
constexpr const char* k_valid = R"(name: minimal
launch:
  site: {latitude: 0 deg, longitude: 0 deg, altitude: 0 m}
environment:
  gravity: j2
  atmosphere: us76
vehicle:
  stages:
    - name: s1
      dry: {mass: 100 kg, inertia: {xx: 10, yy: 10, zz: 10}}
      propellant: {mass: 50 kg}
      motors:
        - name: m1
          type: solid
          thrust_curve: {time: [0 s, 1 s, 2 s], thrust: [1 kN, 1 kN, 0 kN]}
  aerodynamics:
    - {name: ball, type: body_axis, reference_area: 1, span: 1, chord: 1, drag: 0.1}
simulation:
  integrator: {method: rk4, step: 0.01 s}
  max_time: 10 s
phases:
  - name: burn
    ignite: [m1]
    aerodynamics: ball
    guidance: vertical_rise
    end: {time: 2 s}
)";

/// `k_valid` with line `line` replaced by `text`.
std::string with_line(int line, const std::string& text) {
  std::string yaml = k_valid;
  std::size_t start = 0;
  for (int i = 1; i < line; ++i) start = yaml.find('\n', start) + 1;
  const std::size_t end = yaml.find('\n', start);
  return yaml.replace(start, end - start, text);
}

/// The InputError from building `yaml` (fails the test if none).
InputError error_of(const std::string& yaml) {
  try {
    const ConfigNode root = parse_config(yaml, k_file);
    build_mission(root);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", "none");
}

/// Checks file, line and key of `e`, and that its text contains `reason`.
void expect_at(const InputError& e, int line, const std::string& key, const std::string& reason) {
  EXPECT_EQ(e.where().file, k_file) << e.what();
  EXPECT_EQ(e.where().line, line) << e.what();
  EXPECT_EQ(e.where().key, key) << e.what();
  const std::string what = e.what();
  EXPECT_NE(what.find(reason), std::string::npos) << what;
  // what() is "file:line: key: message"; the three parts are all in the text users see.
  EXPECT_NE(what.find(std::string(k_file) + ":" + std::to_string(line) + ":"), std::string::npos)
      << what;
  EXPECT_NE(what.find(key), std::string::npos) << what;
}

TEST(MissionErrors, TheValidMissionBuilds) {
  const ConfigNode root = parse_config(k_valid, k_file);
  const auto m = build_mission(root);
  EXPECT_EQ(m->phases.size(), 1u);
  EXPECT_EQ(m->vehicle->motor_count(), 1u);
}

TEST(MissionErrors, MissingKey) {
  const InputError e = error_of(with_line(10, "      drymass: {mass: 100 kg}"));
  expect_at(e, 9, "vehicle.stages[0].dry", "missing key 'dry'");
}

TEST(MissionErrors, UnknownGravityModelListsTheValidOnes) {
  const InputError e = error_of(with_line(5, "  gravity: j3"));
  expect_at(e, 5, "environment.gravity", "unknown name 'j3'; expected one of: inverse_square, j2");
}

TEST(MissionErrors, UnknownAtmosphereModel) {
  const InputError e = error_of(with_line(6, "  atmosphere: {us62: {}}"));
  expect_at(e, 6, "environment.atmosphere.us62", "expected one of: us76, none, exponential");
}

TEST(MissionErrors, UnknownGuidanceLaw) {
  const InputError e = error_of(with_line(25, "    guidance: {pitch_over: {rate: 1 deg/s}}"));
  expect_at(e, 25, "phases[0].guidance.pitch_over", "expected one of: none, vertical_rise");
}

TEST(MissionErrors, UnknownAeroModelType) {
  const InputError e = error_of(
      with_line(17, "    - {name: ball, type: missile, reference_area: 1, span: 1, chord: 1}"));
  expect_at(e, 17, "vehicle.aerodynamics[0].type", "expected one of: body_axis, rocket");
}

TEST(MissionErrors, UnknownMotorType) {
  const InputError e = error_of(with_line(14, "          type: hybrid"));
  expect_at(e, 14, "vehicle.stages[0].motors[0].type", "expected one of: solid, liquid");
}

TEST(MissionErrors, NegativeMass) {
  const InputError e = error_of(with_line(11, "      propellant: {mass: -50 kg}"));
  expect_at(e, 11, "vehicle.stages[0].propellant.mass", "expected a mass >= 0 kg, got '-50 kg'");
}

TEST(MissionErrors, NonMonotonicTable) {
  const InputError e = error_of(
      with_line(15, "          thrust_curve: {time: [0 s, 2 s, 1 s], thrust: [1 kN, 1 kN, 0 kN]}"));
  expect_at(e, 15, "vehicle.stages[0].motors[0].thrust_curve.time[2]",
            "time must be strictly increasing: entry 3");
}

TEST(MissionErrors, TableWithTheWrongUnits) {
  const InputError e = error_of(with_line(
      15, "          thrust_curve: {time: [0 s, 1 ft, 2 s], thrust: [1 kN, 1 kN, 0 kN]}"));
  expect_at(e, 15, "vehicle.stages[0].motors[0].thrust_curve.time[1]",
            "expected a time (s), got '1 ft'");
}

TEST(MissionErrors, TableWithTheWrongUnitKey) {
  const InputError e = error_of(with_line(
      15, "          thrust_curve: {time: {values: [0, 1, 2], unit: ft}, thrust: [1, 1, 0]}"));
  expect_at(e, 15, "vehicle.stages[0].motors[0].thrust_curve.time.unit",
            "expected a unit of a time (s), got 'ft'");
}

TEST(MissionErrors, UnknownIntegrator) {
  const InputError e = error_of(with_line(19, "  integrator: {method: rk45, step: 0.01 s}"));
  expect_at(e, 19, "simulation.integrator.method", "unknown integrator 'rk45'; expected one of:");
}

TEST(MissionErrors, PhaseWithAnUnknownAeroModel) {
  const InputError e = error_of(with_line(24, "    aerodynamics: sphere"));
  expect_at(e, 24, "phases[0].aerodynamics",
            "unknown aerodynamic model 'sphere'; vehicle.aerodynamics has: ball");
}

TEST(MissionErrors, PhaseIgnitingAnUnknownMotor) {
  const InputError e = error_of(with_line(23, "    ignite: [m2]"));
  expect_at(e, 23, "phases[0].ignite[0]", "m2");
}

TEST(MissionErrors, PhaseEndingOnTheBurnoutOfAnUnknownMotor) {
  const InputError e = error_of(with_line(26, "    end: {burnout: m9}"));
  expect_at(e, 26, "phases[0].end.burnout", "m9");
}

TEST(MissionErrors, UnusedKeyIsATypo) {
  const InputError e = error_of(with_line(20, "  max_tme: 10 s"));
  expect_at(e, 20, "simulation.max_tme", "unknown key 'simulation.max_tme'");
}

TEST(MissionErrors, UnknownEndCondition) {
  const InputError e = error_of(with_line(26, "    end: {height: 2 km}"));
  expect_at(e, 26, "phases[0].end.height", "unknown end condition 'height'");
}

TEST(MissionErrors, EndOnAnUnknownFlightVariable) {
  const InputError e = error_of(with_line(26, "    end: {variable: {name: qbar, value: 1}}"));
  expect_at(e, 26, "phases[0].end.variable.name", "unknown variable");
}

TEST(MissionErrors, CoefficientTableOverAnUnknownVariable) {
  const InputError e = error_of(with_line(
      17,
      "    - {name: ball, type: body_axis, reference_area: 1, span: 1, chord: 1, drag: {table: "
      "{axes: [{variable: speed, breakpoints: [0, 1]}], values: [0.1, 0.2]}}}"));
  expect_at(e, 17, "vehicle.aerodynamics[0].drag.table.axes[0].variable", "speed");
}

TEST(MissionErrors, ModelChecksAreReportedAtTheirEntry) {
  // The vehicle's own check (a solid grain must match its tank) carries the stage's location.
  const InputError e = error_of(
      with_line(15,
                "          thrust_curve: {time: [0 s, 1 s, 2 s], thrust: [1 kN, 1 kN, 0 kN]}\n"
                "          propellant_mass: 40 kg"));
  expect_at(e, 9, "vehicle.stages[0]", "sum to");
}

}  // namespace
}  // namespace simspace::io
