// The accepted range of each key (io/input_ranges.hpp, docs/mission-format.md), the unit an
// angle needs, and the mass properties a vehicle must have in flight (io/flight_mass_check.hpp):
// each bad value is an InputError at its file, line and key, giving the value and the range in
// the unit it was written in.

#include <gtest/gtest.h>

#include <string>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/mission_loader.hpp"

namespace simspace::io {
namespace {

constexpr const char* k_file = "ranges.yaml";

/// A valid two-stage mission (6-DOF); each test replaces one of its lines (1-based).
constexpr const char* k_valid = R"(name: ranges
launch:
  site: {latitude: 10 deg, longitude: 20 deg, altitude: 5 m}
  azimuth: 90 deg
environment:
  rotation_rate: 7.292115e-5 rad/s
  wind: {constant: {speed: 5 m/s, from: 270 deg}}
vehicle:
  stages:
    - name: s1
      dry: {mass: 100 kg, cg: {x: 1 m}, inertia: {xx: 10 kg*m^2, yy: 60 kg*m^2, zz: 60 kg*m^2}}
      propellant: {mass: 50 kg, cg: {x: 1 m}}
      motors:
        - name: m1
          type: solid
          thrust_curve: {time: [0 s, 1 s, 2 s], thrust: [3 kN, 3 kN, 0 kN]}
    - name: s2
      dry: {mass: 20 kg, cg: {x: 3 m}, inertia: {xx: 1 kg*m^2, yy: 5 kg*m^2, zz: 5 kg*m^2}}
      propellant: {mass: 10 kg, cg: {x: 3 m}}
      motors:
        - {name: m2, type: liquid, vacuum_thrust: 1 kN, vacuum_isp: 300 s}
  aerodynamics:
    - {name: ball, type: body_axis, reference_area: 1 m^2, span: 1 m, chord: 1 m, drag: 0.1}
simulation:
  dof: 6
  integrator: {method: rk4, step: 0.01 s}
  max_time: 10 s
phases:
  - name: burn
    ignite: [m1]
    aerodynamics: ball
    guidance: {pitch_rate: {rate: 1 deg/s}}
    end: {time: 2 s}
  - name: upper
    jettison: [s1]
    ignite: [m2]
    guidance: vertical_rise
    end: {altitude: 100 km}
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
    (void)build_mission(parse_config(yaml, k_file));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return InputError("", "none");
}

/// One bad line: where its error must be and what it must say.
struct BadLine {
  int line;
  std::string text;
  std::string key;
  std::string reason;
};

class OutOfRange : public ::testing::TestWithParam<BadLine> {};

TEST_P(OutOfRange, IsReportedAtItsKeyWithTheRangeInTheUnitWritten) {
  const BadLine& c = GetParam();
  const InputError e = error_of(with_line(c.line, c.text));
  EXPECT_EQ(e.where().file, k_file) << e.what();
  EXPECT_EQ(e.where().line, c.line) << e.what();
  EXPECT_EQ(e.where().key, c.key) << e.what();
  EXPECT_NE(std::string(e.what()).find(c.reason), std::string::npos) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Keys, OutOfRange,
    ::testing::Values(
        BadLine{3, "  site: {latitude: 100 deg, longitude: 20 deg, altitude: 5 m}",
                "launch.site.latitude",
                "expected a geodetic latitude within [-90 deg, 90 deg], got '100 deg'"},
        BadLine{3, "  site: {latitude: 10 deg, longitude: 1000 deg, altitude: 5 m}",
                "launch.site.longitude", "within [-360 deg, 360 deg], got '1000 deg'"},
        BadLine{3, "  site: {latitude: 10 deg, longitude: 20 deg, altitude: 200 km}",
                "launch.site.altitude", "within [-1 km, 100 km], got '200 km'"},
        BadLine{3, "  site: {latitude: 10 deg, longitude: 20 deg, altitude: 1e308 km}",
                "launch.site.altitude", "'1e308 km' is not a finite number once converted"},
        BadLine{4, "  azimuth: 2 rev", "launch.azimuth", "within [-1 rev, 1 rev]"},
        BadLine{6, "  rotation_rate: 1e308 rad/s", "environment.rotation_rate",
                "beyond the largest angular rate accepted, 1000 rad/s"},
        BadLine{6, "  rotation_rate: 1 deg/s", "environment.rotation_rate",
                "within [-0.572958 deg/s, 0.572958 deg/s], got '1 deg/s'"},
        BadLine{7, "  wind: {constant: {speed: 2 km/s, from: 270 deg}}",
                "environment.wind.constant.speed", "a wind speed within [0 km/s, 1 km/s]"},
        BadLine{11, "      dry: {mass: 1e308 kg, cg: {x: 1 m}}", "vehicle.stages[0].dry.mass",
                "beyond the largest mass accepted, 1e+09 kg"},
        BadLine{11, "      dry: {mass: 100 kg, cg: {x: 20 km}}", "vehicle.stages[0].dry.cg.x",
                "a body station within [-10 km, 10 km]"},
        BadLine{11, "      dry: {mass: 100 kg, inertia: {xx: -10 kg*m^2, yy: 60, zz: 60}}",
                "vehicle.stages[0].dry.inertia.xx", "a moment of inertia >= 0 kg*m^2"},
        BadLine{16, "          thrust_curve: {time: [0 s, 1 s, 2 s], thrust: [3 kN, -3 kN, 0 kN]}",
                "vehicle.stages[0].motors[0].thrust_curve.thrust[1]",
                "expected a thrust >= 0 kN, got '-3 kN' (entry 2)"},
        BadLine{21, "        - {name: m2, type: liquid, vacuum_thrust: 1 kN, vacuum_isp: 0 s}",
                "vehicle.stages[1].motors[0].vacuum_isp",
                "a specific impulse within (0 s, 100000 s]"},
        BadLine{21,
                "        - {name: m2, type: liquid, vacuum_thrust: 1 kN, vacuum_isp: 300 s, "
                "throttle: {time: [0 s, 9 s], value: [1, 5]}}",
                "vehicle.stages[1].motors[0].throttle.value[1]",
                "a throttle setting within [0, 1], got '5' (entry 2)"},
        BadLine{23,
                "    - {name: ball, type: body_axis, reference_area: 0 m^2, span: 1 m, chord: 1 m}",
                "vehicle.aerodynamics[0].reference_area", "within (0 m^2, 10000 m^2]"},
        BadLine{26, "  integrator: {method: rk4, step: -0.01 s}", "simulation.integrator.step",
                "an integration step within (0 s, 10000 s]"},
        BadLine{27, "  max_time: 1e9 s", "simulation.max_time",
                "a maximum time within (0 s, 1e+08 s], got '1e9 s'"},
        BadLine{32, "    guidance: {pitch_rate: {rate: 1e300 deg/s}}",
                "phases[0].guidance.pitch_rate.rate", "beyond the largest angular rate accepted"},
        BadLine{32, "    guidance: {pitch_rate: {rate: 400 deg/s}}",
                "phases[0].guidance.pitch_rate.rate", "within [-360 deg/s, 360 deg/s]"},
        BadLine{38, "    end: {altitude: 2e6 km}", "phases[1].end.altitude",
                "an altitude within [-10 km, 1e+06 km]"},
        BadLine{38, "    end: {flight_path_angle: 100 deg}", "phases[1].end.flight_path_angle",
                "within [-90 deg, 90 deg]"}));

TEST(PlainAngles, NeedAUnitAndListsMayGiveOneForAll) {
  const InputError e = error_of(with_line(4, "  azimuth: 90"));
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().key, "launch.azimuth");
  EXPECT_EQ(e.message(), "an angle needs a unit (deg or rad), got the plain number '90'");
  const InputError rate = error_of(with_line(32, "    guidance: {pitch_rate: {rate: 1}}"));
  EXPECT_EQ(rate.where().key, "phases[0].guidance.pitch_rate.rate");
  EXPECT_NE(rate.message().find("an angular rate needs a unit"), std::string::npos);
  // A zero is zero in every unit; a list with one unit takes plain numbers.
  EXPECT_NO_THROW(build_mission(parse_config(with_line(4, "  azimuth: 0"), k_file)));
  const std::string table =
      "    guidance: {euler_angles: {times: [0 s, 2 s], pitch: {values: [90, 80], unit: deg}}}";
  const auto m = build_mission(parse_config(with_line(32, table), k_file));
  EXPECT_EQ(m->phases.size(), 2u);
}

TEST(RangeText, GivesTheEndsInTheUnitTheValueWasWrittenIn) {
  EXPECT_EQ(range_text(ranges::k_latitude, "deg"), "within [-90 deg, 90 deg]");
  EXPECT_EQ(range_text(ranges::k_latitude, ""), "within [-1.5708 rad, 1.5708 rad]");
  EXPECT_EQ(range_text(ranges::k_site_altitude, "km"), "within [-1 km, 100 km]");
  EXPECT_EQ(range_text(ranges::k_part_mass, "t"), ">= 0 t");
  EXPECT_EQ(range_text(ranges::k_mu, ""), "> 0 m^3/s^2");
  EXPECT_EQ(range_text(ranges::k_throttle, ""), "within [0, 1]");
  EXPECT_EQ(range_text(ranges::k_flattening, ""), "within [0, 1)");
  EXPECT_FALSE(ranges::k_step.contains(0.0));
  EXPECT_TRUE(ranges::k_step.contains(1.0e4));
  EXPECT_FALSE(ranges::k_latitude.contains(std::nan("")));
}

TEST(FlightMass, AVehicleWithoutMassIsRefusedAtItsDryMass) {
  EXPECT_NO_THROW(build_mission(parse_config(k_valid, k_file)));
  std::string no_mass = with_line(11, "      dry: {mass: 0 kg}");
  no_mass.replace(no_mass.find("dry: {mass: 20 kg,"), 18, "dry: {mass: 0 kg,");
  const InputError e = error_of(no_mass);
  EXPECT_EQ(e.where().line, 11) << e.what();
  EXPECT_EQ(e.where().key, "vehicle.stages[0].dry.mass") << e.what();
  EXPECT_NE(e.message().find("the vehicle's mass with its tanks empty is 0 kg in phase 'burn'"),
            std::string::npos)
      << e.what();
}

TEST(FlightMass, AMasslessUpperStageIsRefusedInThePhaseThatFliesItAlone) {
  const InputError e = error_of(with_line(18, "      dry: {mass: 0 kg, cg: {x: 3 m}}"));
  EXPECT_EQ(e.where().line, 18) << e.what();
  EXPECT_EQ(e.where().key, "vehicle.stages[1].dry.mass") << e.what();
  EXPECT_NE(e.message().find("in phase 'upper' (attached: s2; jettisoned there: s1)"),
            std::string::npos)
      << e.what();
}

TEST(FlightMass, A6DofVehicleOfPointMassesIsRefusedAndFliesIn3Dof) {
  const std::string point_masses = with_line(18, "      dry: {mass: 20 kg, cg: {x: 3 m}}");
  const InputError e = error_of(point_masses);
  EXPECT_EQ(e.where().line, 18) << e.what();
  EXPECT_EQ(e.where().key, "vehicle.stages[1].dry") << e.what();
  EXPECT_NE(e.message().find("inertia tensor must be positive definite at every instant; in "
                             "phase 'upper'"),
            std::string::npos)
      << e.what();
  EXPECT_NE(e.message().find("with s2 empty its principal moments are 0, 0, 0 kg*m^2"),
            std::string::npos)
      << e.what();
  std::string three_dof = point_masses;
  three_dof.replace(three_dof.find("dof: 6"), 6, "dof: 3");
  EXPECT_NO_THROW(build_mission(parse_config(three_dof, k_file)));
}

TEST(FlightMass, ANonPhysicalPartIsReportedAtItsInertiaWithItsPrincipalMoments) {
  const InputError e = error_of(with_line(
      11, "      dry: {mass: 100 kg, inertia: {xx: 100 kg*m^2, yy: 10 kg*m^2, zz: 10 kg*m^2}}"));
  EXPECT_EQ(e.where().key, "vehicle.stages[0].dry.inertia") << e.what();
  EXPECT_NE(e.message().find("triangle inequality"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("principal moments 10, 10, 100 kg m^2"), std::string::npos)
      << e.what();
}

}  // namespace
}  // namespace simspace::io
