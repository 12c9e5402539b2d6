#include "simspace/safety/zones.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "simspace/core/constants.hpp"

namespace simspace::safety {
namespace {

constexpr double k_deg = std::numbers::pi / 180.0;
constexpr double k_r = constants::k_earth_mean_radius_m;
constexpr double k_distance_tol_m = 1e-3;

GeoPoint deg(double lat, double lon) { return {lat * k_deg, lon * k_deg}; }

Corridor east_band() {  // from (0, 0), azimuths 80 to 100 deg
  Corridor c;
  c.name = "east";
  c.site = deg(0, 0);
  c.azimuth_min_rad = 80 * k_deg;
  c.azimuth_max_rad = 100 * k_deg;
  return c;
}

TEST(Corridor, BandMarginIsTheCrossTrackDistanceToTheNearerRay) {
  const Corridor c = east_band();
  // Due east at 5 deg: 10 deg from each ray; cross-track asin(sin 5 sin 10) R.
  const double expected = std::asin(std::sin(5 * k_deg) * std::sin(10 * k_deg)) * k_r;
  EXPECT_NEAR(c.margin_m(deg(0, 5)), expected, k_distance_tol_m);
  // Due north: 80 deg outside the min ray.
  const double outside = std::asin(std::sin(2 * k_deg) * std::sin(-80 * k_deg)) * k_r;
  EXPECT_NEAR(c.margin_m(deg(2, 0)), outside, k_distance_tol_m);
  // Behind the site (west): more than 90 deg from both rays, the distance to the site.
  EXPECT_NEAR(c.margin_m(deg(0, -1)), -k_r * k_deg, k_distance_tol_m);
}

TEST(Corridor, AppliesOnlyWithinItsRanges) {
  Corridor c = east_band();
  c.from_range_m = 10e3;
  c.until_range_m = 500e3;
  EXPECT_FALSE(c.applies_to(deg(0, 0.05)));  // 5.6 km
  EXPECT_TRUE(c.applies_to(deg(0, 1)));      // 111 km
  EXPECT_FALSE(c.applies_to(deg(0, 5)));     // 556 km
}

std::vector<TraceSample> trace_along(double bearing_deg) {
  // IIP moving out from (0, 0) at the given bearing, 0.1 deg per second, for 20 s; the last
  // 5 s without impact (in orbit).
  std::vector<TraceSample> trace;
  for (int i = 0; i <= 20; ++i) {
    const double s = 0.1 * i * k_deg;
    const double b = bearing_deg * k_deg;
    const double lat = std::asin(std::sin(s) * std::cos(b));
    const double lon = std::atan2(std::sin(b) * std::sin(s), std::cos(s));
    trace.push_back({static_cast<double>(i), i < 16, {lat, lon}});
  }
  return trace;
}

TEST(CheckZones, AWrongAzimuthIsReportedAsOneStretchWithItsWorstMargin) {
  Zones zones;
  zones.corridors.push_back(east_band());
  zones.corridors.back().from_range_m = 1e3;
  const ZoneReport good = check_zones(zones, trace_along(90), {});
  EXPECT_TRUE(good.violations.empty());
  ASSERT_EQ(good.margins.size(), 1u);
  EXPECT_GT(good.margins[0].margin_m, 0.0);
  const ZoneReport bad = check_zones(zones, trace_along(60), {});
  ASSERT_EQ(bad.violations.size(), 1u);
  const ZoneViolation& v = bad.violations[0];
  EXPECT_EQ(v.zone, "east");
  EXPECT_EQ(v.kind, "corridor");
  EXPECT_EQ(v.t_start_s, 1.0);   // t = 0 is at the site, inside from_range
  EXPECT_EQ(v.t_end_s, 15.0);    // from 16 s on the vehicle would not come down
  const double worst = std::asin(std::sin(1.5 * k_deg) * std::sin(-20 * k_deg)) * k_r;
  EXPECT_NEAR(v.worst_m, worst, 1.0);
  EXPECT_NEAR(bad.margins[0].margin_m, worst, 1.0);
}

TEST(CheckZones, KeepOutCatchesTheTraceAndTheImpacts) {
  Zones zones;
  zones.keep_out.push_back(
      {"town", GeoPolygon({deg(-0.2, 0.9), deg(-0.2, 1.1), deg(0.2, 1.1), deg(0.2, 0.9),
                           deg(-0.2, 0.9)})});
  const std::vector<ImpactSite> impacts = {{"stage1", 100.0, deg(0.0, 3.0)},
                                           {"fairing", 200.0, deg(0.0, 1.0)}};
  const ZoneReport r = check_zones(zones, trace_along(90), impacts);
  // The trace crosses the town from 9.1 deg/10 ... at t = 9, 10, 11 s; the fairing inside.
  ASSERT_EQ(r.violations.size(), 2u);
  EXPECT_EQ(r.violations[0].what, "iip");
  EXPECT_EQ(r.violations[0].t_start_s, 10.0);
  EXPECT_EQ(r.violations[1].what, "fairing");
  EXPECT_NEAR(r.margins[0].margin_m, -0.1 * k_deg * k_r, 10.0);
}

TEST(CheckZones, DropZoneWantsItsPartInsideAndReportsAMissingPart) {
  Zones zones;
  zones.drop_zones.push_back(
      {"box", "stage1",
       GeoPolygon({deg(-1, 2), deg(-1, 4), deg(1, 4), deg(1, 2), deg(-1, 2)})});
  const ZoneReport in = check_zones(zones, {}, std::vector<ImpactSite>{{"stage1", 1, deg(0, 3)}});
  EXPECT_TRUE(in.violations.empty());
  EXPECT_NEAR(in.margins[0].margin_m, k_r * k_deg, 200.0);  // 1 deg to the nearest edge
  const ZoneReport out = check_zones(zones, {}, std::vector<ImpactSite>{{"stage1", 1, deg(0, 5)}});
  ASSERT_EQ(out.violations.size(), 1u);
  EXPECT_LT(out.margins[0].margin_m, 0.0);
  const ZoneReport none = check_zones(zones, {}, {});
  ASSERT_EQ(none.violations.size(), 1u);
  EXPECT_TRUE(std::isnan(none.margins[0].margin_m));
}

}  // namespace
}  // namespace simspace::safety
