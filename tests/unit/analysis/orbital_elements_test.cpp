#include "simspace/analysis/orbital_elements.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "simspace/core/constants.hpp"

namespace simspace::analysis {
namespace {

using constants::k_deg;
constexpr double k_mu = constants::wgs84::k_gm_m3_s2;
/// Round trips lose a few ulps per trigonometric call on 1e7 m magnitudes.
constexpr double k_pos_tol_m = 1e-6;
constexpr double k_angle_tol_rad = 1e-10;

TEST(OrbitalElements, ValladoExample2_5) {
  // Vallado (2013) example 2-5: r = (6524.834, 6862.875, 6448.296) km,
  // v = (4.901327, 5.533756, -1.976341) km/s with mu = 398600.4418 km^3/s^2 gives
  // p = 11067.790 km, a = 36127.343 km, e = 0.832853, i = 87.870 deg, raan = 227.89 deg,
  // argp = 53.38 deg, nu = 92.335 deg.
  const Vec3 r(6524.834e3, 6862.875e3, 6448.296e3);
  const Vec3 v(4.901327e3, 5.533756e3, -1.976341e3);
  const OrbitalElements el = orbital_elements(r, v, 3.986004418e14);
  EXPECT_NEAR(el.semi_major_axis_m, 36127.343e3, 1e3);  // book rounds to 1 m; inputs to 1 m
  EXPECT_NEAR(el.eccentricity, 0.832853, 1e-6);
  EXPECT_NEAR(el.inclination_rad / k_deg, 87.870, 1e-3);
  EXPECT_NEAR(el.raan_rad / k_deg, 227.89, 1e-2);
  EXPECT_NEAR(el.arg_perigee_rad / k_deg, 53.38, 1e-2);
  EXPECT_NEAR(el.true_anomaly_rad / k_deg, 92.335, 1e-3);
}

TEST(OrbitalElements, RoundTripGeneralOrbits) {
  for (double e : {0.01, 0.1, 0.7, 1.5}) {
    for (double nu_deg : {10.0, 100.0, 200.0, 350.0}) {
      OrbitalElements in;
      in.semi_major_axis_m = e < 1 ? 7.0e6 : -2.0e7;
      in.eccentricity = e;
      in.inclination_rad = 51.6 * k_deg;
      in.raan_rad = 120.0 * k_deg;
      in.arg_perigee_rad = 30.0 * k_deg;
      in.true_anomaly_rad = nu_deg * k_deg;
      if (e > 1 && std::cos(in.true_anomaly_rad) < -1.0 / e) continue;  // beyond the asymptote
      Vec3 r, v;
      state_from_elements(in, k_mu, r, v);
      const OrbitalElements out = orbital_elements(r, v, k_mu);
      EXPECT_NEAR(out.eccentricity, e, 1e-12);
      EXPECT_NEAR(out.semi_major_axis_m / in.semi_major_axis_m, 1.0, 1e-12);
      EXPECT_NEAR(out.inclination_rad, in.inclination_rad, k_angle_tol_rad);
      EXPECT_NEAR(out.raan_rad, in.raan_rad, k_angle_tol_rad);
      EXPECT_NEAR(out.arg_perigee_rad, in.arg_perigee_rad, k_angle_tol_rad);
      EXPECT_NEAR(out.true_anomaly_rad, in.true_anomaly_rad, k_angle_tol_rad);
      Vec3 r2, v2;
      state_from_elements(out, k_mu, r2, v2);
      EXPECT_LT((r2 - r).norm(), k_pos_tol_m);
    }
  }
}

/// Inertial r, v of the elements `el`, written out by hand: the perifocal state
///   r_pqw = p / (1 + e cos nu) (cos nu, sin nu, 0),  v_pqw = sqrt(mu / p) (-sin nu, e + cos nu, 0)
/// turned to ECI by the first two columns of R3(-raan) R1(-i) R3(-argp) multiplied out by hand
/// (P and Q, the perigee and 90-degrees-ahead directions), independent of state_from_elements.
void hand_state(const OrbitalElements& el, Vec3& r, Vec3& v) {
  const double p = el.semi_major_axis_m * (1.0 - el.eccentricity * el.eccentricity);
  const double nu = el.true_anomaly_rad;
  const double rn = p / (1.0 + el.eccentricity * std::cos(nu));
  const double k = std::sqrt(k_mu / p);
  const double rp = rn * std::cos(nu), rq = rn * std::sin(nu);
  const double vp = -k * std::sin(nu), vq = k * (el.eccentricity + std::cos(nu));
  const double co = std::cos(el.raan_rad), so = std::sin(el.raan_rad);
  const double cw = std::cos(el.arg_perigee_rad), sw = std::sin(el.arg_perigee_rad);
  const double ci = std::cos(el.inclination_rad), si = std::sin(el.inclination_rad);
  const Vec3 p_hat(co * cw - so * sw * ci, so * cw + co * sw * ci, sw * si);
  const Vec3 q_hat(-co * sw - so * cw * ci, -so * sw + co * cw * ci, cw * si);
  r = rp * p_hat + rq * q_hat;
  v = vp * p_hat + vq * q_hat;
}

/// Inclination of a sun-synchronous orbit: the J2 node drift -(3/2) n J2 (Re/p)^2 cos i equals
/// the sun's mean motion 2 pi / 365.2422 days (the secular J2 rate of the node).
double sun_synchronous_inclination(double a_m, double e) {
  const double n = std::sqrt(k_mu / (a_m * a_m * a_m));
  const double p = a_m * (1.0 - e * e);
  const double re_p = constants::wgs84::k_a_m / p;
  const double node_rate = 2.0 * constants::k_pi / (365.2422 * 86400.0);
  return std::acos(-node_rate / (1.5 * n * constants::wgs84::k_j2 * re_p * re_p));
}

OrbitalElements elements(double a_km, double e, double i_deg, double raan_deg, double argp_deg,
                         double nu_deg) {
  OrbitalElements el;
  el.semi_major_axis_m = a_km * 1e3;
  el.eccentricity = e;
  el.inclination_rad = i_deg * k_deg;
  el.raan_rad = raan_deg * k_deg;
  el.arg_perigee_rad = argp_deg * k_deg;
  el.true_anomaly_rad = nu_deg * k_deg;
  return el;
}

TEST(OrbitalElements, RetrogradeOrbitsFromHandComputedStates) {
  const double i_sso_deg = sun_synchronous_inclination(6878.137e3, 0.001) / k_deg;
  ASSERT_NEAR(i_sso_deg, 97.40, 0.01);  // the 500 km sun-synchronous orbit
  const OrbitalElements cases[] = {elements(8000.0, 0.1, 120.0, 40.0, 60.0, 30.0),
                                   elements(6878.137, 0.001, i_sso_deg, 250.0, 90.0, 200.0),
                                   elements(26600.0, 0.3, 150.0, 300.0, 250.0, 100.0)};
  for (const OrbitalElements& in : cases) {
    Vec3 r, v;
    hand_state(in, r, v);
    ASSERT_LT(r.cross(v).z(), 0.0) << "retrograde: h points below the equatorial plane";
    const OrbitalElements out = orbital_elements(r, v, k_mu);
    const double i_deg = in.inclination_rad / k_deg;
    EXPECT_NEAR(out.semi_major_axis_m / in.semi_major_axis_m, 1.0, 1e-12) << i_deg;
    EXPECT_NEAR(out.eccentricity, in.eccentricity, 1e-12) << i_deg;
    EXPECT_NEAR(out.inclination_rad, in.inclination_rad, k_angle_tol_rad)
        << "i " << i_deg << " deg, got " << out.inclination_rad / k_deg << " deg";
    EXPECT_NEAR(out.raan_rad, in.raan_rad, k_angle_tol_rad) << i_deg;
    EXPECT_NEAR(out.arg_perigee_rad, in.arg_perigee_rad, k_angle_tol_rad) << i_deg;
    EXPECT_NEAR(out.true_anomaly_rad, in.true_anomaly_rad, k_angle_tol_rad) << i_deg;
  }
}

TEST(OrbitalElements, CircularEquatorialConventions) {
  const double radius = 6778137.0;
  const double speed = std::sqrt(k_mu / radius);
  const Vec3 r(0.0, radius, 0.0);  // true longitude 90 deg
  const Vec3 v(-speed, 0.0, 0.0);
  const OrbitalElements el = orbital_elements(r, v, k_mu);
  EXPECT_LT(el.eccentricity, 1e-12);
  EXPECT_NEAR(el.inclination_rad, 0.0, 1e-12);
  EXPECT_EQ(el.raan_rad, 0.0);
  EXPECT_EQ(el.arg_perigee_rad, 0.0);
  EXPECT_NEAR(el.true_anomaly_rad, 90.0 * k_deg, 1e-12);
  EXPECT_NEAR(el.perigee_radius_m, radius, 1e-3);
  EXPECT_NEAR(el.apogee_radius_m, radius, 1e-3);
  EXPECT_NEAR(el.period_s, 2 * constants::k_pi * std::sqrt(radius * radius * radius / k_mu), 1e-6);
}

TEST(OrbitalElements, OpenOrbitHasInfiniteApogee) {
  const double radius = 7.0e6;
  const Vec3 r(radius, 0, 0);
  const Vec3 v(0, 1.2 * std::sqrt(2 * k_mu / radius), 0);
  const OrbitalElements el = orbital_elements(r, v, k_mu);
  EXPECT_GT(el.eccentricity, 1.0);
  EXPECT_TRUE(std::isinf(el.apogee_radius_m));
  EXPECT_LT(el.semi_major_axis_m, 0.0);
  EXPECT_NEAR(el.perigee_radius_m, radius, 1e-3);
}

}  // namespace
}  // namespace simspace::analysis
