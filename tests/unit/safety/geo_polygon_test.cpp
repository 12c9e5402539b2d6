#include "simspace/safety/geo_polygon.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::safety {
namespace {

constexpr double k_deg = std::numbers::pi / 180.0;
constexpr double k_r = constants::k_earth_mean_radius_m;
/// Distances computed two ways agree to this [m] (round-off of asin/atan2 at 1e-10 rad).
constexpr double k_distance_tol_m = 1e-3;

GeoPoint deg(double lat, double lon) { return {lat * k_deg, lon * k_deg}; }

GeoPolygon unit_square() {  // 1 deg x 1 deg at the equator
  return GeoPolygon({deg(0, 0), deg(0, 1), deg(1, 1), deg(1, 0), deg(0, 0)});
}

TEST(GreatCircle, DistanceAlongTheEquatorIsTheRadiusTimesTheAngle) {
  EXPECT_NEAR(great_circle_distance_m(deg(0, 10), deg(0, 40)), k_r * 30 * k_deg,
              k_distance_tol_m);
  // Pole to equator: a quarter of a great circle, whatever the longitudes.
  EXPECT_NEAR(great_circle_distance_m(deg(90, 0), deg(0, 123)), k_r * std::numbers::pi / 2,
              k_distance_tol_m);
}

TEST(GreatCircle, BearingIsClockwiseFromNorth) {
  EXPECT_NEAR(initial_bearing_rad(deg(0, 0), deg(0, 1)), 90 * k_deg, 1e-12);
  EXPECT_NEAR(initial_bearing_rad(deg(0, 0), deg(1, 0)), 0.0, 1e-12);
  EXPECT_NEAR(initial_bearing_rad(deg(0, 0), deg(0, -1)), -90 * k_deg, 1e-12);
}

TEST(GeoPolygon, ContainsWhatIsInsideAndNotWhatIsOutside) {
  const GeoPolygon square = unit_square();
  EXPECT_TRUE(square.contains(deg(0.5, 0.5)));
  EXPECT_TRUE(square.contains(deg(0.01, 0.99)));
  EXPECT_FALSE(square.contains(deg(1.5, 0.5)));
  EXPECT_FALSE(square.contains(deg(0.5, -0.01)));
  EXPECT_FALSE(square.contains(deg(-0.5, -179.5)));  // the antipodal side
}

TEST(GeoPolygon, EdgesAreGreatCircleArcsNotParallels) {
  // A wide box at 60 deg N: the arc between (60, 0) and (60, 40) bulges north of the parallel,
  // so a point just north of the parallel at the middle longitude is inside.
  const GeoPolygon box({deg(50, 0), deg(50, 40), deg(60, 40), deg(60, 0), deg(50, 0)});
  EXPECT_TRUE(box.contains(deg(60.5, 20)));
  EXPECT_FALSE(box.contains(deg(63, 20)));
}

TEST(GeoPolygon, SignedDistanceIsTheGreatCircleDistanceToTheNearestEdge) {
  const GeoPolygon square = unit_square();
  // Below the southern edge (the equator, a great circle): the distance is the latitude.
  EXPECT_NEAR(square.signed_distance_m(deg(-0.3, 0.5)), -k_r * 0.3 * k_deg, k_distance_tol_m);
  EXPECT_NEAR(square.signed_distance_m(deg(0.2, 0.5)), k_r * 0.2 * k_deg, k_distance_tol_m);
  // Beyond a corner the nearest boundary point is the corner.
  EXPECT_NEAR(square.signed_distance_m(deg(-1, -1)),
              -great_circle_distance_m(deg(-1, -1), deg(0, 0)), k_distance_tol_m);
}

TEST(GeoPolygon, BadRingsAreRefusedNamingTheVertex) {
  const auto fault = [](std::vector<GeoPoint> v) { return GeoPolygon::check(v); };
  const auto open = fault({deg(0, 0), deg(0, 1), deg(1, 1), deg(1, 0)});
  ASSERT_TRUE(open);
  EXPECT_NE(open->message.find("open"), std::string::npos);
  EXPECT_EQ(open->vertex, 3u);
  const auto few = fault({deg(0, 0), deg(0, 1), deg(0, 0)});
  ASSERT_TRUE(few);
  EXPECT_NE(few->message.find("at least 3"), std::string::npos);
  const auto lat = fault({deg(0, 0), deg(0, 1), deg(91, 1), deg(0, 0)});
  ASSERT_TRUE(lat);
  EXPECT_EQ(lat->vertex, 2u);
  const auto bowtie = fault({deg(0, 0), deg(1, 1), deg(0, 1), deg(1, 0), deg(0, 0)});
  ASSERT_TRUE(bowtie);
  EXPECT_NE(bowtie->message.find("not simple"), std::string::npos);
  const auto repeat = fault({deg(0, 0), deg(0, 1), deg(0, 1), deg(1, 1), deg(0, 0)});
  ASSERT_TRUE(repeat);
  EXPECT_EQ(repeat->vertex, 2u);
  const auto huge = fault({deg(0, 0), deg(0, 120), deg(0, -120), deg(0, 0)});
  ASSERT_TRUE(huge);
  EXPECT_NE(huge->message.find("hemisphere"), std::string::npos);
  EXPECT_THROW(GeoPolygon({deg(0, 0), deg(0, 1), deg(1, 1)}), InputError);
}

}  // namespace
}  // namespace simspace::safety
