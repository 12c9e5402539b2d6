/// EarthPositionBlock against earth-relative kinematics worked out by hand: ECEF is ECI turned
/// by the earth's angle about z, the earth-relative velocity is v - w_e x r (eq. 4-6), and the
/// NED frame's rows are the local north, east and down directions.

#include "simspace/dynamics/earth_position_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;
using testing::rows;

constexpr double k_pi = std::numbers::pi;
constexpr double k_earth_rate_rad_s = 7.292115e-5;  // WGS-84
constexpr double k_radius_m = 6378137.0;
// Positions of ~6.4e6 m turned by a DCM: a few roundings of 1e-16 relative (~1e-9 m), plus
// cos(pi/2) of a rounded pi/2 (6e-17) times the radius (~4e-10 m).
constexpr double k_position_tol_m = 1e-6;
// Velocities of ~7e3 m/s, and w_e r ~ 465 m/s: rounding ~1e-12 m/s.
constexpr double k_velocity_tol_m_s = 1e-9;
// Angles from atan2 of rounded coordinates; DCM entries of unit size.
constexpr double k_angle_tol_rad = 1e-12;
constexpr double k_dcm_tol = 1e-12;
// geodetic_from_ecef is documented to ~1e-8 m in altitude (the sphere is exact to rounding).
constexpr double k_altitude_tol_m = 1e-6;

/// A point 1 km above the equator on the ECI x axis, moving mostly east.
const Vec3 k_r_equator_eci(k_radius_m + 1000.0, 0.0, 0.0);
const Vec3 k_v_eci(50.0, 7000.0, 30.0);

EarthPositionBlock sphere_block(const FlightVariables& v) {
  return EarthPositionBlock(v, EarthRotation{k_earth_rate_rad_s, 0.0},
                            math::Ellipsoid::sphere(k_radius_m));
}

TEST(EarthPositionBlock, DeclaresThePositionAndVelocityAsItsOnlyInputs) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(
      EarthPositionBlock(v, EarthRotation{k_earth_rate_rad_s, 0.0}, math::Ellipsoid::wgs84()),
      "earth_position", {v.r_eci, v.v_eci},
      {v.r_ecef, v.v_ecef, v.latitude, v.longitude, v.altitude, v.dcm_ned_from_eci, v.v_ned});
}

/// The NED rows in ECI of a point on the ECI x axis at the equator (whatever the earth's
/// angle): north = z, east = y, down = -x.
const Mat3 k_ned_on_eci_x = rows({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0});

TEST(EarthPositionBlock, AtTheEquatorAtTimeZeroEcefIsEci) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.r_eci, k_r_equator_eci);
  f.set(v.v_eci, k_v_eci);
  f.evaluate(sphere_block(v), 0.0);
  const double x = k_r_equator_eci.x();
  expect_near(f.vec3(v.r_ecef), k_r_equator_eci, k_position_tol_m, "r_ecef");
  // w_e x r = (0, 0, w) x (x, 0, 0) = (0, w x, 0) (eq. 4-6): only the east component changes.
  const Vec3 v_rel(50.0, 7000.0 - k_earth_rate_rad_s * x, 30.0);
  expect_near(f.vec3(v.v_ecef), v_rel, k_velocity_tol_m_s, "v_ecef");
  EXPECT_NEAR(f.scalar(v.latitude), 0.0, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.longitude), 0.0, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.altitude), 1000.0, k_altitude_tol_m);
  expect_near(f.mat3(v.dcm_ned_from_eci), k_ned_on_eci_x, k_dcm_tol, "dcm_ned_from_eci");
  // NED components: north = z, east = y, down = -x of the earth-relative velocity.
  expect_near(f.vec3(v.v_ned), Vec3(30.0, v_rel.y(), -50.0), k_velocity_tol_m_s, "v_ned");
}

TEST(EarthPositionBlock, AfterAQuarterTurnTheSameEciPointIsAtLongitudeMinus90) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.r_eci, k_r_equator_eci);
  f.set(v.v_eci, k_v_eci);
  const double t_quarter_s = 0.5 * k_pi / k_earth_rate_rad_s;
  f.evaluate(sphere_block(v), t_quarter_s);
  const double x = k_r_equator_eci.x();
  // C_ecef_eci = rot_z(90 deg) = [[0, 1, 0], [-1, 0, 0], [0, 0, 1]] (passive).
  expect_near(f.vec3(v.r_ecef), Vec3(0.0, -x, 0.0), k_position_tol_m, "r_ecef");
  // C (v - w x r) with v - w x r = (50, 7000 - w x, 30).
  const double east_m_s = 7000.0 - k_earth_rate_rad_s * x;
  expect_near(f.vec3(v.v_ecef), Vec3(east_m_s, -50.0, 30.0), k_velocity_tol_m_s, "v_ecef");
  EXPECT_NEAR(f.scalar(v.latitude), 0.0, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.longitude), -0.5 * k_pi, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.altitude), 1000.0, k_altitude_tol_m);
  // The local frame of the point, seen from ECI, has not moved; nor have the NED components.
  expect_near(f.mat3(v.dcm_ned_from_eci), k_ned_on_eci_x, k_dcm_tol, "dcm_ned_from_eci");
  expect_near(f.vec3(v.v_ned), Vec3(30.0, east_m_s, -50.0), k_velocity_tol_m_s, "v_ned");
}

TEST(EarthPositionBlock, LatitudeLongitudeAltitudeAndNedRowsOnASphere) {
  // 2 km above latitude 30 deg, longitude 45 deg, at t = 0 (ECEF = ECI), no motion.
  const double lat = k_pi / 6.0, lon = k_pi / 4.0, radius_m = k_radius_m + 2000.0;
  const Vec3 r =
      radius_m * Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.r_eci, r);
  f.set(v.v_eci, Vec3(0.0, 0.0, 0.0));
  const EarthPositionBlock block(v, EarthRotation{0.0, 0.0}, math::Ellipsoid::sphere(k_radius_m));
  f.evaluate(block);
  EXPECT_NEAR(f.scalar(v.latitude), lat, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.longitude), lon, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.altitude), 2000.0, k_altitude_tol_m);
  // On a sphere down is -r/|r|, east is z x r normalised, north = east x down (N x E = D).
  const Vec3 down = -r / radius_m;
  const Vec3 z_cross_r(-r.y(), r.x(), 0.0);
  const Vec3 east = z_cross_r / std::hypot(r.x(), r.y());
  const Vec3 north = testing::cross(east, down);
  expect_near(f.mat3(v.dcm_ned_from_eci), rows(north, east, down), k_dcm_tol, "dcm_ned_from_eci");
}

TEST(EarthPositionBlock, AtTheWgs84NorthPoleTheAltitudeIsAboveThePolarRadius) {
  // b = a (1 - f), WGS-84 a = 6378137 m, 1/f = 298.257223563 (NIMA TR8350.2).
  const double b_m = 6378137.0 * (1.0 - 1.0 / 298.257223563);
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.r_eci, Vec3(0.0, 0.0, b_m + 500.0));
  f.set(v.v_eci, Vec3(1.0, 2.0, 3.0));
  const EarthPositionBlock block(v, EarthRotation{k_earth_rate_rad_s, 0.0},
                                 math::Ellipsoid::wgs84());
  f.evaluate(block);
  EXPECT_NEAR(f.scalar(v.latitude), 0.5 * k_pi, k_angle_tol_rad);
  EXPECT_NEAR(f.scalar(v.longitude), 0.0, k_angle_tol_rad);  // 0 on the axis
  EXPECT_NEAR(f.scalar(v.altitude), 500.0, k_altitude_tol_m);
  // On the axis w_e x r = 0: the earth-relative velocity is the inertial one.
  expect_near(f.vec3(v.v_ecef), Vec3(1.0, 2.0, 3.0), k_velocity_tol_m_s, "v_ecef");
  // At lat 90, lon 0: north = (-1, 0, 0), east = (0, 1, 0), down = (0, 0, -1).
  expect_near(f.mat3(v.dcm_ned_from_eci), rows({-1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}),
              k_dcm_tol, "dcm_ned_from_eci");
  expect_near(f.vec3(v.v_ned), Vec3(-1.0, 2.0, -3.0), k_velocity_tol_m_s, "v_ned");
}

}  // namespace
}  // namespace simspace::dynamics
