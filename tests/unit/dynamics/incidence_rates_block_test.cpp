/// IncidenceRatesBlock against the rates of eq. 15 written out in the paper's form:
/// alpha_p' = A(u_R3) cos^2 alpha_p and alpha_y' = A(u_R2) cos^2 alpha_y with
/// A(a) = (a' u_R1 - u_R1' a) / u_R1^2, and beta' = (v' V - v V') / (V sqrt(V^2 - v^2)), for
/// an air-relative velocity (u_R1, u_R2, u_R3) = (u, v, w) in body axes whose rate is worked
/// out by hand: without wind, d(v_air)/dt = a - W x v in ECI, seen from a body turning at w_b:
/// C (a - W x v) - w_b x v_b.

#include "simspace/dynamics/incidence_rates_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "block_fixture.hpp"
#include "simspace/env/wind.hpp"

namespace simspace::dynamics {
namespace {

using testing::cross;
using testing::expect_near;
using testing::FlightWorkspace;

constexpr double k_radius_m = 6378137.0;
constexpr double k_earth_rate_rad_s = 7.292115e-5;
// Rates of ~0.03 rad/s from quotients of O(1e5) sums: a few roundings, relative.
constexpr double k_rate_tol_rad_s = 1e-15;

/// Eq. 15 of the paper, from the body-axis air velocity and its rate.
Vec3 eq15_rates(const Vec3& vb, const Vec3& db) {
  const double u = vb.x(), v = vb.y(), w = vb.z();
  auto a_of = [&](double a, double a_dot) { return (a_dot * u - db.x() * a) / (u * u); };
  const double cos2_alpha_p = u * u / (u * u + w * w);
  const double cos2_alpha_y = u * u / (u * u + v * v);
  const double speed = std::sqrt(u * u + v * v + w * w);
  const double speed_dot = (u * db.x() + v * db.y() + w * db.z()) / speed;
  return {a_of(w, db.z()) * cos2_alpha_p, a_of(v, db.y()) * cos2_alpha_y,
          (db.y() * speed - v * speed_dot) / (speed * std::sqrt(speed * speed - v * v))};
}

/// Still air over the equator at 0 km (the block reads the NED frame and the altitude only
/// for the wind), body axes along ECI.
FlightWorkspace straight_flight(const Vec3& v_eci, const Vec3& accel_eci, const Vec3& omega_b) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.r_eci, Vec3(k_radius_m, 0.0, 0.0));
  f.set(v.v_eci, v_eci);
  f.set(v.d_v, accel_eci);
  f.set(v.v_ned, Vec3(0.0, 0.0, 0.0));
  f.set(v.altitude, 0.0);
  f.set(v.wind_ned, Vec3(0.0, 0.0, 0.0));
  f.set(v.dcm_ned_from_eci, testing::rows({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}));
  f.set(v.dcm_body_from_eci, Mat3::Identity());
  f.set(v.omega_body, omega_b);
  return f;
}

TEST(IncidenceRatesBlock, ReadsTheKinematicsAndTheAccelerationAndWritesTheRates) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(IncidenceRatesBlock(v, nullptr, k_earth_rate_rad_s), "incidence_rates",
                    {v.r_eci, v.v_eci, v.d_v, v.v_ned, v.altitude, v.wind_ned, v.dcm_ned_from_eci,
                     v.dcm_body_from_eci, v.omega_body},
                    {v.wind_rate_ned, v.incidence_rates});
}

TEST(IncidenceRatesBlock, StraightFlightWithAKnownAccelerationAndNoEarthRate) {
  // Without earth rotation or body rate, v_b = v and v_b' = a.
  const Vec3 velocity(300.0, 15.0, 20.0), accel(5.0, 2.0, -10.0);
  FlightWorkspace f = straight_flight(velocity, accel, Vec3::Zero());
  f.evaluate(IncidenceRatesBlock(f.v(), nullptr, 0.0));
  expect_near(f.vec3(f.v().incidence_rates), eq15_rates(velocity, accel), k_rate_tol_rad_s,
              "rates");
  expect_near(f.vec3(f.v().wind_rate_ned), Vec3::Zero(), 0.0, "wind rate");
}

TEST(IncidenceRatesBlock, TheEarthsRotationAndTheBodysTurnEnterTheAirVelocityRate) {
  const Vec3 velocity(300.0, 480.0, 20.0), accel(5.0, 2.0, -10.0), omega_b(0.01, -0.02, 0.03);
  FlightWorkspace f = straight_flight(velocity, accel, omega_b);
  f.evaluate(IncidenceRatesBlock(f.v(), nullptr, k_earth_rate_rad_s));
  // v_air = v - W x r, d(v_air)/dt = a - W x v (ECI = body axes here), minus w_b x v_b.
  const Vec3 earth(0.0, 0.0, k_earth_rate_rad_s);
  const Vec3 v_air = velocity - cross(earth, Vec3(k_radius_m, 0.0, 0.0));
  const Vec3 v_air_rate = accel - cross(earth, velocity) - cross(omega_b, v_air);
  expect_near(f.vec3(f.v().incidence_rates), eq15_rates(v_air, v_air_rate), k_rate_tol_rad_s,
              "rates");
}

TEST(IncidenceRatesBlock, TheWindRateIsTheShearTimesTheClimbRate) {
  // Still air at 1 km to 20 m/s from the north (NED (-20, 0, 0)) at 3 km: the gradient is
  // (-0.01, 0, 0) /s; climbing at 100 m/s (v_down = -100) the wind changes by (-1, 0, 0) m/s^2.
  FlightWorkspace f = straight_flight(Vec3(300.0, 15.0, 20.0), Vec3::Zero(), Vec3::Zero());
  f.set(f.v().altitude, 2000.0);
  f.set(f.v().v_ned, Vec3(10.0, 0.0, -100.0));
  f.set(f.v().wind_ned, Vec3(-10.0, 0.0, 0.0));
  const auto shear = std::make_shared<env::LinearShearWind>(1000.0, 0.0, 0.0, 3000.0, 20.0, 0.0);
  f.evaluate(IncidenceRatesBlock(f.v(), shear, 0.0));
  // Wind::rate_ned_m_s2 is a central difference over +-1 ms: exact for a linear shear but for
  // rounding of ~10 m/s winds over 2 ms (~1e-12 m/s^2).
  constexpr double k_wind_rate_tol_m_s2 = 1e-9;
  expect_near(f.vec3(f.v().wind_rate_ned), Vec3(-1.0, 0.0, 0.0), k_wind_rate_tol_m_s2, "wind rate");
}

}  // namespace
}  // namespace simspace::dynamics
