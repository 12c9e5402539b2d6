// The footprint of a part: the +-1 m/s cross-track flights and the x0.8 / x1.2 drag flights,
// projected on the along- and cross-range axes at the nominal impact.

#include <gtest/gtest.h>

#include <cmath>

#include "simspace/core/constants.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/math/geodetic.hpp"
#include "simspace/safety/drag_models.hpp"
#include "simspace/safety/impacts.hpp"

namespace simspace::safety {
namespace {

constexpr double k_mu = constants::wgs84::k_gm_m3_s2;
constexpr double k_radius_m = constants::k_earth_mean_radius_m;
/// Cross-range half-width of a drag-free fall against 1 m/s times the time of flight: the
/// sideways velocity is constant in a uniform field; over a 10 km fall the field's direction
/// turns by ~1e-4 rad and its strength changes by 0.3 %, far below 2 %.
constexpr double k_cross_range_rel_tol = 0.02;

BallisticEnvironment sphere(const env::Gravity& gravity, const env::Atmosphere* air) {
  BallisticEnvironment env;
  env.gravity = &gravity;
  env.atmosphere = air;
  env.shape = math::Ellipsoid::sphere(k_radius_m);
  env.mu_m3_s2 = k_mu;
  return env;
}

/// A part released at 10 km, flying east at 100 m/s over a non-rotating sphere.
PartImpact part_released(const ImpactPredictor& predictor, DebrisConfig debris) {
  PartImpact p;
  p.part = "test";
  p.debris = std::move(debris);
  p.reference_area_m2 = 2.0;
  p.mass_kg = 300.0;
  p.separation = {0.0, Vec3(k_radius_m + 10e3, 0, 0), Vec3(0, 100.0, 0)};
  const DebrisDrag drag(p.debris, p.reference_area_m2);
  p.impact = predictor.fly(p.separation, p.mass_kg, &drag);
  return p;
}

TEST(Footprint, ADragFreeFallSpreadsOneMetrePerSecondTimesItsFlightAcrossRange) {
  const env::InverseSquareGravity gravity(k_mu);
  const ImpactPredictor predictor(sphere(gravity, nullptr), {});
  DebrisConfig no_drag;
  no_drag.drag_coefficient = 0.0;
  const PartImpact p = part_released(predictor, no_drag);
  ASSERT_TRUE(p.impact.exists);
  const Footprint f = part_footprint(predictor, p);
  ASSERT_TRUE(f.computed);
  EXPECT_NEAR(f.cross_range_half_width_m, p.impact.time_of_flight_s,
              k_cross_range_rel_tol * p.impact.time_of_flight_s);
  // No drag: scaling it changes nothing along range, beyond the cross-track flights' own.
  EXPECT_LT(f.along_range_half_width_m, 0.05 * f.cross_range_half_width_m);
}

TEST(Footprint, DragDispersionSpreadsTheImpactAlongRange) {
  const env::InverseSquareGravity gravity(k_mu);
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  const ImpactPredictor predictor(sphere(gravity, &air), {});
  const PartImpact p = part_released(predictor, DebrisConfig{});
  ASSERT_TRUE(p.impact.exists);
  const Footprint f = part_footprint(predictor, p);
  // The drag scale moves the impact along the flight: more than the 1 m/s moves it across.
  EXPECT_GT(f.along_range_half_width_m, f.cross_range_half_width_m);
  EXPECT_GT(f.along_range_half_width_m, 10.0);
}

}  // namespace
}  // namespace simspace::safety
