/// Output columns whose frames are easy to get wrong, against hand computations: radar range
/// from a station turning with the earth, and the inertial flight-path angle on a rotating
/// earth.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "free_space_mission.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::sim {
namespace {

constexpr double k_deg = constants::k_deg;
constexpr double k_earth_rate = 7.292115e-5;  // rad/s
constexpr double k_mu = 3.986004418e14;       // m^3/s^2

/// A coasting 3-DOF mission of `duration_s` on a rotating WGS-84 earth with point-mass gravity.
std::shared_ptr<MissionConfig> rotating_earth_coast(double duration_s) {
  auto m = testing::free_space_mission(
      testing::make_vehicle(100.0, 0.0, 0.0, 0.0, Vec3(10, 10, 10)), Dof::three);
  m->environment.gravity = std::make_shared<env::InverseSquareGravity>(k_mu);
  m->environment.mu_m3_s2 = k_mu;
  m->environment.rotation_rate_rad_s = k_earth_rate;
  m->simulation.output_interval_s = 3600.0;
  m->simulation.max_time_s = 2.0 * duration_s;
  PhaseConfig p = testing::phase("coast", "dopri5", 60.0, testing::at_phase_time(duration_s));
  p.steering = std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
  m->phases.push_back(p);
  return m;
}

TEST(TrajectoryColumns, RadarRangeToABodyAtRestOnTheRotatingEarthStaysConstant) {
  // A geostationary body (r^3 = mu / w^2 on the equator, at rest relative to the earth) seen
  // from a station at 10 deg N, 5 deg E of it: the range is the chord between two points fixed
  // in ECEF, constant over a day. Both ends on the equatorial plane's normal section: the
  // station's ECEF position by hand from the WGS-84 prime-vertical radius.
  const double r_geo = std::cbrt(k_mu / (k_earth_rate * k_earth_rate));
  auto m = rotating_earth_coast(86400.0);
  m->initial.position = {0.0, 20.0 * k_deg, r_geo - 6378137.0};
  m->launch.tracking_station = {10.0 * k_deg, 25.0 * k_deg, 100.0};
  const FlightModel model(m);
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double lat = 10.0 * k_deg, lon = 25.0 * k_deg, h = 100.0;
  const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  const Vec3 station((n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
                     (n * (1.0 - e2) + h) * std::sin(lat));
  const Vec3 target(r_geo * std::cos(20.0 * k_deg), r_geo * std::sin(20.0 * k_deg), 0.0);
  const double expected_m = (target - station).norm();
  const auto range = r.trajectory.column("radar_range");
  ASSERT_GE(range.size(), 24u);
  // dopri5 at 1e-10 over a day keeps the body at rest in ECEF to ~1 m; a station left fixed
  // in inertial space would see the range swing by ~80,000 km.
  constexpr double k_range_tol_m = 10.0;
  for (double rho : range) EXPECT_NEAR(rho, expected_m, k_range_tol_m);
}

TEST(TrajectoryColumns, InertialFlightPathAngleOnARotatingEarthByHand) {
  // At 30 deg N, 10 km, earth-relative NED velocity (50, 200, -300) m/s: the inertial velocity
  // adds the earth's w x r, due east, of magnitude w (N + h) cos(lat). gamma_inertial is the
  // angle of the inertial velocity above the local (geodetic) horizontal.
  auto m = rotating_earth_coast(1.0);
  const double lat = 30.0 * k_deg, h = 10e3;
  m->initial.position = {lat, 0.0, h};
  m->initial.velocity_ned_m_s = Vec3(50.0, 200.0, -300.0);
  const FlightModel model(m);
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  const double v_east_inertial = 200.0 + k_earth_rate * (n + h) * std::cos(lat);
  const double expected_rad = std::atan2(300.0, std::hypot(50.0, v_east_inertial));
  const double expected_relative_rad = std::atan2(300.0, std::hypot(50.0, 200.0));
  constexpr double k_angle_tol_rad = 1e-9 * k_deg;  // the first row is the initial state itself
  // The trajectory stores SI: radians.
  EXPECT_NEAR(r.trajectory.column("gamma_inertial").front(), expected_rad, k_angle_tol_rad);
  EXPECT_NEAR(r.trajectory.column("gamma_relative").front(), expected_relative_rad,
              k_angle_tol_rad);
  EXPECT_NEAR(r.trajectory.column("v_inertial").front(),
              std::sqrt(50.0 * 50.0 + v_east_inertial * v_east_inertial + 300.0 * 300.0), 1e-6);
}

}  // namespace
}  // namespace simspace::sim
