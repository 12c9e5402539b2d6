#include "simspace/math/geodetic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/math/frames.hpp"

namespace simspace::math {
namespace {

using constants::k_deg;
using constants::k_pi;

/// The accuracy the brief demands of geodetic_from_ecef from -10 km to 1e8 m.
constexpr double k_alt_tol_m = 1e-6;
constexpr double k_lat_tol_rad = 1e-12;
/// Longitude is one atan2 of rounded coordinates: a few eps.
constexpr double k_lon_tol_rad = 1e-14;
/// Closed-form ECEF coordinates of ~6.4e6 m computed two ways: a few ulp of 6.4e6 m (1e-9 m
/// each), so 1e-8 m.
constexpr double k_position_tol_m = 1e-8;
/// Relative agreement of radii computed two ways: a few eps.
constexpr double k_relative_tol = 1e-14;

double wrap_pi(double angle) {
  return std::remainder(angle, 2.0 * k_pi);
}

struct Errors {
  double lat = 0.0;
  double lon = 0.0;
  double alt = 0.0;
};

/// Round-trips a geodetic point and returns the errors of the recovered coordinates.
Errors round_trip(const Geodetic& g, const Ellipsoid& ell) {
  const Geodetic back = geodetic_from_ecef(ecef_from_geodetic(g, ell), ell);
  Errors e;
  e.lat = std::abs(back.lat_rad - g.lat_rad);
  // Longitude is undefined on the polar axis.
  e.lon = (std::abs(g.lat_rad) == 0.5 * k_pi) ? 0.0 : std::abs(wrap_pi(back.lon_rad - g.lon_rad));
  e.alt = std::abs(back.alt_m - g.alt_m);
  return e;
}

std::vector<double> test_latitudes_deg() {
  std::vector<double> lats;
  for (double lat = -90.0; lat <= 90.0; lat += 7.5) lats.push_back(lat);
  for (double special : {89.9999, 89.9999999, 89.99999999999, 1e-10, 1e-6, 45.0, 0.0}) {
    lats.push_back(special);
    lats.push_back(-special);
  }
  return lats;
}

TEST(Ellipsoid, FactoriesAndChecks) {
  const Ellipsoid w = Ellipsoid::wgs84();
  EXPECT_EQ(w.a_m, 6378137.0);
  EXPECT_NEAR(1.0 / w.f, 298.257223563, 1e-9);
  // WGS-84 semi-minor axis b = 6356752.3142 m (NIMA TR8350.2 table 3.3, 4 decimals given).
  EXPECT_NEAR(w.b_m(), 6356752.3142, 5e-5);
  // First eccentricity squared 0.00669437999014 (same table, 14 decimals: +-5e-15).
  EXPECT_NEAR(w.e2(), 6.69437999014e-3, 5e-15);
  EXPECT_EQ(Ellipsoid::sphere(6371e3).f, 0.0);
  EXPECT_THROW(Ellipsoid::sphere(-1.0), InputError);
  EXPECT_THROW(Ellipsoid::from_a_f(6e6, 1.0), InputError);
  EXPECT_THROW(Ellipsoid::from_a_f(0.0, 0.003), InputError);
  EXPECT_NO_THROW(Ellipsoid::from_a_f(6e6, 0.003));
}

TEST(Geodetic, EquatorAndPoleGiveSemiAxes) {
  const Ellipsoid w = Ellipsoid::wgs84();
  const Vec3 eq = ecef_from_geodetic({0.0, 0.0, 0.0}, w);
  EXPECT_NEAR(eq.x(), w.a_m, k_position_tol_m);
  EXPECT_NEAR(eq.y(), 0.0, k_position_tol_m);
  EXPECT_NEAR(eq.z(), 0.0, k_position_tol_m);
  const Vec3 pole = ecef_from_geodetic({0.5 * k_pi, 0.0, 0.0}, w);
  EXPECT_NEAR(pole.x(), 0.0, k_position_tol_m);
  EXPECT_NEAR(pole.z(), w.b_m(), k_position_tol_m);
  const Vec3 east = ecef_from_geodetic({0.0, 90.0 * k_deg, 100.0}, w);
  EXPECT_NEAR(east.y(), w.a_m + 100.0, k_position_tol_m);
  EXPECT_THROW(ecef_from_geodetic({1.6, 0.0, 0.0}, w), InputError);
}

TEST(Geodetic, Latitude45OnWgs84) {
  // Closed form at lat 45 deg, h = 0: N = a / sqrt(1 - e^2 / 2), x = N / sqrt(2),
  // z = N (1 - e^2) / sqrt(2); numerically x = 4517590.87884893 m, z = 4487348.40886592 m
  // (evaluated independently in 34-digit decimal arithmetic).
  const Ellipsoid w = Ellipsoid::wgs84();
  const Vec3 r = ecef_from_geodetic({45.0 * k_deg, 0.0, 0.0}, w);
  EXPECT_NEAR(r.x(), 4517590.87884893, k_position_tol_m);
  EXPECT_NEAR(r.z(), 4487348.40886592, k_position_tol_m);
  const Geodetic g = geodetic_from_ecef(r, w);
  EXPECT_NEAR(g.lat_rad, 45.0 * k_deg, k_lat_tol_rad);
  EXPECT_NEAR(g.alt_m, 0.0, k_alt_tol_m);
}

TEST(Geodetic, RoundTripGridWgs84) {
  const Ellipsoid w = Ellipsoid::wgs84();
  const std::vector<double> alts{-10e3, -5e3, -1.0, 0.0, 1e-3, 1.0, 1e3, 1e4, 1e5, 1e6, 3.6e7, 1e8};
  Errors worst;
  for (double lat_deg : test_latitudes_deg()) {
    for (double lon_deg : {-180.0, -97.3, 0.0, 45.0, 179.999}) {
      for (double alt : alts) {
        const Geodetic g{lat_deg * k_deg, lon_deg * k_deg, alt};
        const Errors e = round_trip(g, w);
        EXPECT_LE(e.lat, k_lat_tol_rad) << lat_deg << " " << lon_deg << " " << alt;
        EXPECT_LE(e.lon, k_lon_tol_rad) << lat_deg << " " << lon_deg << " " << alt;
        EXPECT_LE(e.alt, k_alt_tol_m) << lat_deg << " " << lon_deg << " " << alt;
        worst = {std::max(worst.lat, e.lat), std::max(worst.lon, e.lon),
                 std::max(worst.alt, e.alt)};
      }
    }
  }
  RecordProperty("worst_lat_rad", std::to_string(worst.lat));
  RecordProperty("worst_alt_m", std::to_string(worst.alt));
  std::printf("geodetic round trip worst: lat %.3e rad, lon %.3e rad, alt %.3e m\n", worst.lat,
              worst.lon, worst.alt);
}

TEST(Geodetic, RandomRoundTrips) {
  const Ellipsoid w = Ellipsoid::wgs84();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> lat(-0.5 * k_pi, 0.5 * k_pi);
  std::uniform_real_distribution<double> lon(-k_pi, k_pi);
  std::uniform_real_distribution<double> log_alt(0.0, 8.0);
  for (int n = 0; n < 20000; ++n) {
    const double alt = (n % 4 == 0) ? -1e4 * (n % 7) / 6.0 : std::pow(10.0, log_alt(rng));
    const Errors e = round_trip({lat(rng), lon(rng), alt}, w);
    ASSERT_LE(e.lat, k_lat_tol_rad);
    ASSERT_LE(e.lon, k_lon_tol_rad);
    ASSERT_LE(e.alt, k_alt_tol_m);
  }
}

TEST(Geodetic, SphereUsesExactSphericalFormulas) {
  const Ellipsoid s = Ellipsoid::sphere(constants::k_earth_mean_radius_m);
  for (double lat_deg : test_latitudes_deg()) {
    for (double alt : {-10e3, 0.0, 1e5, 1e8}) {
      const Errors e = round_trip({lat_deg * k_deg, 0.3, alt}, s);
      EXPECT_LE(e.lat, k_lat_tol_rad);
      EXPECT_LE(e.alt, k_alt_tol_m);
    }
  }
  const Vec3 r(1e6, 2e6, 3e6);
  const Geodetic g = geodetic_from_ecef(r, s);
  EXPECT_NEAR(g.alt_m, r.norm() - s.a_m, k_position_tol_m);
  EXPECT_NEAR(g.lat_rad, std::asin(r.z() / r.norm()), k_lat_tol_rad);
}

TEST(Geodetic, AxesAndCentreRegion) {
  const Ellipsoid w = Ellipsoid::wgs84();
  // On the polar axis, both hemispheres.
  const Geodetic north = geodetic_from_ecef(Vec3(0.0, 0.0, w.b_m() + 1234.5), w);
  EXPECT_EQ(north.lat_rad, 0.5 * k_pi);
  EXPECT_NEAR(north.alt_m, 1234.5, k_alt_tol_m);
  EXPECT_EQ(north.lon_rad, 0.0);
  const Geodetic south = geodetic_from_ecef(Vec3(0.0, 0.0, -w.b_m() - 10.0), w);
  EXPECT_EQ(south.lat_rad, -0.5 * k_pi);
  EXPECT_NEAR(south.alt_m, 10.0, k_alt_tol_m);
  // The centre: the poles are the nearest surface points.
  const Geodetic centre = geodetic_from_ecef(Vec3::Zero(), w);
  EXPECT_EQ(std::abs(centre.lat_rad), 0.5 * k_pi);
  EXPECT_NEAR(centre.alt_m, -w.b_m(), k_alt_tol_m);
}

/// Distance from (rho, z) to the meridian ellipse by dense sampling and golden refinement, as an
/// independent check of the nearest foot point inside the evolute.
double brute_force_distance(double rho, double z, const Ellipsoid& ell) {
  const auto dist = [&](double beta) {
    return std::hypot(ell.a_m * std::cos(beta) - rho, ell.b_m() * std::sin(beta) - z);
  };
  double best_beta = 0.0;
  double best = dist(0.0);
  constexpr int k_samples = 20000;
  for (int n = 1; n <= k_samples; ++n) {
    const double beta = -0.5 * k_pi + k_pi * n / k_samples;
    if (dist(beta) < best) {
      best = dist(beta);
      best_beta = beta;
    }
  }
  double lo = best_beta - k_pi / k_samples;
  double hi = best_beta + k_pi / k_samples;
  for (int n = 0; n < 100; ++n) {
    const double m1 = lo + 0.382 * (hi - lo);
    const double m2 = lo + 0.618 * (hi - lo);
    (dist(m1) < dist(m2) ? hi : lo) = (dist(m1) < dist(m2) ? m2 : m1);
  }
  return dist(0.5 * (lo + hi));
}

TEST(Geodetic, InsideTheEvoluteReturnsNearestFootPoint) {
  // Near the centre several normals pass through a point; the geodetic coordinates must still
  // describe the point (round trip in ECEF) and use the nearest foot point. The brute force
  // distance is accurate to ~1e-9 relative after golden refinement; 1e-6 m is ample.
  constexpr double k_consistency_tol_m = 1e-6;
  const Ellipsoid w = Ellipsoid::wgs84();
  for (const Vec3& r : {Vec3(1e4, 0.0, 1e4), Vec3(3e4, 0.0, 1.0), Vec3(3e4, 0.0, 0.0),
                        Vec3(1.0, 1.0, 1.0), Vec3(0.0, 2e4, -5e3), Vec3(4e4, 0.0, 1e-3),
                        Vec3(1e6, 1e6, 1e6), Vec3(1e-300, 0.0, 1e-300)}) {
    const Geodetic g = geodetic_from_ecef(r, w);
    ASSERT_TRUE(std::isfinite(g.lat_rad) && std::isfinite(g.alt_m));
    EXPECT_LE(std::abs(g.lat_rad), 0.5 * k_pi);
    EXPECT_LT((ecef_from_geodetic(g, w) - r).norm(), k_consistency_tol_m) << r.transpose();
    const double rho = std::hypot(r.x(), r.y());
    EXPECT_NEAR(-g.alt_m, brute_force_distance(rho, r.z(), w), k_consistency_tol_m)
        << r.transpose();
  }
}

TEST(Geodetic, RadiiOfCurvature) {
  const Ellipsoid w = Ellipsoid::wgs84();
  const double a = w.a_m;
  const double b = w.b_m();
  EXPECT_NEAR(prime_vertical_radius_m(0.0, w) / a, 1.0, k_relative_tol);
  EXPECT_NEAR(meridian_radius_m(0.0, w) / (b * b / a), 1.0, k_relative_tol);
  EXPECT_NEAR(prime_vertical_radius_m(0.5 * k_pi, w) / (a * a / b), 1.0, k_relative_tol);
  EXPECT_NEAR(meridian_radius_m(0.5 * k_pi, w) / (a * a / b), 1.0, k_relative_tol);
  // M is the derivative of meridian arc length: d(arc)/d(lat) from a central difference of
  // ECEF positions, relative step 1e-6 rad (truncation ~1e-12, rounding ~1e-9 / 1e-6 ~ 1e-3 m
  // in 1.3 m, i.e. 1e-9 relative).
  constexpr double k_fd_rel_tol = 1e-8;
  const double lat = 0.7;
  const double h = 1e-6;
  const double arc =
      (ecef_from_geodetic({lat + h, 0.0, 0.0}, w) - ecef_from_geodetic({lat - h, 0.0, 0.0}, w))
          .norm();
  EXPECT_NEAR(arc / (2.0 * h) / meridian_radius_m(lat, w), 1.0, k_fd_rel_tol);
}

TEST(Geodetic, GeocentricLatitudeAndSurfaceRadius) {
  const Ellipsoid w = Ellipsoid::wgs84();
  for (double lat_deg : test_latitudes_deg()) {
    const double lat = lat_deg * k_deg;
    const Vec3 r = ecef_from_geodetic({lat, 0.0, 0.0}, w);
    EXPECT_NEAR(geocentric_latitude_of_surface_rad(lat, w), geocentric_latitude_rad(r),
                k_lat_tol_rad);
    EXPECT_NEAR(surface_radius_m(lat, w), r.norm(), k_position_tol_m);
  }
  // Largest geodetic - geocentric difference, near 45 deg: 0.1924 deg (11.5 arc minutes).
  EXPECT_NEAR((45.0 * k_deg - geocentric_latitude_of_surface_rad(45.0 * k_deg, w)) / k_deg, 0.19242,
              1e-4);
}

}  // namespace
}  // namespace simspace::math

namespace simspace::math {
namespace {

/// Sines and cosines from the foot point's normal equal those of the angles to a few units of
/// rounding.
constexpr double k_trig_tol = 4e-16;

TEST(GeodeticFrame, SinesAndCosinesAreThoseOfTheAngles) {
  const Ellipsoid wgs84 = Ellipsoid::wgs84();
  const Ellipsoid sphere = Ellipsoid::sphere(6.371e6);
  const std::vector<Vec3> points = {
      {6.4e6, 0.0, 0.0},         {0.0, 0.0, 6.4e6},       {0.0, 0.0, -6.4e6},
      {4.0e6, -3.0e6, 3.5e6},    {-1.0e6, 2.0e6, -6.0e6}, {-6.5e6, -1.0e-3, 10.0},
      {1.0e3, 0.0, 0.0},  // inside the evolute's cusp, on the equatorial plane
      {3.0e7, 4.0e7, -2.0e7},
  };
  for (const Ellipsoid& ell : {wgs84, sphere}) {
    for (const Vec3& r : points) {
      const GeodeticFrame f = geodetic_frame_from_ecef(r, ell);
      const Geodetic g = geodetic_from_ecef(r, ell);
      EXPECT_EQ(f.position.lat_rad, g.lat_rad);
      EXPECT_EQ(f.position.alt_m, g.alt_m);
      EXPECT_NEAR(f.sin_lat, std::sin(g.lat_rad), k_trig_tol) << r.transpose();
      EXPECT_NEAR(f.cos_lat, std::cos(g.lat_rad), k_trig_tol) << r.transpose();
      EXPECT_NEAR(f.sin_lon, std::sin(g.lon_rad), k_trig_tol) << r.transpose();
      EXPECT_NEAR(f.cos_lon, std::cos(g.lon_rad), k_trig_tol) << r.transpose();
      const Mat3 from_trig = dcm_ned_from_ecef(f.sin_lat, f.cos_lat, f.sin_lon, f.cos_lon);
      EXPECT_LT((from_trig - dcm_ned_from_ecef(g.lat_rad, g.lon_rad)).cwiseAbs().maxCoeff(),
                2 * k_trig_tol);
    }
  }
}

}  // namespace
}  // namespace simspace::math
