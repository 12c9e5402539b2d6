/// IncidenceBlock: the air-relative velocity turned into body axes, v_b = C_body_eci C_ned_eci^T
/// v_air_ned, and the angles of eq. 11-12 of (u, v, w): alpha = atan2(w, u), beta = asin(v / V),
/// alpha_p = atan2(w, u), alpha_y = atan2(v, u), alpha_total = atan2(sqrt(v^2 + w^2), u).

#include "simspace/dynamics/incidence_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;
using testing::rows;

// Velocities of ~500 m/s through two rotations: a few roundings of 1e-16 relative.
constexpr double k_velocity_tol_m_s = 1e-11;
// atan2 / asin of rounded components.
constexpr double k_angle_tol_rad = 1e-14;

/// C_ned_from_eci of a frame turned 0.3 rad about ECI z (passive rot_z, written out).
Mat3 ned_from_eci() {
  const double c = std::cos(0.3), s = std::sin(0.3);
  return rows({c, s, 0.0}, {-s, c, 0.0}, {0.0, 0.0, 1.0});
}

/// A workspace with a body pitched 90 deg up from the local NED frame, so that body
/// (x, y, z) = (-down, east, north) of the air-relative velocity `v_air_ned`.
FlightWorkspace pitched_up_with(const Vec3& v_air_ned) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.dcm_ned_from_eci, ned_from_eci());
  f.set(v.dcm_body_from_eci, Mat3(testing::pitched_up() * ned_from_eci()));
  f.set(v.v_air_ned, v_air_ned);
  f.evaluate(IncidenceBlock(v));
  return f;
}

TEST(IncidenceBlock, ReadsTheTwoAttitudesAndTheAirVelocity) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(IncidenceBlock(v), "incidence",
                    {v.dcm_body_from_eci, v.dcm_ned_from_eci, v.v_air_ned},
                    {v.v_air_body, v.alpha, v.beta, v.alpha_p, v.alpha_y, v.alpha_total});
}

TEST(IncidenceBlock, AnglesOfAClimbingBodyInAHandMadeWind) {
  // Climbing at 500 m/s with 30 m/s north and 40 m/s east of air-relative velocity:
  // v_b = (500, 40, 30), V^2 = 250000 + 1600 + 900 = 252500, sqrt(v^2 + w^2) = 50.
  const FlightWorkspace f = pitched_up_with(Vec3(30.0, 40.0, -500.0));
  const FlightVariables& v = f.v();
  expect_near(f.vec3(v.v_air_body), Vec3(500.0, 40.0, 30.0), k_velocity_tol_m_s, "v_air_body");
  EXPECT_NEAR(f.scalar(v.alpha), std::atan(30.0 / 500.0), k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.beta), std::asin(40.0 / std::sqrt(252500.0)), k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.alpha_p), std::atan(30.0 / 500.0), k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.alpha_y), std::atan(40.0 / 500.0), k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.alpha_total), std::atan(50.0 / 500.0), k_angle_tol_rad);
}

TEST(IncidenceBlock, TotalIncidenceBeyond90DegreesForAnAirflowFromBehind) {
  // Falling tail first: v_b = (-100, 0, 100); alpha_total = atan2(100, -100) = 135 deg.
  const FlightWorkspace f = pitched_up_with(Vec3(100.0, 0.0, 100.0));
  const FlightVariables& v = f.v();
  expect_near(f.vec3(v.v_air_body), Vec3(-100.0, 0.0, 100.0), k_velocity_tol_m_s, "v_air_body");
  EXPECT_NEAR(f.scalar(v.alpha_total), 0.75 * std::numbers::pi, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.alpha), 0.75 * std::numbers::pi, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.beta), 0.0, k_angle_tol_rad);
}

TEST(IncidenceBlock, AllAnglesAreZeroWithoutAirspeed) {
  const FlightWorkspace f = pitched_up_with(Vec3(0.0, 0.0, 0.0));
  const FlightVariables& v = f.v();
  for (VarId id : {v.alpha, v.beta, v.alpha_p, v.alpha_y, v.alpha_total}) {
    EXPECT_EQ(f.scalar(id), 0.0) << f.registry().name(id);
  }
}

}  // namespace
}  // namespace simspace::dynamics
