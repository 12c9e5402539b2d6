// The static walk of the phase sequence (sim::check_sequence) as the loader reports it: each
// fault of the ignitions, cut-offs, jettisons and end conditions is an InputError at the file,
// line and key of the entry that makes it, before anything is flown.

#include <gtest/gtest.h>

#include <string>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/sequence_check.hpp"

namespace simspace::io {
namespace {

constexpr const char* k_file = "sequence.yaml";

/// A valid three-phase mission: a solid first stage, a fairing, a relightable liquid upper
/// stage. The phases (from line 25) are what each test replaces.
constexpr const char* k_vehicle = R"(name: sequence
launch:
  site: {latitude: 0 deg, longitude: 0 deg, altitude: 0 m}
environment: {gravity: j2, atmosphere: us76}
vehicle:
  stages:
    - name: s1
      dry: {mass: 100 kg, inertia: {xx: 10, yy: 10, zz: 10}}
      propellant: {mass: 50 kg}
      motors:
        - {name: m1, type: solid, thrust_curve: {time: [0 s, 2 s], thrust: [5 kN, 5 kN]}}
    - name: s2
      dry: {mass: 20 kg, inertia: {xx: 1, yy: 1, zz: 1}}
      propellant: {mass: 10 kg}
      motors:
        - {name: m2, type: liquid, vacuum_thrust: 1 kN, vacuum_isp: 300 s}
  items:
    - {name: fairing, mass: 5 kg}
  aerodynamics:
    - {name: ball, type: body_axis, reference_area: 1, span: 1, chord: 1, drag: 0.1}
simulation:
  integrator: {method: rk4, step: 0.01 s}
  max_time: 100 s
phases:
)";

/// The phases of the valid mission: burn, coast, upper-stage burn, cut-off, relight.
constexpr const char* k_valid_phases = R"(  - {name: burn, ignite: [m1], guidance: vertical_rise, end: {burnout: m1}}
  - {name: coast, guidance: vertical_rise, end: {time_in_phase: 1 s}}
  - {name: upper, jettison: [s1, fairing], ignite: [m2], guidance: vertical_rise, end: {time_in_phase: 1 s}}
  - {name: upper_coast, cut_off: [m2], guidance: vertical_rise, end: {time_in_phase: 1 s}}
  - {name: relight, ignite: [m2], guidance: vertical_rise, end: {time_in_phase: 1 s}}
)";

constexpr int k_first_phase_line = 25;

/// The InputError of the mission with these phases (fails the test if none).
InputError error_of(const std::string& phases) {
  try {
    build_mission(parse_config(std::string(k_vehicle) + phases, k_file));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << phases;
  return InputError("", "none");
}

void expect_at(const InputError& e, int phase_line, const std::string& key,
               const std::string& reason) {
  EXPECT_EQ(e.where().file, k_file) << e.what();
  EXPECT_EQ(e.where().line, k_first_phase_line + phase_line) << e.what();
  EXPECT_EQ(e.where().key, key) << e.what();
  EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
}

TEST(SequenceErrors, TheValidSequenceHasNoFault) {
  const auto m = build_mission(parse_config(std::string(k_vehicle) + k_valid_phases, k_file));
  EXPECT_TRUE(sim::check_sequence(*m).empty());
}

TEST(SequenceErrors, ABurnoutEndOnAMotorThatIsNotLit) {
  const InputError e = error_of(
      "  - {name: burn, guidance: vertical_rise, end: {burnout: m1}}\n");
  expect_at(e, 0, "phases[0].end.burnout", "motor 'm1' is not burning in this phase");
}

TEST(SequenceErrors, ABurnoutEndOnAMotorThatBurntOutInAnEarlierPhase) {
  const InputError e = error_of(
      "  - {name: burn, ignite: [m1], guidance: vertical_rise, end: {burnout: m1}}\n"
      "  - {name: again, guidance: vertical_rise, end: {burnout: m1}}\n");
  expect_at(e, 1, "phases[1].end.burnout", "not burning");
}

TEST(SequenceErrors, IgnitingAMotorOfAJettisonedStage) {
  const InputError e = error_of(
      "  - {name: burn, ignite: [m1], guidance: vertical_rise, end: {burnout: m1}}\n"
      "  - {name: upper, jettison: [s1], ignite: [m2, m1], guidance: vertical_rise}\n");
  expect_at(e, 1, "phases[1].ignite[1]", "belongs to stage 's1', already jettisoned");
}

TEST(SequenceErrors, JettisoningAPartTwiceInTwoPhases) {
  const InputError e = error_of(
      "  - {name: burn, jettison: [fairing], ignite: [m1], guidance: vertical_rise, end: {burnout: m1}}\n"
      "  - {name: upper, jettison: [fairing], guidance: vertical_rise}\n");
  expect_at(e, 1, "phases[1].jettison[0]", "'fairing' was already jettisoned in phase 'burn'");
}

TEST(SequenceErrors, JettisoningAPartTwiceInOneList) {
  const InputError e = error_of(
      "  - {name: burn, jettison: [fairing, fairing], ignite: [m1], guidance: vertical_rise}\n");
  expect_at(e, 0, "phases[0].jettison[1]", "'fairing' is listed twice");
}

TEST(SequenceErrors, IgnitingABurningMotorAgain) {
  const InputError e = error_of(
      "  - {name: burn, ignite: [m2], guidance: vertical_rise, end: {time_in_phase: 1 s}}\n"
      "  - {name: again, ignite: [m2], guidance: vertical_rise}\n");
  expect_at(e, 1, "phases[1].ignite[0]", "motor 'm2' is already burning");
}

TEST(SequenceErrors, RelightingASolid) {
  const InputError e = error_of(
      "  - {name: burn, ignite: [m1], guidance: vertical_rise, end: {burnout: m1}}\n"
      "  - {name: again, ignite: [m1], guidance: vertical_rise}\n");
  expect_at(e, 1, "phases[1].ignite[0]", "a solid cannot be relit");
}

TEST(SequenceErrors, CuttingOffAMotorThatIsNotBurning) {
  const InputError e = error_of(
      "  - {name: burn, cut_off: [m2], guidance: vertical_rise}\n");
  expect_at(e, 0, "phases[0].cut_off[0]", "motor 'm2' is not burning");
}

TEST(SequenceErrors, AMissionTimeEndAlreadyPast) {
  const InputError e = error_of(
      "  - {name: burn, ignite: [m1], guidance: vertical_rise, end: {time: 2 s}}\n"
      "  - {name: late, guidance: vertical_rise, end: {time: 1.5 s}}\n");
  expect_at(e, 1, "phases[1].end.time", "the end cannot occur");
}

TEST(SequenceErrors, AMachEndWithoutAnAtmosphere) {
  std::string vehicle = k_vehicle;
  vehicle.replace(vehicle.find("atmosphere: us76"), 16, "atmosphere: none");
  try {
    build_mission(parse_config(
        vehicle + "  - {name: burn, ignite: [m1], guidance: vertical_rise, end: {mach: 2}}\n",
        k_file));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    expect_at(e, 0, "phases[0].end.mach", "there is no atmosphere");
  }
}

TEST(SequenceErrors, EveryFaultIsNamedWithItsOwnLine) {
  const InputError e = error_of(
      "  - {name: burn, cut_off: [m1], guidance: vertical_rise, end: {burnout: m2}}\n"
      "  - {name: upper, jettison: [s2, s2], guidance: vertical_rise}\n");
  const std::string what = e.what();
  expect_at(e, 0, "phases[0].cut_off[0]", "motor 'm1' is not burning");
  EXPECT_NE(what.find("\nsequence.yaml:25: phases[0].end.burnout: motor 'm2'"), std::string::npos)
      << what;
  EXPECT_NE(what.find("\nsequence.yaml:26: phases[1].jettison[1]: 's2' is listed twice"),
            std::string::npos)
      << what;
}

}  // namespace
}  // namespace simspace::io
