#include "simspace/env/wind.hpp"

#include <gtest/gtest.h>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/core/units.hpp"

namespace simspace::env {
namespace {

using constants::k_pi;
// Trigonometry of exact angles in double precision.
constexpr double k_trig_abs = 1e-12;

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

TEST(ConstantWind, WestWindOf20FtPerSecondBlowsEast) {
  // NESC check-case 7: a steady 20 ft/s wind from the west.
  const ConstantWind wind(20.0 * units::k_ft_m, 1.5 * k_pi);
  expect_vec_near(wind.velocity_ned_m_s(3000.0, 10.0), Vec3(0.0, 6.096, 0.0), k_trig_abs);
}

TEST(ConstantWind, NorthWindBlowsSouth) {
  const ConstantWind wind(10.0, 0.0);
  expect_vec_near(wind.velocity_ned_m_s(0.0, 0.0), Vec3(-10.0, 0.0, 0.0), k_trig_abs);
  EXPECT_THROW(ConstantWind(-1.0, 0.0), InputError);
}

TEST(Wind, MatchesPaperEq7InTheLaunchFrame) {
  // Eq. 7: components along the launch azimuth beta and 90 deg to its left are
  // -V cos(beta - theta_w) and -V sin(beta - theta_w).
  const double v = 12.0;
  const double theta = 0.7;
  const double beta = 1.9;
  const Vec3 ned = wind_from_direction(v, theta);
  const Vec3 x1(std::cos(beta), std::sin(beta), 0.0);                            // azimuth beta
  const Vec3 x2(std::cos(beta - k_pi / 2.0), std::sin(beta - k_pi / 2.0), 0.0);  // to its left
  EXPECT_NEAR(ned.dot(x1), -v * std::cos(beta - theta), k_trig_abs);
  EXPECT_NEAR(ned.dot(x2), -v * std::sin(beta - theta), k_trig_abs);
}

TEST(NoWind, IsZero) {
  EXPECT_EQ(NoWind().velocity_ned_m_s(1e4, 3.0), Vec3::Zero());
}

TEST(LinearShearWind, InterpolatesComponentsAndHoldsOutside) {
  // 10 m/s from the north at 1 km, 10 m/s from the east at 3 km.
  const LinearShearWind wind(1000.0, 10.0, 0.0, 3000.0, 10.0, 0.5 * k_pi);
  expect_vec_near(wind.velocity_ned_m_s(0.0, 0.0), Vec3(-10.0, 0.0, 0.0), k_trig_abs);
  expect_vec_near(wind.velocity_ned_m_s(5000.0, 0.0), Vec3(0.0, -10.0, 0.0), k_trig_abs);
  // Halfway: the component average (speed sqrt(50)), not a rotated 10 m/s vector.
  expect_vec_near(wind.velocity_ned_m_s(2000.0, 0.0), Vec3(-5.0, -5.0, 0.0), k_trig_abs);
  EXPECT_THROW(LinearShearWind(3000.0, 1.0, 0.0, 1000.0, 1.0, 0.0), InputError);
}

TEST(TableWind, InterpolatesNorthAndEastComponents) {
  const TableWind wind({0.0, 1000.0, 2000.0}, {0.0, 10.0, 20.0}, {0.0, 0.0, 0.5 * k_pi},
                       interp::Method::linear);
  expect_vec_near(wind.velocity_ned_m_s(500.0, 0.0), Vec3(-5.0, 0.0, 0.0), k_trig_abs);
  expect_vec_near(wind.velocity_ned_m_s(1500.0, 0.0), Vec3(-5.0, -10.0, 0.0), k_trig_abs);
  expect_vec_near(wind.velocity_ned_m_s(9000.0, 0.0), Vec3(0.0, -20.0, 0.0), k_trig_abs);
  EXPECT_THROW(TableWind({0.0, 1.0}, {1.0}, {0.0, 0.0}), InputError);
  EXPECT_THROW(TableWind({0.0, 1.0}, {1.0, -2.0}, {0.0, 0.0}), InputError);
}

TEST(Wind, RateAlongThePathIsTheAltitudeGradientTimesTheClimbRate) {
  // The shear above: d(wind)/dh = ((0, -10) - (-10, 0)) / 2000 m = (5e-3, -5e-3) 1/s; climbing
  // at 200 m/s through 2 km the wind changes at (1, -1, 0) m/s^2 (exact: linear in altitude).
  const LinearShearWind shear(1000.0, 10.0, 0.0, 3000.0, 10.0, 0.5 * k_pi);
  expect_vec_near(shear.rate_ned_m_s2(2000.0, 200.0, 0.0), Vec3(1.0, -1.0, 0.0), 1e-9);
  expect_vec_near(shear.rate_ned_m_s2(2000.0, -200.0, 0.0), Vec3(-1.0, 1.0, 0.0), 1e-9);
  expect_vec_near(shear.rate_ned_m_s2(5000.0, 200.0, 0.0), Vec3::Zero(), 1e-12);  // held above
  expect_vec_near(ConstantWind(20.0, 1.0).rate_ned_m_s2(2000.0, 200.0, 0.0), Vec3::Zero(), 0.0);
  expect_vec_near(NoWind().rate_ned_m_s2(2000.0, 200.0, 0.0), Vec3::Zero(), 0.0);
}

}  // namespace
}  // namespace simspace::env
