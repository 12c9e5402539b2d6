// The impact predictor against known answers: a Kepler arc to a non-rotating sphere, a body
// dropped at rest, orbits and escapes that never come down.

#include "simspace/safety/impact_predictor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "simspace/core/constants.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/math/geodetic.hpp"
#include "simspace/safety/debris.hpp"
#include "simspace/safety/drag_models.hpp"

namespace simspace::safety {
namespace {

constexpr double k_mu = constants::wgs84::k_gm_m3_s2;
constexpr double k_radius_m = constants::k_earth_mean_radius_m;

/// Impact position against the closed-form Kepler impact [m]: the required 1 m. At the
/// predictor's default tolerances (1e-8 relative, 0.1 m per step) the two arcs below land
/// 0.46 m and 0.04 m from the closed form.
constexpr double k_kepler_position_tol_m = 1.0;
/// Time of flight against Kepler's equation [s]: 1 m at a few km/s is below 1 ms.
constexpr double k_kepler_time_tol_s = 1e-3;
/// A body dropped at rest over a non-rotating sphere in central gravity falls along the
/// radius: any offset is rounding and the Newton refinement's last step (micrometres).
constexpr double k_drop_offset_tol_m = 1e-3;

BallisticEnvironment sphere_environment(const env::Gravity& gravity) {
  BallisticEnvironment env;
  env.gravity = &gravity;
  env.shape = math::Ellipsoid::sphere(k_radius_m);
  env.mu_m3_s2 = k_mu;
  return env;
}

/// The closed-form impact of a two-body arc on the sphere of radius R (Vallado, Fundamentals of
/// Astrodynamics and Applications, §2.3-2.4): the conic r = p / (1 + e cos nu) meets r = R on
/// its descending branch; the position is r0's direction turned by the change in true anomaly
/// about the angular momentum; the time follows from Kepler's equation M = E - e sin E.
struct KeplerImpact {
  Vec3 r_m;
  double time_of_flight_s;
};

double mean_anomaly(double nu, double e) {
  const double big_e = 2.0 * std::atan(std::sqrt((1 - e) / (1 + e)) * std::tan(0.5 * nu));
  return big_e - e * std::sin(big_e);
}

KeplerImpact kepler_impact(const Vec3& r0, const Vec3& v0, double radius_m) {
  const Vec3 h = r0.cross(v0);
  const Vec3 e_vec = v0.cross(h) / k_mu - r0.normalized();
  const double e = e_vec.norm();
  const double p = h.squaredNorm() / k_mu;
  const double a = p / (1 - e * e);
  auto true_anomaly = [&](const Vec3& r, double radial_speed) {
    const double c = std::clamp(e_vec.dot(r) / (e * r.norm()), -1.0, 1.0);
    return radial_speed >= 0 ? std::acos(c) : constants::k_two_pi - std::acos(c);
  };
  const double nu0 = true_anomaly(r0, r0.dot(v0));
  const double nu1 = constants::k_two_pi - std::acos((p / radius_m - 1) / e);
  const Eigen::AngleAxisd turn(nu1 - nu0, h.normalized());
  const Vec3 r1 = radius_m * (turn * r0.normalized());
  const double n = std::sqrt(k_mu / (a * a * a));
  // Mean anomalies on (-pi, pi]: the descending branch's is negative, one revolution later.
  double dm = mean_anomaly(nu1 - constants::k_two_pi, e) - mean_anomaly(nu0, e);
  if (dm < 0) dm += constants::k_two_pi;
  return {r1, dm / n};
}

TEST(ImpactPredictor, KeplerArcToANonRotatingSphereMatchesTheClosedForm) {
  const env::InverseSquareGravity gravity(k_mu);
  const ImpactPredictor predictor(sphere_environment(gravity), {});
  // A suborbital arc from 120 km, climbing at 20 deg at 5.5 km/s, and a steep short one.
  const struct {
    double alt_m, speed_m_s, gamma_rad;
  } cases[] = {{120e3, 5500.0, 20.0 * constants::k_deg}, {60e3, 2000.0, 60.0 * constants::k_deg}};
  for (const auto& c : cases) {
    const Vec3 r0(k_radius_m + c.alt_m, 0, 0);
    const Vec3 v0 = c.speed_m_s * Vec3(std::sin(c.gamma_rad), 0.6 * std::cos(c.gamma_rad),
                                       0.8 * std::cos(c.gamma_rad));
    const ImpactPoint p = predictor.vacuum({10.0, r0, v0});
    const KeplerImpact k = kepler_impact(r0, v0, k_radius_m);
    ASSERT_TRUE(p.exists);
    EXPECT_LT((p.r_ecef_m - k.r_m).norm(), k_kepler_position_tol_m);
    EXPECT_NEAR(p.time_of_flight_s, k.time_of_flight_s, k_kepler_time_tol_s);
    EXPECT_NEAR(p.impact_time_s, 10.0 + k.time_of_flight_s, k_kepler_time_tol_s);
  }
}

TEST(ImpactPredictor, APartDroppedAtRestLandsBelowItsStart) {
  const env::InverseSquareGravity gravity(k_mu);
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  BallisticEnvironment env = sphere_environment(gravity);
  env.atmosphere = &air;
  const ImpactPredictor predictor(env, {});
  const math::Geodetic start{0.6, -1.2, 25e3};
  const Vec3 r0 = math::ecef_from_geodetic(start, env.shape);  // ECI = ECEF: no rotation
  const DebrisDrag drag(DebrisConfig{}, 1.0);
  const ImpactPoint with_drag = predictor.fly({0.0, r0, Vec3::Zero()}, 500.0, &drag);
  const ImpactPoint vacuum = predictor.vacuum({0.0, r0, Vec3::Zero()});
  const Vec3 below = math::ecef_from_geodetic({start.lat_rad, start.lon_rad, 0.0}, env.shape);
  ASSERT_TRUE(with_drag.exists && vacuum.exists);
  EXPECT_LT((with_drag.r_ecef_m - below).norm(), k_drop_offset_tol_m);
  EXPECT_LT((vacuum.r_ecef_m - below).norm(), k_drop_offset_tol_m);
  // Drag slows the fall: vacuum free fall from 25 km takes sqrt(2 h / g) ~ 71 s.
  EXPECT_GT(with_drag.time_of_flight_s, vacuum.time_of_flight_s + 10.0);
  EXPECT_NEAR(with_drag.flight_path_angle_rad, -constants::k_pi / 2, 1e-6);
}

TEST(ImpactPredictor, OrbitsAndEscapesHaveNoImpact) {
  const env::InverseSquareGravity gravity(k_mu);
  const ImpactPredictor predictor(sphere_environment(gravity), {});
  const double r = k_radius_m + 300e3;
  const double v_circular = std::sqrt(k_mu / r);
  const ImpactPoint orbit = predictor.vacuum({0.0, Vec3(r, 0, 0), Vec3(0, v_circular, 0)});
  const ImpactPoint escape = predictor.vacuum({0.0, Vec3(r, 0, 0), Vec3(0, 1.5 * v_circular, 0)});
  EXPECT_FALSE(orbit.exists);
  EXPECT_TRUE(std::isnan(orbit.latitude_rad));
  EXPECT_FALSE(escape.exists);
  // A perigee 20 km inside the surface comes down.
  const double ra = r, rp = k_radius_m - 20e3;
  const double v_apogee = std::sqrt(2 * k_mu * rp / (ra * (ra + rp)));
  EXPECT_TRUE(predictor.vacuum({0.0, Vec3(r, 0, 0), Vec3(0, v_apogee, 0)}).exists);
}

TEST(ImpactPredictor, GroundRangeIsTheHaversineDistanceOnTheMeanSphere) {
  // A quarter of a meridian on the mean sphere.
  EXPECT_NEAR(ground_range_m({0.0, 0.3, 0.0}, {constants::k_pi / 2, 0.3, 0.0}),
              constants::k_pi / 2 * k_radius_m, 1e-6);
  EXPECT_NEAR(ground_range_m({0.1, 0.2, 0.0}, {0.1, 0.2, 0.0}), 0.0, 1e-9);
}

TEST(EllipsoidFunction, IsZeroOnTheSurfaceAndSignedByAltitude) {
  const math::Ellipsoid wgs = math::Ellipsoid::wgs84();
  for (const double lat : {-1.5, -0.4, 0.0, 0.7, 1.57}) {
    const Vec3 on = math::ecef_from_geodetic({lat, 0.4, 0.0}, wgs);
    EXPECT_NEAR(ellipsoid_function(on, wgs), 0.0, 1e-14);
    EXPECT_GT(ellipsoid_function(math::ecef_from_geodetic({lat, 0.4, 1.0}, wgs), wgs), 0.0);
    EXPECT_LT(ellipsoid_function(math::ecef_from_geodetic({lat, 0.4, -1.0}, wgs), wgs), 0.0);
  }
}

}  // namespace
}  // namespace simspace::safety
