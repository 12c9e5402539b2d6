/// The `guidance:` key of a phase read into steering laws (io/guidance_loader.hpp): the
/// interpolation method of a steering table, and bad input named by file, line and key.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/guidance_loader.hpp"
#include "simspace/math/interp/table.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::io {
namespace {

/// Agreement of the commanded angle with the table's own interpolation: both evaluate the
/// same cubic, so only the round-off of the DCM and its decomposition (~1e-15 rad) remains.
constexpr double k_angle_tol_rad = 1e-12;
/// The feed-forward rate is the table's derivative evaluated the same way.
constexpr double k_rate_tol_rad_s = 1e-12;

constexpr double k_deg = 3.14159265358979323846 / 180.0;

/// A pitch table with uneven nodes, where Akima's cubic and the chords differ visibly.
const std::vector<double> k_times_s = {0.0, 10.0, 25.0, 40.0, 70.0, 100.0};
const std::vector<double> k_pitch_deg = {89.0, 80.0, 62.0, 50.0, 35.0, 30.0};

std::shared_ptr<const guidance::SteeringLaw> steering(const std::string& method_line) {
  const std::string yaml =
      "guidance:\n"
      "  euler_angles:\n"
      "    times: [0 s, 10 s, 25 s, 40 s, 70 s, 100 s]\n"
      "    pitch: [89 deg, 80 deg, 62 deg, 50 deg, 35 deg, 30 deg]\n"
      "    ends: hold\n" +
      method_line;
  const ConfigNode root = parse_config(yaml, "steering_table.yaml");
  auto law = read_steering(root.at("guidance"), 0.0);
  root.require_all_used();
  return law;
}

/// The pitch angle and the body pitch rate commanded at phase time t (launch-inertial frame
/// equal to ECI, yaw and roll zero).
std::array<double, 2> pitch_at(const guidance::SteeringLaw& law, double t_s) {
  guidance::GuidanceInput in;
  in.t_phase_s = t_s;
  in.t_s = t_s;
  const guidance::AttitudeCommand c = law.command(in);
  const Vec3 angles = math::euler_from_dcm(math::EulerSequence::zyx, c.dcm_body_from_eci);
  return {angles[1], c.omega_body_rad_s[1]};
}

interp::Table1D pitch_table(interp::Method method) {
  std::vector<double> pitch_rad;
  for (double p : k_pitch_deg) pitch_rad.push_back(p * k_deg);
  interp::Axis time{"time", "s", k_times_s, interp::Extrapolation::clamp};
  return interp::Table1D("pitch", {time}, pitch_rad, method, "rad");
}

TEST(SteeringTableMethod, AkimaGivesTheAkimaInterpolatedAngleBetweenNodes) {
  const auto law = steering("    method: akima\n");
  const interp::Table1D akima = pitch_table(interp::Method::akima);
  const interp::Table1D linear = pitch_table(interp::Method::linear);
  for (double t : {5.0, 17.5, 31.0, 55.0, 88.0}) {
    SCOPED_TRACE(t);
    const auto [pitch, rate] = pitch_at(*law, t);
    EXPECT_NEAR(pitch, akima(t), k_angle_tol_rad);
    EXPECT_NEAR(rate, akima.derivative(t), k_rate_tol_rad_s);
  }
  // Not the chord: between 10 s and 25 s Akima's cubic departs from it by 0.054 deg at 17.5 s,
  // five orders of magnitude above the agreement with the cubic.
  constexpr double k_off_chord_rad = 0.01 * k_deg;
  EXPECT_GT(std::abs(pitch_at(*law, 17.5)[0] - linear(17.5)), k_off_chord_rad);
}

TEST(SteeringTableMethod, LinearIsTheDefaultAndTheNodesAreKept) {
  const auto plain = steering("");
  const auto linear = steering("    method: linear\n");
  const interp::Table1D chords = pitch_table(interp::Method::linear);
  for (double t : {0.0, 5.0, 17.5, 40.0, 99.0}) {
    EXPECT_NEAR(pitch_at(*plain, t)[0], chords(t), k_angle_tol_rad) << t;
    EXPECT_EQ(pitch_at(*plain, t)[0], pitch_at(*linear, t)[0]) << t;
  }
  const auto akima = steering("    method: akima\n");
  EXPECT_NEAR(pitch_at(*akima, 25.0)[0], 62.0 * k_deg, k_angle_tol_rad);
  // Held outside the table: the end angle, no rate.
  EXPECT_NEAR(pitch_at(*akima, 120.0)[0], 30.0 * k_deg, k_angle_tol_rad);
  EXPECT_EQ(pitch_at(*akima, 120.0)[1], 0.0);
}

TEST(SteeringTableMethod, AnUnknownMethodIsAnInputErrorNamingTheKey) {
  try {
    steering("    method: cubic_spline\n");
    FAIL() << "an unknown method was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "steering_table.yaml");
    EXPECT_EQ(e.where().line, 6);
    EXPECT_NE(e.where().key.find("method"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("akima"), std::string::npos) << e.what();
  }
  // A method the table has too few nodes for (lagrange5 needs six) is named too.
  const ConfigNode short_table = parse_config(
      "guidance: {euler_angles: {times: [0 s, 10 s, 20 s], pitch: [89 deg, 80 deg, 70 deg],\n"
      "                          method: lagrange5}}\n",
      "short_table.yaml");
  try {
    read_steering(short_table.at("guidance"), 0.0);
    FAIL() << "three nodes accepted for lagrange5";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "short_table.yaml");
    EXPECT_NE(e.where().key.find("method"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simspace::io
