// The steering laws of orbital flight: the explicit program's direction and rate, prograde,
// and an attitude held in LVLH, against values worked out by hand.

#include "simspace/guidance/orbital_steering.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace simspace::guidance {
namespace {

constexpr double k_tol = 1e-12;

/// NED at (lat 0, lon 0) with ECI = ECEF: north = +z, east = +y, down = -x.
GuidanceInput equator_input() {
  GuidanceInput in;
  in.dcm_ned_from_eci << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  in.r_eci_m = Vec3(7.0e6, 0.0, 0.0);
  in.v_eci_m_s = Vec3(0.0, 7.5e3, 0.0);
  return in;
}

TEST(OrbitalSteering, TheProgramPointsAlongItsPrimerAndTurnsAtItsRate) {
  flow::SteeringProgram p;
  p.valid = true;
  p.t_ref_s = 100.0;
  p.lambda = Vec3(0.0, 1.0, 0.0);                 // east
  p.lambda_dot_per_s = Vec3(0.01, 0.0, 0.0);      // turning up (+x is up here)
  // At t = 110 s: u = (0.1, 1, 0) / |.|, du/dt = (I - u u^T) lambda_dot / |primer|.
  const Vec3 u = p.direction(110.0);
  EXPECT_NEAR((u - Vec3(0.1, 1.0, 0.0).normalized()).norm(), 0.0, k_tol);
  const double n = std::sqrt(1.01);
  const Vec3 expected = (Vec3(0.01, 0.0, 0.0) - u * u.x() * 0.01) / n;
  EXPECT_NEAR((p.direction_rate_per_s(110.0) - expected).norm(), 0.0, k_tol);

  GuidanceInput in = equator_input();
  in.t_s = 110.0;
  in.steering_program = p;
  const AttitudeCommand c = ExplicitSteering(0.0).command(in);
  // Body x (the first row of C_body_from_eci) along u; body y horizontal (no roll).
  EXPECT_NEAR((c.dcm_body_from_eci.row(0).transpose() - u).norm(), 0.0, k_tol);
  EXPECT_NEAR(c.dcm_body_from_eci.row(1).x(), 0.0, k_tol);
  // The rate: u x du/dt, about body y (pitching up), |du/dt|.
  EXPECT_NEAR(c.omega_body_rad_s.norm(), expected.norm(), k_tol);
  EXPECT_NEAR(std::abs(c.omega_body_rad_s.y()), expected.norm(), k_tol);
}

TEST(OrbitalSteering, WithoutAProgramTheCurrentAttitudeIsHeld) {
  GuidanceInput in = equator_input();
  in.dcm_body_from_eci = math::dcm_from_euler321(0.3, 0.2, 0.1);
  const AttitudeCommand c = ExplicitSteering(0.0).command(in);
  EXPECT_NEAR((c.dcm_body_from_eci - in.dcm_body_from_eci).norm(), 0.0, k_tol);
}

TEST(OrbitalSteering, ProgradePointsAlongTheInertialVelocity) {
  GuidanceInput in = equator_input();
  in.v_eci_m_s = Vec3(300.0, 7.5e3, 100.0);
  in.gravity_eci_m_s2 = Vec3(-8.1, 0.0, 0.0);
  const AttitudeCommand c = Prograde(0.0).command(in);
  const Vec3 u = in.v_eci_m_s.normalized();
  EXPECT_NEAR((c.dcm_body_from_eci.row(0).transpose() - u).norm(), 0.0, k_tol);
  // Gravity turns v at (I - u u^T) g / |v|: the rate is u x that.
  const Vec3 u_dot = (in.gravity_eci_m_s2 - u * u.dot(in.gravity_eci_m_s2)) / in.v_eci_m_s.norm();
  EXPECT_NEAR((c.omega_body_rad_s - c.dcm_body_from_eci * u.cross(u_dot)).norm(), 0.0, k_tol);
}

TEST(OrbitalSteering, LvlhAxesAndRateAreTheOrbitsFrame) {
  // r along +x, v along +y: LVLH z = -x (to the centre), y = -z (against r x v = +z),
  // x = y x z = +y (along v).
  const Mat3 c = dcm_lvlh_from_eci(Vec3(7.0e6, 0.0, 0.0), Vec3(0.0, 7.5e3, 0.0));
  Mat3 expected;
  expected << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  EXPECT_NEAR((c - expected).norm(), 0.0, k_tol);
  const GuidanceInput in = equator_input();
  const AttitudeCommand zero = LvlhAttitude(0.0, 0.0, 0.0).command(in);
  EXPECT_NEAR((zero.dcm_body_from_eci - expected).norm(), 0.0, k_tol);
  // The orbit rate v / r about the orbit normal (-y of LVLH = -y of the body here).
  EXPECT_NEAR(zero.omega_body_rad_s.y(), -7.5e3 / 7.0e6, k_tol);
  // A 10 deg pitch up from LVLH raises body x out of the horizontal by 10 deg.
  const AttitudeCommand up =
      LvlhAttitude(0.0, 10.0 * std::numbers::pi / 180.0, 0.0).command(in);
  EXPECT_NEAR(up.dcm_body_from_eci.row(0).x(), std::sin(10.0 * std::numbers::pi / 180.0), k_tol);
}

}  // namespace
}  // namespace simspace::guidance
