/// AttitudeBlock (the DCM of the normalised attitude quaternion) and AirRelativeRatesBlock
/// (omega_air = omega - C_body_eci (0, 0, w_e), eq. 2-3).

#include "simspace/dynamics/attitude_block.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;
using testing::rows;

// DCM entries of unit size from a few products of rounded quaternion components.
constexpr double k_dcm_tol = 1e-15;

/// The DCM of a unit quaternion (w, x, y, z) in the convention of rotations.hpp (Eigen's
/// toRotationMatrix, v_b = C v_a), written out.
Mat3 dcm_of_unit(double w, double x, double y, double z) {
  return rows({1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
              {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
              {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)});
}

TEST(AttitudeBlock, ReadsTheQuaternionAndWritesTheDcm) {
  FlightWorkspace f;
  f.expect_declares(AttitudeBlock(f.v()), "attitude", {f.v().q_body_from_eci},
                    {f.v().dcm_body_from_eci});
}

TEST(AttitudeBlock, ANinetyDegreeYaw) {
  // Body = ECI turned +90 deg about z: q = (cos 45, 0, 0, -sin 45) (rotations.hpp); the passive
  // rot_z(90 deg) has rows (0, 1, 0), (-1, 0, 0), (0, 0, 1).
  FlightWorkspace f;
  const double h = std::sqrt(0.5);
  f.set(f.v().q_body_from_eci, {h, 0.0, 0.0, -h});
  f.evaluate(AttitudeBlock(f.v()));
  expect_near(f.mat3(f.v().dcm_body_from_eci),
              rows({0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}), k_dcm_tol, "dcm");
}

TEST(AttitudeBlock, ANonNormalisedQuaternionGivesTheNormalisedDcm) {
  // (1, 2, 3, 4) has norm sqrt(30): the DCM is that of (1, 2, 3, 4) / sqrt(30).
  FlightWorkspace f;
  f.set(f.v().q_body_from_eci, {1.0, 2.0, 3.0, 4.0});
  f.evaluate(AttitudeBlock(f.v()));
  const double n = std::sqrt(30.0);
  const Mat3 dcm = f.mat3(f.v().dcm_body_from_eci);
  expect_near(dcm, dcm_of_unit(1.0 / n, 2.0 / n, 3.0 / n, 4.0 / n), k_dcm_tol, "dcm");
  // Orthonormal, not scaled by |q|^2 = 30.
  expect_near(Mat3(dcm * dcm.transpose()), Mat3::Identity(), 4 * k_dcm_tol, "C C^T");
}

TEST(AirRelativeRatesBlock, ReadsRateAndAttitudeAndWritesTheAirRelativeRate) {
  FlightWorkspace f;
  f.expect_declares(AirRelativeRatesBlock(f.v(), 7.292115e-5), "air_relative_rates",
                    {f.v().omega_body, f.v().dcm_body_from_eci}, {f.v().omega_air_body});
}

TEST(AirRelativeRatesBlock, TheEarthsRateIsRemovedInBodyAxes) {
  // Body x along ECI z (a pitched-up body at the north pole, say): C_body_eci (0, 0, w_e) =
  // (w_e, 0, 0), so only the roll rate changes.
  constexpr double k_earth_rate_rad_s = 7.292115e-5;
  FlightWorkspace f;
  f.set(f.v().omega_body, Vec3(0.01, -0.02, 0.03));
  f.set(f.v().dcm_body_from_eci, rows({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}));
  f.evaluate(AirRelativeRatesBlock(f.v(), k_earth_rate_rad_s));
  // One rounding of 0.01 - w_e.
  constexpr double k_rate_tol_rad_s = 1e-17;
  expect_near(f.vec3(f.v().omega_air_body), Vec3(0.01 - k_earth_rate_rad_s, -0.02, 0.03),
              k_rate_tol_rad_s, "omega_air_body");
}

}  // namespace
}  // namespace simspace::dynamics
