#include "simspace/env/gravity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::env {
namespace {

namespace wgs84 = simspace::constants::wgs84;

// Central differences of the potential with step h = 1 m at r ~ 7e6 m: truncation
// ~ |a| (h/r)^2 ~ 2e-13 relative, round-off ~ eps |U| / h ~ 6e7 * 2.2e-16 = 1.3e-8 m/s^2.
constexpr double k_fd_step_m = 1.0;
constexpr double k_fd_abs_m_s2 = 5e-8;

Vec3 minus_gradient(const Gravity& g, const Vec3& r) {
  Vec3 out;
  for (int i = 0; i < 3; ++i) {
    Vec3 dr = Vec3::Zero();
    dr[i] = k_fd_step_m;
    out[i] = -(g.potential(r + dr) - g.potential(r - dr)) / (2.0 * k_fd_step_m);
  }
  return out;
}

const Vec3 k_points_m[] = {
    {7.0e6, 0.0, 0.0}, {0.0, 0.0, 6.6e6}, {3.1e6, -4.2e6, 4.4e6}, {-5.0e6, 1.0e6, -3.5e6}};

TEST(Gravity, AccelerationIsMinusGradientOfPotential) {
  const InverseSquareGravity point(wgs84::k_gm_m3_s2);
  const ZonalGravity zonal(wgs84::k_gm_m3_s2, wgs84::k_a_m, wgs84::k_j2, wgs84::k_j3, wgs84::k_j4);
  const ConstantGravity flat(Vec3(0.1, -0.2, 9.80665));
  for (const Gravity* g : {static_cast<const Gravity*>(&point), static_cast<const Gravity*>(&zonal),
                           static_cast<const Gravity*>(&flat)}) {
    for (const Vec3& r : k_points_m) {
      const Vec3 diff = g->acceleration(r) - minus_gradient(*g, r);
      EXPECT_LT(diff.norm(), k_fd_abs_m_s2) << r.transpose();
    }
  }
}

TEST(ZonalGravity, J2AtEquatorAndPoleMatchHandValues) {
  // Hand values: a_r = -mu/r^2 (1 + 3/2 J2 (Re/r)^2) at the equator,
  //              a_r = -mu/r^2 (1 - 3 J2 (Re/r)^2) at the pole; J3 = J4 = 0.
  const double mu = wgs84::k_gm_m3_s2;
  const double re = wgs84::k_a_m;
  const double j2 = wgs84::k_j2;
  const ZonalGravity g(mu, re, j2);
  const double r = 7.0e6;
  const double q2 = (re / r) * (re / r);
  const Vec3 eq = g.acceleration(Vec3(0.0, r, 0.0));
  EXPECT_NEAR(eq.y(), -mu / (r * r) * (1.0 + 1.5 * j2 * q2), 1e-14 * mu / (r * r));
  EXPECT_NEAR(eq.x(), 0.0, 1e-15);
  EXPECT_NEAR(eq.z(), 0.0, 1e-15);
  const Vec3 pole = g.acceleration(Vec3(0.0, 0.0, -r));
  EXPECT_NEAR(pole.z(), mu / (r * r) * (1.0 - 3.0 * j2 * q2), 1e-14 * mu / (r * r));
  // Off-axis, J2 pulls towards the equatorial plane: the z component is stronger than the
  // point mass's.
  const Vec3 r45(5.0e6, 0.0, 5.0e6);
  const Vec3 point = InverseSquareGravity(mu).acceleration(r45);
  EXPECT_LT(g.acceleration(r45).z(), point.z());
}

// Published WGS-84 values written out here, not read from constants.hpp, so that a slip in a
// constant (J2 x 1.005, say) fails the comparisons below: GM and a (TR8350.2 table 3.1),
// J2 = -sqrt(5) C20bar = 1.08262982e-3 (table 3.4).
constexpr double k_pub_gm_m3_s2 = 3.986004418e14;
constexpr double k_pub_a_m = 6378137.0;
constexpr double k_pub_j2 = 1.08262982e-3;
// The J2 part of the code's acceleration (total minus point mass) carries the rounding of the
// total, a few ulps of 8-10 m/s^2 ~ 5e-15 m/s^2, against a J2 part of ~1e-2 m/s^2: up to
// ~5e-13 of it (measured 1e-14 .. 4.2e-13 over the points below). A J2 off by 1 part in 200
// misses by 5e-3.
constexpr double k_j2_rel_tol = 1e-12;

/// Hand J2 acceleration, from U_J2 = (mu J2 a^2 / 2) (3 z^2 / r^5 - 1 / r^3) (the n = 2 term
/// of U = -(mu/r) [1 - J2 (a/r)^2 P2(z/r)]): with rho^2 = x^2 + y^2,
///   -dU_J2/drho = -(3/2) mu J2 a^2 rho / r^5 (1 - 5 z^2/r^2)
///   -dU_J2/dz   = -(3/2) mu J2 a^2 z   / r^5 (3 - 5 z^2/r^2).
/// Returns (a_rho, a_z).
std::pair<double, double> hand_j2_rho_z(double rho, double z) {
  const double r2 = rho * rho + z * z;
  const double r5 = r2 * r2 * std::sqrt(r2);
  const double k = 1.5 * k_pub_gm_m3_s2 * k_pub_j2 * k_pub_a_m * k_pub_a_m / r5;
  const double z2_r2 = z * z / r2;
  return {-k * rho * (1.0 - 5.0 * z2_r2), -k * z * (3.0 - 5.0 * z2_r2)};
}

/// The code's J2 part at (r, latitude, longitude): the model built as io/environment_loader.cpp
/// builds `gravity: j2`, minus the hand point mass -mu r_vec / r^3.
Vec3 code_j2_part(double r, double lat_deg, double lon_deg) {
  const double lat = lat_deg * constants::k_deg;
  const double lon = lon_deg * constants::k_deg;
  const Vec3 pos(r * std::cos(lat) * std::cos(lon), r * std::cos(lat) * std::sin(lon),
                 r * std::sin(lat));
  const ZonalGravity j2(wgs84::k_gm_m3_s2, wgs84::k_a_m, wgs84::k_j2);
  return j2.acceleration(pos) + (k_pub_gm_m3_s2 / (r * r * r)) * pos;
}

TEST(ZonalGravity, J2TermMatchesTheClosedFormGradient) {
  struct Point {
    double r_m, lat_deg, lon_deg;
  };
  const Point points[] = {{k_pub_a_m, 0.0, 0.0}, {k_pub_a_m, 90.0, 0.0}, {k_pub_a_m, 45.0, 30.0},
                          {7.0e6, 0.0, 120.0},   {7.0e6, -90.0, 0.0},    {7.0e6, 45.0, -60.0},
                          {7.0e6, -30.0, 200.0}};
  for (const Point& p : points) {
    const double lat = p.lat_deg * constants::k_deg;
    const double lon = p.lon_deg * constants::k_deg;
    const auto [a_rho, a_z] = hand_j2_rho_z(p.r_m * std::cos(lat), p.r_m * std::sin(lat));
    const Vec3 expected(a_rho * std::cos(lon), a_rho * std::sin(lon), a_z);
    const Vec3 got = code_j2_part(p.r_m, p.lat_deg, p.lon_deg);
    EXPECT_LT((got - expected).norm(), k_j2_rel_tol * expected.norm())
        << "r " << p.r_m << " lat " << p.lat_deg << " lon " << p.lon_deg << ": got "
        << got.transpose() << ", expected " << expected.transpose();
  }
}

TEST(ZonalGravity, J2TermAtTheEquatorIsOneAndAHalfJ2MuOverASquared) {
  // On the equator at r = a the J2 term points inward (the equatorial bulge pulls harder) with
  // magnitude (3/2) J2 mu / a^2 = 1.5 * 1.08262982e-3 * 3.986004418e14 / 6378137^2
  // = 1.59119e-2 m/s^2.
  const double magnitude = 1.5 * k_pub_j2 * k_pub_gm_m3_s2 / (k_pub_a_m * k_pub_a_m);
  EXPECT_NEAR(magnitude, 1.59119e-2, 0.5e-7);
  const Vec3 got = code_j2_part(k_pub_a_m, 0.0, 0.0);
  EXPECT_NEAR(got.x(), -magnitude, k_j2_rel_tol * magnitude);
  EXPECT_EQ(got.y(), 0.0);
  EXPECT_EQ(got.z(), 0.0);
}

TEST(ZonalGravity, WgsNormalGravityAtEquatorNeedsTheCentrifugalTerm) {
  // WGS-84 normal gravity at the equator, gamma_e = 9.7803253359 m/s^2 (NIMA TR8350.2 table
  // 3.4), is gravitation minus omega^2 a. Gravity excludes the centrifugal part, which the
  // equations of motion in the rotating frame add. The J2-J4 truncation and the sphere-vs-
  // ellipsoid difference leave ~1e-4 m/s^2.
  const ZonalGravity g(wgs84::k_gm_m3_s2, wgs84::k_a_m, wgs84::k_j2, wgs84::k_j3, wgs84::k_j4);
  const double gravitation = -g.acceleration(Vec3(wgs84::k_a_m, 0.0, 0.0)).x();
  const double centrifugal = wgs84::k_omega_rad_s * wgs84::k_omega_rad_s * wgs84::k_a_m;
  EXPECT_NEAR(gravitation - centrifugal, 9.7803253359, 1e-4);
  EXPECT_GT(gravitation, 9.81);  // without the centrifugal term it is ~9.814
}

TEST(InverseSquareGravity, PaperEq17FromSurfaceGravity) {
  const double re = constants::k_earth_mean_radius_m;
  const auto g = InverseSquareGravity::from_surface_gravity(constants::k_g0_m_s2, re);
  EXPECT_NEAR(g.acceleration(Vec3(0.0, 0.0, re)).z(), -constants::k_g0_m_s2, 1e-13);
  const double r = 2.0 * re;  // g0 (Re/R)^2 = g0 / 4
  EXPECT_NEAR(g.acceleration(Vec3(r, 0.0, 0.0)).norm(), constants::k_g0_m_s2 / 4.0, 1e-13);
  EXPECT_THROW(InverseSquareGravity(-1.0), InputError);
  EXPECT_THROW(ZonalGravity(1.0, 0.0, 1e-3), InputError);
}

TEST(ConstantGravity, IsUniform) {
  const ConstantGravity g(Vec3(0.0, 0.0, 9.80665));
  EXPECT_EQ(g.acceleration(Vec3(1e3, -4e2, 7.0)), Vec3(0.0, 0.0, 9.80665));
  EXPECT_DOUBLE_EQ(g.potential(Vec3(0.0, 0.0, -100.0)), 980.665);  // 100 m up (NED z = -100)
  EXPECT_THROW(ConstantGravity(Vec3(0.0, std::nan(""), 0.0)), InputError);
}

}  // namespace
}  // namespace simspace::env
