/// GravityBlock: the model's acceleration at the ECI position; inverse-square g = -mu r / |r|^3.

#include "simspace/dynamics/gravity_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "block_fixture.hpp"
#include "simspace/core/error.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;

constexpr double k_mu_m3_s2 = 3.986004418e14;  // the earth's GM (WGS-84)
// |g| ~ 7 m/s^2 from a product and a quotient of rounded numbers.
constexpr double k_gravity_tol_m_s2 = 1e-14;

TEST(GravityBlock, ReadsThePositionAndWritesTheAcceleration) {
  FlightWorkspace f;
  f.expect_declares(GravityBlock(f.v(), std::make_shared<env::InverseSquareGravity>(k_mu_m3_s2)),
                    "gravity", {f.v().r_eci}, {f.v().gravity_eci});
}

TEST(GravityBlock, AModelIsRequired) {
  FlightWorkspace f;
  try {
    GravityBlock block(f.v(), nullptr);
    FAIL() << "a gravity block without a model was built";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "environment.gravity");
  }
}

TEST(GravityBlock, InverseSquarePointsToTheCentreWithMuOverRSquared) {
  FlightWorkspace f;
  const Vec3 r(7.0e6, -1.0e6, 2.0e6);
  f.set(f.v().r_eci, r);
  f.evaluate(GravityBlock(f.v(), std::make_shared<env::InverseSquareGravity>(k_mu_m3_s2)));
  // g = -mu r / |r|^3, |r|^2 = 49e12 + 1e12 + 4e12 = 54e12 m^2.
  const double r2 = 54.0e12;
  const double scale = -k_mu_m3_s2 / (r2 * std::sqrt(r2));
  expect_near(f.vec3(f.v().gravity_eci), Vec3(scale * 7.0e6, scale * -1.0e6, scale * 2.0e6),
              k_gravity_tol_m_s2, "gravity");
}

}  // namespace
}  // namespace simspace::dynamics
