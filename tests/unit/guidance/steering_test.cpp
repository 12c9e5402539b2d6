#include "simspace/guidance/steering.hpp"

#include <gtest/gtest.h>

#include <initializer_list>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "simspace/core/error.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::guidance {
namespace {

constexpr double k_pi = std::numbers::pi;
/// Attitudes built from a handful of sines and cosines: a few ulps of rounding per element.
constexpr double k_dcm_tol = 1e-13;
/// Central difference of the commanded attitude with step k_fd_step_s: truncation
/// h^2 |d3C/dt3| / 6 < 1e-11 for rates below 0.1 rad/s, rounding eps / h ~ 2e-12.
constexpr double k_fd_step_s = 1e-4;
constexpr double k_fd_rate_tol = 1e-9;

/// NED at geodetic (lat 0, lon 0) with ECI = ECEF (t = 0): north = +z, east = +y, down = -x.
/// Written out by hand so that the test does not rest on math/frames.
Mat3 ned_from_eci_at_equator() {
  Mat3 c;
  c << 0, 0, 1,  //
      0, 1, 0,   //
      -1, 0, 0;
  return c;
}

GuidanceInput pad_input() {
  GuidanceInput in;
  in.dcm_ned_from_eci = ned_from_eci_at_equator();
  in.dcm_launch_i_from_eci = ned_from_eci_at_equator();
  return in;
}

/// Body rate of the commanded frame from a central difference in time: dC/dt = -skew(w) C.
Vec3 rate_by_finite_difference(const SteeringLaw& law, GuidanceInput in) {
  const double t0 = in.t_phase_s;
  const double tm0 = in.t_s;
  in.t_phase_s = t0 + k_fd_step_s;
  in.t_s = tm0 + k_fd_step_s;
  const Mat3 plus = law.command(in).dcm_body_from_eci;
  in.t_phase_s = t0 - k_fd_step_s;
  in.t_s = tm0 - k_fd_step_s;
  const Mat3 minus = law.command(in).dcm_body_from_eci;
  in.t_phase_s = t0;
  in.t_s = tm0;
  const Mat3 mid = law.command(in).dcm_body_from_eci;
  const Mat3 w = -(plus - minus) / (2.0 * k_fd_step_s) * mid.transpose();
  return Vec3(0.5 * (w(2, 1) - w(1, 2)), 0.5 * (w(0, 2) - w(2, 0)), 0.5 * (w(1, 0) - w(0, 1)));
}

Vec3 body_x_in_eci(const AttitudeCommand& cmd) {
  return cmd.dcm_body_from_eci.row(0).transpose();
}
Vec3 body_y_in_eci(const AttitudeCommand& cmd) {
  return cmd.dcm_body_from_eci.row(1).transpose();
}
Vec3 body_z_in_eci(const AttitudeCommand& cmd) {
  return cmd.dcm_body_from_eci.row(2).transpose();
}

TEST(VerticalRise, BodyXIsLocalUpAtTheEquatorAndBodyZPointsDownrange) {
  const VerticalRise law({.launch_azimuth_rad = 0.5 * k_pi});  // due east
  const AttitudeCommand cmd = law.command(pad_input());
  // Up at (0, 0) is +x_eci; downrange east is +y_eci; right of east (south) is -z_eci.
  EXPECT_LT((body_x_in_eci(cmd) - Vec3::UnitX()).norm(), k_dcm_tol);
  EXPECT_LT((body_z_in_eci(cmd) - Vec3::UnitY()).norm(), k_dcm_tol);
  EXPECT_LT((body_y_in_eci(cmd) + Vec3::UnitZ()).norm(), k_dcm_tol);
  EXPECT_EQ(cmd.omega_body_rad_s, Vec3::Zero());
}

TEST(PitchRate, PitchAfterTIsStartPitchPlusRateTimesT) {
  constexpr double k_az = 0.3;
  constexpr double k_rate = -0.01;
  constexpr double k_t = 12.0;
  GuidanceInput in = pad_input();
  in.dcm_body_from_eci_at_phase_start =
      VerticalRise({.launch_azimuth_rad = k_az}).command(in).dcm_body_from_eci;
  in.t_phase_s = k_t;
  const PitchRate law({.launch_azimuth_rad = k_az, .pitch_rate_rad_s = k_rate, .roll_rad = 0.0});
  const AttitudeCommand cmd = law.command(in);
  const double expected = 0.5 * k_pi + k_rate * k_t;
  EXPECT_NEAR(launch_inertial_pitch_rad(cmd.dcm_body_from_eci, in.dcm_launch_i_from_eci), expected,
              k_dcm_tol);
  // Body x = cos(pitch) downrange + sin(pitch) up, downrange = cos(az) north + sin(az) east.
  const Mat3 eci_from_ned = in.dcm_ned_from_eci.transpose();
  const Vec3 downrange = eci_from_ned * Vec3(std::cos(k_az), std::sin(k_az), 0.0);
  const Vec3 up = eci_from_ned * Vec3(0.0, 0.0, -1.0);
  const Vec3 x_expected = std::cos(expected) * downrange + std::sin(expected) * up;
  EXPECT_LT((body_x_in_eci(cmd) - x_expected).norm(), k_dcm_tol);
  // A pure pitch: the command rate is about body y only, and the pitch plane is the launch
  // plane (body y stays horizontal, perpendicular to downrange).
  EXPECT_LT((cmd.omega_body_rad_s - Vec3(0.0, k_rate, 0.0)).norm(), k_dcm_tol);
  EXPECT_NEAR(body_y_in_eci(cmd).dot(downrange), 0.0, k_dcm_tol);
  EXPECT_NEAR(body_y_in_eci(cmd).dot(up), 0.0, k_dcm_tol);
  EXPECT_LT((rate_by_finite_difference(law, in) - cmd.omega_body_rad_s).norm(), k_fd_rate_tol);
}

TEST(PitchKick, TurnsByTheKickAngleThenHolds) {
  constexpr double k_kick = 0.05;
  constexpr double k_rate = 0.01;
  GuidanceInput in = pad_input();
  in.dcm_body_from_eci_at_phase_start =
      VerticalRise({.launch_azimuth_rad = 1.0}).command(in).dcm_body_from_eci;
  const PitchKick law(
      {.launch_azimuth_rad = 1.0, .kick_angle_rad = k_kick, .kick_rate_rad_s = k_rate});
  in.t_phase_s = 2.0;  // mid-kick
  AttitudeCommand cmd = law.command(in);
  EXPECT_NEAR(launch_inertial_pitch_rad(cmd.dcm_body_from_eci, in.dcm_launch_i_from_eci),
              0.5 * k_pi - 2.0 * k_rate, k_dcm_tol);
  EXPECT_NEAR(cmd.omega_body_rad_s.y(), -k_rate, k_dcm_tol);
  in.t_phase_s = 20.0;  // after the kick (it ends at 5 s)
  cmd = law.command(in);
  EXPECT_NEAR(launch_inertial_pitch_rad(cmd.dcm_body_from_eci, in.dcm_launch_i_from_eci),
              0.5 * k_pi - k_kick, k_dcm_tol);
  EXPECT_EQ(cmd.omega_body_rad_s, Vec3::Zero());
  EXPECT_THROW(PitchKick({.kick_angle_rad = 0.1, .kick_rate_rad_s = 0.0}), InputError);
}

TEST(GravityTurn, BodyXAlongRelativeVelocityGivesZeroIncidence) {
  GuidanceInput in;
  // An arbitrary local NED (not the identity) and an air-relative velocity climbing north-east.
  in.dcm_ned_from_eci = math::dcm_from_euler321(0.4, -0.7, 1.9);
  in.v_rel_ned_m_s = Vec3(300.0, 200.0, -800.0);
  for (const double roll : {0.0, 0.6}) {
    const GravityTurn law({.launch_azimuth_rad = 0.2, .roll_rad = roll});
    const AttitudeCommand cmd = law.command(in);
    const Vec3 v_body = cmd.dcm_body_from_eci * in.dcm_ned_from_eci.transpose() * in.v_rel_ned_m_s;
    const double alpha = std::atan2(v_body.z(), v_body.x());
    const double beta = std::asin(v_body.y() / v_body.norm());
    EXPECT_NEAR(alpha, 0.0, k_dcm_tol);
    EXPECT_NEAR(beta, 0.0, k_dcm_tol);
    EXPECT_GT(v_body.x(), 0.0);
    // The roll about the velocity is the configured one: for a 3-2-1 attitude body y has the
    // down component sin(roll) cos(pitch), pitch = flight-path angle of v_rel.
    const Vec3 y_ned = in.dcm_ned_from_eci * body_y_in_eci(cmd);
    const double gamma = std::atan2(800.0, std::hypot(300.0, 200.0));
    EXPECT_NEAR(y_ned.z(), std::sin(roll) * std::cos(gamma), k_dcm_tol);
  }
}

TEST(GravityTurn, VerticalVelocityUsesTheLaunchAzimuthAndZeroSpeedKeepsTheAttitude) {
  GuidanceInput in = pad_input();
  in.v_rel_ned_m_s = Vec3(0.0, 0.0, -50.0);
  const GravityTurn law({.launch_azimuth_rad = 0.5 * k_pi});
  const AttitudeCommand vertical = law.command(in);
  const AttitudeCommand rise = VerticalRise({.launch_azimuth_rad = 0.5 * k_pi}).command(in);
  EXPECT_LT((vertical.dcm_body_from_eci - rise.dcm_body_from_eci).norm(), k_dcm_tol);
  in.v_rel_ned_m_s = Vec3::Zero();
  in.dcm_body_from_eci = math::dcm_from_euler321(0.1, 0.2, 0.3);
  EXPECT_EQ(law.command(in).dcm_body_from_eci, in.dcm_body_from_eci);
}

/// A point mass over a spherical rotating earth, for the gravity turn's feed-forward rate.
struct TurnState {
  Vec3 r_eci_m;
  Vec3 v_eci_m_s;
};

constexpr double k_mu_m3_s2 = 3.986004418e14;
constexpr double k_earth_rate_rad_s = 7.292115e-5;

/// Local NED of a sphere at the sub-point of r, written out by hand: down = -r/|r|, east
/// = z x up normalised, north = up x east... i.e. rows (north, east, down).
Mat3 spherical_ned_from_eci(const Vec3& r_eci_m) {
  const Vec3 up = r_eci_m.normalized();
  const Vec3 east = Vec3::UnitZ().cross(up).normalized();
  const Vec3 north = up.cross(east);
  Mat3 c;
  c.row(0) = north.transpose();
  c.row(1) = east.transpose();
  c.row(2) = -up.transpose();
  return c;
}

GuidanceInput turn_input(const TurnState& s, const Vec3& wind_ned_m_s) {
  GuidanceInput in;
  const Vec3 omega(0.0, 0.0, k_earth_rate_rad_s);
  in.r_eci_m = s.r_eci_m;
  in.v_eci_m_s = s.v_eci_m_s;
  in.dcm_ned_from_eci = spherical_ned_from_eci(s.r_eci_m);
  in.v_rel_ned_m_s = in.dcm_ned_from_eci * (s.v_eci_m_s - omega.cross(s.r_eci_m)) - wind_ned_m_s;
  in.gravity_eci_m_s2 = -k_mu_m3_s2 * s.r_eci_m / std::pow(s.r_eci_m.norm(), 3);
  in.earth_rate_rad_s = k_earth_rate_rad_s;
  return in;
}

/// One RK4 step of r'' = g + f x_rel: gravity plus an along-relative-velocity force per unit
/// mass f (thrust minus drag at zero incidence), with the wind constant in the local NED.
TurnState propagate(const TurnState& s, double dt_s, double f_m_s2, const Vec3& wind_ned_m_s) {
  auto deriv = [&](const TurnState& x) {
    const GuidanceInput in = turn_input(x, wind_ned_m_s);
    const Vec3 x_rel = (in.dcm_ned_from_eci.transpose() * in.v_rel_ned_m_s).normalized();
    return TurnState{x.v_eci_m_s, in.gravity_eci_m_s2 + f_m_s2 * x_rel};
  };
  auto axpy = [](const TurnState& x, double h, const TurnState& d) {
    return TurnState{x.r_eci_m + h * d.r_eci_m, x.v_eci_m_s + h * d.v_eci_m_s};
  };
  const TurnState k1 = deriv(s);
  const TurnState k2 = deriv(axpy(s, 0.5 * dt_s, k1));
  const TurnState k3 = deriv(axpy(s, 0.5 * dt_s, k2));
  const TurnState k4 = deriv(axpy(s, dt_s, k3));
  return TurnState{
      s.r_eci_m + dt_s / 6.0 * (k1.r_eci_m + 2.0 * k2.r_eci_m + 2.0 * k3.r_eci_m + k4.r_eci_m),
      s.v_eci_m_s +
          dt_s / 6.0 * (k1.v_eci_m_s + 2.0 * k2.v_eci_m_s + 2.0 * k3.v_eci_m_s + k4.v_eci_m_s)};
}

TEST(GravityTurn, FeedForwardRateIsTheTurnRateOfTheRelativeVelocity) {
  // 20 km above a 6371 km sphere at 30 deg latitude, air-relative velocity 800 m/s climbing at
  // 40 deg on heading 100 deg, a 15 m/s cross wind; thrust minus drag 30 m/s^2 along v_rel.
  // The truth is the central difference of the command along the propagated trajectory: it
  // sees the whole motion (thrust included), the law only gravity and the frame rates.
  constexpr double k_step_s = 1e-3;  // truncation ~ h^2 w^3 / 6 < 1e-12, rounding eps/h ~ 2e-13
  constexpr double k_rate_tol = 1e-9;
  constexpr double k_thrust_m_s2 = 30.0;
  const Vec3 wind_ned(5.0, -15.0, 0.0);
  const double lat = 30.0 * k_pi / 180.0;
  const double lon = 0.4;
  const Vec3 up(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  TurnState s{(6371e3 + 20e3) * up, Vec3::Zero()};
  const Mat3 c_ned = spherical_ned_from_eci(s.r_eci_m);
  const double gamma = 40.0 * k_pi / 180.0;
  const double heading = 100.0 * k_pi / 180.0;
  const Vec3 v_rel_ned = 800.0 * Vec3(std::cos(gamma) * std::cos(heading),
                                      std::cos(gamma) * std::sin(heading), -std::sin(gamma));
  s.v_eci_m_s = c_ned.transpose() * (v_rel_ned + wind_ned) +
                Vec3(0.0, 0.0, k_earth_rate_rad_s).cross(s.r_eci_m);

  for (const double roll : {0.0, 0.8}) {
    const GravityTurn law({.launch_azimuth_rad = 0.0, .roll_rad = roll});
    const Mat3 plus =
        law.command(turn_input(propagate(s, k_step_s, k_thrust_m_s2, wind_ned), wind_ned))
            .dcm_body_from_eci;
    const Mat3 minus =
        law.command(turn_input(propagate(s, -k_step_s, k_thrust_m_s2, wind_ned), wind_ned))
            .dcm_body_from_eci;
    const AttitudeCommand mid = law.command(turn_input(s, wind_ned));
    const Mat3 w = -(plus - minus) / (2.0 * k_step_s) * mid.dcm_body_from_eci.transpose();
    const Vec3 fd(0.5 * (w(2, 1) - w(1, 2)), 0.5 * (w(0, 2) - w(2, 0)),
                  0.5 * (w(1, 0) - w(0, 1)));
    // The turn is about 1e-2 rad/s here: the test is not passed by a zero rate.
    EXPECT_GT(fd.norm(), 5e-3);
    EXPECT_LT((mid.omega_body_rad_s - fd).norm(), k_rate_tol) << "roll " << roll;
  }
}

TEST(LinearTangent, PitchFollowsTheFormulaInPhaseOrMissionTime) {
  constexpr double k_a = 1.3;
  constexpr double k_b = 0.012;
  GuidanceInput in = pad_input();
  in.t_s = 150.0;
  in.t_phase_s = 40.0;
  for (const TimeOrigin origin : {TimeOrigin::phase, TimeOrigin::mission}) {
    const LinearTangent law(
        {.launch_azimuth_rad = 0.7, .a = k_a, .b_per_s = k_b, .time_origin = origin});
    const double t = origin == TimeOrigin::phase ? in.t_phase_s : in.t_s;
    const AttitudeCommand cmd = law.command(in);
    EXPECT_NEAR(launch_inertial_pitch_rad(cmd.dcm_body_from_eci, in.dcm_launch_i_from_eci),
                std::atan(k_a - k_b * t), k_dcm_tol);
    EXPECT_LT((rate_by_finite_difference(law, in) - cmd.omega_body_rad_s).norm(), k_fd_rate_tol);
  }
}

TEST(BilinearTangent, PitchIsTheAngleOfNumeratorAndDenominatorAndRateMatches) {
  GuidanceInput in = pad_input();
  in.t_phase_s = 25.0;
  const BilinearTangent law(
      {.launch_azimuth_rad = 1.2, .a1 = 2.0, .b1_per_s = -0.05, .a2 = 1.0, .b2_per_s = 0.02});
  const AttitudeCommand cmd = law.command(in);
  const double tan_expected = (2.0 - 0.05 * 25.0) / (1.0 + 0.02 * 25.0);
  EXPECT_NEAR(launch_inertial_pitch_rad(cmd.dcm_body_from_eci, in.dcm_launch_i_from_eci),
              std::atan(tan_expected), k_dcm_tol);
  EXPECT_LT((rate_by_finite_difference(law, in) - cmd.omega_body_rad_s).norm(), k_fd_rate_tol);
}

TEST(HoldAttitude, HoldsThePhaseStartOrTheGivenLaunchInertialAttitude) {
  GuidanceInput in = pad_input();
  in.dcm_body_from_eci_at_phase_start = math::dcm_from_euler321(0.3, 0.2, -0.1);
  in.dcm_body_from_eci = Mat3::Identity();
  EXPECT_EQ(HoldAttitude::at_phase_start().command(in).dcm_body_from_eci,
            in.dcm_body_from_eci_at_phase_start);
  const AttitudeCommand cmd = HoldAttitude::launch_inertial(0.5, 1.0, 0.0).command(in);
  EXPECT_NEAR(launch_inertial_pitch_rad(cmd.dcm_body_from_eci, in.dcm_launch_i_from_eci), 1.0,
              k_dcm_tol);
  EXPECT_EQ(cmd.omega_body_rad_s, Vec3::Zero());
}

TEST(SteeringLaws, WithoutARateTheAttitudeIsTheSameBitForBitAndTheRateIsLeftZero) {
  // A 3-DOF flight reads the attitude alone (needs_rate = false): the laws that skip their
  // feed-forward must not change the attitude they command.
  GuidanceInput in = pad_input();
  in.dcm_ned_from_eci = math::dcm_from_euler321(0.4, -0.7, 1.9);
  in.v_rel_ned_m_s = Vec3(300.0, 200.0, -800.0);
  in.v_eci_m_s = Vec3(100.0, 7000.0, 300.0);
  in.r_eci_m = Vec3(6.4e6, 1e5, 2e5);
  in.t_phase_s = 20.0;
  in.dcm_body_from_eci_at_phase_start =
      VerticalRise({.launch_azimuth_rad = 0.3}).command(in).dcm_body_from_eci;
  EulerAngleTableConfig table;
  table.times_s = {0.0, 10.0, 30.0};
  table.angles_rad = {Vec3(0.2, 1.5, 0.0), Vec3(0.2, 1.3, 0.1), Vec3(0.4, 0.9, 0.1)};
  const GravityTurn turn({.launch_azimuth_rad = 0.2, .roll_rad = 0.6});
  const PitchRate pitch({.launch_azimuth_rad = 0.3, .pitch_rate_rad_s = -0.01, .roll_rad = 0.0});
  const EulerAngleTable euler(table);
  for (const SteeringLaw* law : std::initializer_list<const SteeringLaw*>{&turn, &pitch, &euler}) {
    GuidanceInput no_rate = in;
    no_rate.needs_rate = false;
    const AttitudeCommand full = law->command(in);
    const AttitudeCommand attitude = law->command(no_rate);
    EXPECT_EQ(attitude.dcm_body_from_eci, full.dcm_body_from_eci);
    EXPECT_GT(full.omega_body_rad_s.norm(), 0.0) << "the case must have a rate to skip";
    EXPECT_EQ(attitude.omega_body_rad_s, Vec3::Zero());
  }
}

TEST(EulerAngleTable, InterpolatesLinearlyAndHonoursTheEndsPolicy) {
  EulerAngleTableConfig config;
  config.times_s = {0.0, 10.0, 30.0};
  config.angles_rad = {Vec3(0.2, 1.5, 0.0), Vec3(0.2, 1.3, 0.1), Vec3(0.4, 0.9, 0.1)};
  GuidanceInput in = pad_input();
  in.t_phase_s = 20.0;  // halfway through the second segment
  const EulerAngleTable law(config);
  const AttitudeCommand cmd = law.command(in);
  const Mat3 expected = math::dcm_from_euler321(0.3, 1.1, 0.1) * in.dcm_launch_i_from_eci;
  EXPECT_LT((cmd.dcm_body_from_eci - expected).norm(), k_dcm_tol);
  EXPECT_LT((rate_by_finite_difference(law, in) - cmd.omega_body_rad_s).norm(), k_fd_rate_tol);
  in.t_phase_s = 31.0;
  EXPECT_THROW(law.command(in), InputError);
  config.ends = TableEnds::hold;
  const AttitudeCommand held = EulerAngleTable(config).command(in);
  EXPECT_LT(
      (held.dcm_body_from_eci - math::dcm_from_euler321(0.4, 0.9, 0.1) * in.dcm_launch_i_from_eci)
          .norm(),
      k_dcm_tol);
  EXPECT_EQ(held.omega_body_rad_s, Vec3::Zero());
  config.times_s = {0.0, 0.0, 1.0};
  EXPECT_THROW(EulerAngleTable{config}, InputError);
}

TEST(EulerRateTable, ConstantPitchRateIntegratesToTheAnalyticAttitude) {
  constexpr double k_yaw0 = 0.5;
  constexpr double k_pitch0 = 1.2;
  constexpr double k_roll0 = 0.1;
  constexpr double k_rate = -0.02;
  EulerRateTableConfig config;
  config.times_s = {0.0, 10.0, 20.0};
  config.rates_rad_s = {Vec3(0.0, k_rate, 0.0), Vec3(0.0, k_rate, 0.0)};
  GuidanceInput in = pad_input();
  // Initial angles from the phase-start attitude (no initial_angles_rad given).
  in.dcm_body_from_eci_at_phase_start =
      math::dcm_from_euler321(k_yaw0, k_pitch0, k_roll0) * in.dcm_launch_i_from_eci;
  in.t_phase_s = 15.0;
  const EulerRateTable law(config);
  const AttitudeCommand cmd = law.command(in);
  const double pitch = k_pitch0 + k_rate * 15.0;
  const Mat3 expected = math::dcm_from_euler321(k_yaw0, pitch, k_roll0) * in.dcm_launch_i_from_eci;
  EXPECT_LT((cmd.dcm_body_from_eci - expected).norm(), k_dcm_tol);
  // 3-2-1 kinematics with only pitch' = k_rate: (p, q, r) = (0, pitch' cos roll, -pitch' sin roll).
  const Vec3 q_expected(0.0, k_rate * std::cos(k_roll0), -k_rate * std::sin(k_roll0));
  EXPECT_LT((cmd.omega_body_rad_s - q_expected).norm(), k_dcm_tol);
}

TEST(EulerRateTable, CommandRateIsTheDerivativeOfTheIntegratedAttitude) {
  EulerRateTableConfig config;
  config.times_s = {0.0, 5.0, 20.0};
  config.rates_rad_s = {Vec3(0.03, -0.02, 0.05), Vec3(-0.01, -0.04, 0.02)};
  config.initial_angles_rad = Vec3(0.3, 0.8, -0.2);
  GuidanceInput in = pad_input();
  in.t_phase_s = 12.0;
  const EulerRateTable law(config);
  EXPECT_LT((rate_by_finite_difference(law, in) - law.command(in).omega_body_rad_s).norm(),
            k_fd_rate_tol);
  // Angles at 12 s: initial + 5 s of the first rates + 7 s of the second.
  const Vec3 angles =
      *config.initial_angles_rad + 5.0 * config.rates_rad_s[0] + 7.0 * config.rates_rad_s[1];
  const Mat3 expected =
      math::dcm_from_euler321(angles[0], angles[1], angles[2]) * in.dcm_launch_i_from_eci;
  EXPECT_LT((law.command(in).dcm_body_from_eci - expected).norm(), k_dcm_tol);
}

TEST(EulerRateTable, PaperPitchYawRollSequenceUsesTheCorrectedQcFormulas) {
  // Paper §2.3 prints q_c for the pitch (theta), yaw (psi), roll (phi) sequence 2-3-1 (the
  // sequence of its eq. 31). Derived: q1 = phi' + theta' sin psi,
  // q2 = theta' cos psi cos phi + psi' sin phi, q3 = -theta' cos psi sin phi + psi' cos phi.
  // The printed q1 and q3 have the opposite sign on the theta' term.
  const double dtheta = -0.03, dpsi = 0.02, dphi = 0.05;
  EulerRateTableConfig config;
  config.sequence = math::EulerSequence::yzx;
  config.times_s = {0.0, 10.0};
  config.rates_rad_s = {Vec3(dtheta, dpsi, dphi)};
  config.initial_angles_rad = Vec3(0.7, 0.25, -0.4);
  const EulerRateTable law(config);
  GuidanceInput in = pad_input();
  in.t_phase_s = 1.0;  // angles = initial + 1 s of rates
  // The body rates do not depend on the first angle (theta = 0.7 + dtheta here).
  const double psi = 0.25 + dpsi, phi = -0.4 + dphi;
  const Vec3 q = law.command(in).omega_body_rad_s;
  const Vec3 derived(dphi + dtheta * std::sin(psi),
                     dtheta * std::cos(psi) * std::cos(phi) + dpsi * std::sin(phi),
                     -dtheta * std::cos(psi) * std::sin(phi) + dpsi * std::cos(phi));
  EXPECT_LT((q - derived).norm(), k_dcm_tol);
  const Vec3 printed(dphi - dtheta * std::sin(psi),
                     dtheta * std::cos(psi) * std::cos(phi) + dpsi * std::sin(phi),
                     dtheta * std::cos(psi) * std::sin(phi) + dpsi * std::cos(phi));
  EXPECT_GT((rate_by_finite_difference(law, in) - printed).norm(), 1e-3);
  EXPECT_LT((rate_by_finite_difference(law, in) - derived).norm(), k_fd_rate_tol);
}

TEST(EulerRateTable, RejectsBadTables) {
  EulerRateTableConfig config;
  config.times_s = {0.0, 1.0, 2.0};
  config.rates_rad_s = {Vec3::Zero()};
  EXPECT_THROW(EulerRateTable{config}, InputError);
  config.rates_rad_s = {Vec3::Zero(), Vec3::Zero()};
  config.reference = EulerReference::local_ned;
  EXPECT_THROW(EulerRateTable{config}, InputError);
}

TEST(Spin, SuperimposesARollAboutBodyX) {
  constexpr double k_spin = 2.0;
  GuidanceInput in = pad_input();
  in.t_phase_s = 0.4;
  const auto inner = std::make_shared<const LinearTangent>(
      LinearTangentConfig{.launch_azimuth_rad = 0.3, .a = 1.0, .b_per_s = 0.01});
  const Spin law(inner, {.spin_rate_rad_s = k_spin});
  const AttitudeCommand base = inner->command(in);
  const AttitudeCommand cmd = law.command(in);
  EXPECT_LT((body_x_in_eci(cmd) - body_x_in_eci(base)).norm(), k_dcm_tol);
  EXPECT_NEAR(body_y_in_eci(cmd).dot(body_y_in_eci(base)), std::cos(k_spin * 0.4), k_dcm_tol);
  EXPECT_NEAR(cmd.omega_body_rad_s.x(), k_spin, k_dcm_tol);
  // The spin rate is large: the central-difference truncation grows as (2 rad/s)^3 h^2 / 6.
  constexpr double k_spin_fd_tol = 1e-7;
  EXPECT_LT((rate_by_finite_difference(law, in) - cmd.omega_body_rad_s).norm(), k_spin_fd_tol);
  EXPECT_THROW(Spin(nullptr, {}), InputError);
}

TEST(SteeringLaw, NonFiniteTimeIsANumericalError) {
  GuidanceInput in = pad_input();
  in.t_phase_s = std::nan("");
  EXPECT_THROW(HoldAttitude::at_phase_start().command(in), NumericalError);
}

}  // namespace
}  // namespace simspace::guidance
