#include "simspace/safety/casualty.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::safety {
namespace {

constexpr double k_deg = std::numbers::pi / 180.0;
constexpr double k_per_km2 = 1e-6;  // people/km^2 in people/m^2

GeoPoint deg(double lat, double lon) { return {lat * k_deg, lon * k_deg}; }

/// A 0.1 deg grid over [0, 1] x [0, 1] deg, density 100/km^2 west of 0.5 deg, 0 east of it.
std::vector<PopulationPoint> half_town() {
  std::vector<PopulationPoint> pts;
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      pts.push_back({deg(0.1 * i, 0.1 * j), j < 5 ? 100 * k_per_km2 : 0.0});
    }
  }
  return pts;
}

TEST(Casualty, CasualtyAreaAddsThePersonsRootToTheFragmentsRoot) {
  EXPECT_DOUBLE_EQ(casualty_area_m2(0.0), k_person_area_m2);
  EXPECT_DOUBLE_EQ(casualty_area_m2(4.0), (0.6 + 2.0) * (0.6 + 2.0));
}

TEST(PopulationGrid, DensityIsTheCellsAndZeroOutside) {
  const PopulationGrid grid(half_town());
  EXPECT_DOUBLE_EQ(grid.density_at(deg(0.52, 0.31)), 100 * k_per_km2);
  EXPECT_DOUBLE_EQ(grid.density_at(deg(0.52, 0.71)), 0.0);
  EXPECT_DOUBLE_EQ(grid.density_at(deg(3.0, 0.3)), 0.0);
  EXPECT_FALSE(grid.covers(deg(3.0, 0.3)));
  EXPECT_TRUE(grid.covers(deg(1.04, 0.0)));
}

TEST(PopulationGrid, HolesRepeatsUnevenSpacingAndNegativeDensitiesAreRefused) {
  std::vector<PopulationPoint> hole = half_town();
  hole.erase(hole.begin() + 17);
  const auto h = PopulationGrid::check(hole);
  ASSERT_TRUE(h);
  EXPECT_NE(h->message.find("hole"), std::string::npos);
  EXPECT_NE(h->message.find("latitude 0.1 deg, longitude 0.6 deg"), std::string::npos)
      << h->message;
  std::vector<PopulationPoint> negative = half_town();
  negative[5].people_per_m2 = -1 * k_per_km2;
  const auto n = PopulationGrid::check(negative);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->point, 5u);
  std::vector<PopulationPoint> repeated = half_town();
  repeated[3] = repeated[2];
  EXPECT_TRUE(PopulationGrid::check(repeated));
  std::vector<PopulationPoint> uneven = half_town();
  for (PopulationPoint& p : uneven) {
    if (p.centre.lon_rad > 0.95 * k_deg) p.centre.lon_rad = 1.05 * k_deg;
  }
  const auto u = PopulationGrid::check(uneven);
  ASSERT_TRUE(u);
  EXPECT_NE(u->message.find("evenly"), std::string::npos);
  EXPECT_THROW(PopulationGrid{hole}, InputError);
}

TEST(Casualty, ADispersionAcrossTheTownsEdgeAveragesToHalfItsDensity) {
  const PopulationGrid grid(half_town());
  // On the boundary between populated and empty cells (lon 0.45 deg), a dispersion wide
  // against the cells but inside the grid, along north: half the mass falls each side.
  const ImpactDispersion d{2e3, 5e3, 0.0};
  const double mean = mean_density_per_m2(grid, deg(0.5, 0.45), d);
  EXPECT_NEAR(mean, 50 * k_per_km2, 1e-3 * 100 * k_per_km2);
  // The edge one sigma east of the centre: the populated share is Phi(1) = 0.8413, to within
  // one stratum of the 32 (k_stratum_share).
  constexpr double k_stratum_share = 1.0 / 32.0;
  const double sigma_m = 2e3;
  const double one_sigma_deg = sigma_m / constants::k_earth_mean_radius_m / k_deg / std::cos(0.5 * k_deg);
  const double shifted = mean_density_per_m2(grid, deg(0.5, 0.45 - one_sigma_deg), {5e3, sigma_m, 0.0});
  EXPECT_NEAR(shifted / (100 * k_per_km2), 0.5 * std::erfc(-1.0 / std::numbers::sqrt2),
              k_stratum_share);
  // Far inside the populated half the dispersion changes nothing.
  EXPECT_NEAR(mean_density_per_m2(grid, deg(0.5, 0.2), {1e3, 1e3, 0.3}), 100 * k_per_km2,
              1e-15);
}

TEST(Casualty, ADispersionReachingTheGridFromOutsideCountsAndOneFarAwayIsZero) {
  const PopulationGrid grid(half_town());
  // 0.1 deg (11 km) west of the grid's west edge (-0.05 deg): a 10 km sigma reaches in.
  const double reaching = mean_density_per_m2(grid, deg(0.5, -0.15), {10e3, 10e3, 0.0});
  EXPECT_GT(reaching, 0.05 * 100 * k_per_km2);
  EXPECT_LT(reaching, 0.5 * 100 * k_per_km2);
  EXPECT_FALSE(grid.far_from(deg(0.5, -0.15), 20e3));
  EXPECT_TRUE(grid.far_from(deg(0.5, -3.0), 20e3));
  EXPECT_TRUE(grid.far_from(deg(3.0, 0.5), 20e3));
  EXPECT_DOUBLE_EQ(mean_density_per_m2(grid, deg(0.5, -3.0), {10e3, 10e3, 0.0}), 0.0);
}

TEST(Casualty, ExpectedCasualtiesArePartsPlusTheFailureTerm) {
  const PopulationGrid grid(half_town());
  const std::vector<DebrisImpact> impacts = {{"stage1", deg(0.5, 0.2), 10.0, {}},
                                             {"fairing", deg(0.5, 0.8), 5.0, {}}};
  // Two samples over 10 s, the first over the town, the second with no impact.
  const std::vector<TraceSample> trace = {{0.0, true, deg(0.5, 0.2)},
                                          {10.0, false, deg(0.5, 0.2)}};
  const FailureModel failure{0.1, 20.0, 0.0};
  const CasualtyReport r = expected_casualties(grid, impacts, trace, failure);
  ASSERT_EQ(r.parts.size(), 2u);
  EXPECT_DOUBLE_EQ(r.parts[0].expected, 10.0 * 100 * k_per_km2);
  EXPECT_DOUBLE_EQ(r.parts[1].expected, 0.0);
  ASSERT_EQ(r.failure_conditional.size(), 2u);
  EXPECT_DOUBLE_EQ(r.failure_conditional[0], 20.0 * 100 * k_per_km2);
  EXPECT_DOUBLE_EQ(r.failure_conditional[1], 0.0);
  // P_f 0.1 spread over 10 s; the first sample stands for 5 s: 0.1 * 0.5 * 2e-3.
  EXPECT_DOUBLE_EQ(r.failure_expected, 0.1 * 0.5 * 20.0 * 100 * k_per_km2);
  EXPECT_DOUBLE_EQ(r.total, r.parts[0].expected + r.failure_expected);
  EXPECT_FALSE(r.within_limit());  // 1.1e-3 > 1e-4
}

}  // namespace
}  // namespace simspace::safety
