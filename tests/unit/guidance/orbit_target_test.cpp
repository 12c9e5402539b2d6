// Targets of the explicit guidance: vis-viva insertion states, orbit energies and angular
// momenta, target planes, and the apsides of a coast, against values worked out by hand.

#include "simspace/guidance/orbit_target.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "simspace/core/error.hpp"
#include "simspace/env/gravity.hpp"

namespace simspace::guidance {
namespace {

constexpr double k_mu = 3.986004418e14;
constexpr double k_deg = std::numbers::pi / 180.0;

TEST(OrbitTarget, InsertionOnAnOrbitFollowsVisVivaAndTheAngularMomentum) {
  const double rp = 6578.137e3, ra = 6978.137e3;
  // At perigee: v = sqrt(mu (2/rp - 2/(rp+ra))), gamma = 0.
  const InsertionTarget p = insertion_on_orbit(rp, ra, rp, k_mu);
  EXPECT_NEAR(p.speed_m_s, std::sqrt(k_mu * (2.0 / rp - 2.0 / (rp + ra))), 1e-9);
  EXPECT_NEAR(p.flight_path_rad, 0.0, 1e-7);
  // Half way: cos(gamma) = h / (r v), h = sqrt(2 mu rp ra / (rp + ra)).
  const double r = 0.5 * (rp + ra);
  const InsertionTarget m = insertion_on_orbit(rp, ra, r, k_mu);
  const double v = std::sqrt(k_mu / r);  // at r = a, v^2 = mu / a
  const double h = std::sqrt(2.0 * k_mu * rp * ra / (rp + ra));
  EXPECT_NEAR(m.speed_m_s, v, 1e-9);
  EXPECT_NEAR(m.flight_path_rad, std::acos(h / (r * v)), 1e-12);
  EXPECT_GT(m.flight_path_rad, 0.0);  // the ascending branch
  EXPECT_THROW(insertion_on_orbit(rp, ra, ra + 1.0e3, k_mu), InputError);
  EXPECT_THROW(insertion_on_orbit(ra, rp, r, k_mu), InputError);
}

TEST(OrbitTarget, OrbitTargetsCarryTheEnergyAndAngularMomentum) {
  const double rp = 6578.137e3, ra = 6978.137e3;
  const InsertionTarget t = orbit_target(rp, ra, k_mu);
  EXPECT_EQ(t.kind, InsertionTarget::Kind::orbit);
  EXPECT_DOUBLE_EQ(t.energy_j_kg, -k_mu / (rp + ra));
  // h = rp vp at perigee.
  EXPECT_NEAR(t.angular_momentum_m2_s, rp * std::sqrt(k_mu * (2.0 / rp - 2.0 / (rp + ra))), 1e-3);
  EXPECT_EQ(orbit_target(ra, ra, k_mu).kind, InsertionTarget::Kind::apsis);
}

TEST(OrbitTarget, PlaneNormalsHaveTheirInclinationAndNode) {
  // i = 90 deg, RAAN = 0: the orbit contains the z axis and the node on +x; normal -y.
  const Vec3 n = plane_normal(90.0 * k_deg, 0.0);
  EXPECT_NEAR((n - Vec3(0.0, -1.0, 0.0)).norm(), 0.0, 1e-15);
  const Vec3 m = plane_normal(35.0 * k_deg, 240.0 * k_deg);
  EXPECT_NEAR(std::acos(m.z()), 35.0 * k_deg, 1e-14);
  // The node vector z x n points at the RAAN.
  const Vec3 node = Vec3::UnitZ().cross(m);
  EXPECT_NEAR(std::atan2(node.y(), node.x()), (240.0 - 360.0) * k_deg, 1e-14);
}

TEST(OrbitTarget, ThePlaneThroughTheVehicleContainsItAndTurnsWithIt) {
  // At latitude 28.5 deg heading north-east: the 35 deg plane through r, prograde.
  const double lat = 28.5 * k_deg;
  const Vec3 r = 6.5e6 * Vec3(std::cos(lat), 0.0, std::sin(lat));
  const Vec3 east(0.0, 1.0, 0.0);
  const Vec3 north(-std::sin(lat), 0.0, std::cos(lat));
  const auto n = plane_through(r, 7.0e3 * (0.8 * east + 0.6 * north), 35.0 * k_deg);
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(n->dot(r), 0.0, 1e-6);
  EXPECT_NEAR(std::acos(n->z()), 35.0 * k_deg, 1e-12);
  EXPECT_GT(n->dot(r.cross(east + north)), 0.0);  // along r x v: the ascending pass
  // Heading south-east, the descending pass.
  const auto s = plane_through(r, 7.0e3 * (0.8 * east - 0.6 * north), 35.0 * k_deg);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->dot(r), 0.0, 1e-6);
  EXPECT_LT((*s - *n).norm(), 2.0);
  EXPECT_GT((*s - *n).norm(), 0.1);
  // Below the latitude: no plane.
  EXPECT_FALSE(plane_through(r, 7.0e3 * east, 20.0 * k_deg).has_value());
}

TEST(OrbitTarget, TheApsidesOfAKeplerCoastAreTheOrbitsOwn) {
  // From a point of a 300 x 800 km orbit (not at an apsis), in a point-mass field: the
  // flown apsides are rp and ra (measured: the 5 s steps err by 0.1 m at perigee, 10 s by
  // 1.8 m; the Hermite cubic over a step by millimetres).
  const double rp = 6678.137e3, ra = 7178.137e3;
  const InsertionTarget s = insertion_on_orbit(rp, ra, 6900.0e3, k_mu);
  const Vec3 r(6900.0e3, 0.0, 0.0);
  const Vec3 v = s.speed_m_s * Vec3(std::sin(s.flight_path_rad), std::cos(s.flight_path_rad), 0.0);
  const env::InverseSquareGravity g(k_mu);
  const auto [lo, hi] = flown_apsides(r, v, g, k_mu);
  constexpr double k_apsis_tol_m = 1.0;
  EXPECT_NEAR(lo, rp, k_apsis_tol_m);
  EXPECT_NEAR(hi, ra, k_apsis_tol_m);
}

}  // namespace
}  // namespace simspace::guidance
