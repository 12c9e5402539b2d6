/// Every physical constant and conversion factor pinned to its published value: a defining or
/// exact value compared exactly, a derived one to half a unit of the last printed digit.

#include "simspace/core/constants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "simspace/core/units.hpp"

namespace simspace {
namespace {

namespace wgs84 = constants::wgs84;
namespace us76 = constants::us76;

/// Half a unit of the last digit of a value printed with `digits` significant digits.
double half_last_digit(double printed, int digits) {
  return 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(printed))) - digits + 1);
}

TEST(Constants, MathematicsIsExact) {
  EXPECT_EQ(constants::k_pi, std::numbers::pi);
  EXPECT_EQ(constants::k_deg * 180.0, std::numbers::pi);
}

TEST(Constants, StandardGravityIsTheCgpmValue) {
  // 3rd CGPM (1901): g_n = 9.80665 m/s^2 exactly; US76 adopts the same g0.
  EXPECT_EQ(constants::k_g0_m_s2, 9.80665);
  EXPECT_EQ(us76::k_g0_m_s2, 9.80665);
}

TEST(Constants, Wgs84DefiningParameters) {
  // NIMA TR8350.2, 3rd ed. (2000), table 3.1: the four defining parameters, exact by definition.
  EXPECT_EQ(wgs84::k_a_m, 6378137.0);
  EXPECT_EQ(wgs84::k_inv_f, 298.257223563);
  EXPECT_EQ(wgs84::k_gm_m3_s2, 3.986004418e14);
  EXPECT_EQ(wgs84::k_omega_rad_s, 7.292115e-5);
}

TEST(Constants, Wgs84DerivedGeometryToThePrintedDigits) {
  // TR8350.2 table 3.3: b = 6356752.3142 m, e^2 = 6.69437999014e-3; f = 1/298.257223563 =
  // 3.35281066474748e-3 to 15 digits.
  EXPECT_NEAR(wgs84::k_b_m, 6356752.3142, half_last_digit(6356752.3142, 11));
  EXPECT_NEAR(wgs84::k_e2, 6.69437999014e-3, half_last_digit(6.69437999014e-3, 12));
  EXPECT_NEAR(wgs84::k_f, 3.35281066474748e-3, half_last_digit(3.35281066474748e-3, 15));
}

TEST(Constants, J2IsTheWgs84EllipsoidValue) {
  // J2 = -sqrt(5) C20bar of the WGS 84 ellipsoid's normal field, C20bar = -0.484166774985e-3
  // (TR8350.2 table 3.4), i.e. 1.0826298213e-3, carried to 9 digits. Not EGM96's C20bar
  // (-0.484165371736e-3, J2 = 1.0826266836e-3), which differs in the 6th digit.
  EXPECT_EQ(wgs84::k_j2, 1.08262982e-3);
  EXPECT_NEAR(wgs84::k_j2, -std::sqrt(5.0) * -0.484166774985e-3, half_last_digit(1.08262982e-3, 9));
}

TEST(Constants, J3J4AreTheSgp4Wgs84Values) {
  // These two match the "wgs84" gravity constants of SGP4 (Vallado, Crawford, Hujsak and
  // Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753), which pairs them with
  // J2 = 1.08262998905e-3: a different set from the J2 above (see J2IsTheWgs84EllipsoidValue).
  EXPECT_EQ(wgs84::k_j3, -2.53215306e-6);
  EXPECT_EQ(wgs84::k_j4, -1.61098761e-6);
}

TEST(Constants, MeanEarthRadiusIsR1) {
  // IUGG mean radius R1 = (2a + b)/3 = 6371008.7714 m for WGS 84 (TR8350.2 table 3.3),
  // rounded to 0.1 m in constants.hpp.
  EXPECT_EQ(constants::k_earth_mean_radius_m, 6371008.8);
  EXPECT_NEAR((2.0 * wgs84::k_a_m + wgs84::k_b_m) / 3.0, 6371008.7714, 0.5e-4);
}

TEST(Constants, Us76AdoptedConstants) {
  // U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), part 1, the adopted constants.
  EXPECT_EQ(us76::k_r_star, 8.31432e3);  // J/(kmol K)
  EXPECT_EQ(us76::k_m0, 28.9644);        // kg/kmol
  EXPECT_EQ(us76::k_r0_m, 6356766.0);    // m, effective earth radius of the geopotential
  EXPECT_EQ(us76::k_p0_pa, 101325.0);
  EXPECT_EQ(us76::k_t0_k, 288.15);
  EXPECT_EQ(us76::k_gamma, 1.40);
  EXPECT_EQ(us76::k_avogadro, 6.022169e26);    // 1/kmol
  EXPECT_EQ(us76::k_boltzmann, 1.380622e-23);  // J/K
}

TEST(Constants, Us76SeaLevelValuesFollowFromTheAdoptedConstants) {
  // US76 sea-level values: rho0 = 1.2250 kg/m^3, a0 = 340.294 m/s, pressure scale height
  // H_p = 8434.5 m. (R* / N_A is 1.3806188e-23, not the adopted k: US76's R* predates its
  // N_A and k, so that pair is not checked.)
  const double rho0 = us76::k_p0_pa * us76::k_m0 / (us76::k_r_star * us76::k_t0_k);
  const double a0 = std::sqrt(us76::k_gamma * us76::k_r_star * us76::k_t0_k / us76::k_m0);
  const double hp = us76::k_r_star * us76::k_t0_k / (us76::k_m0 * us76::k_g0_m_s2);
  EXPECT_NEAR(rho0, 1.2250, half_last_digit(1.2250, 5));
  EXPECT_NEAR(a0, 340.294, half_last_digit(340.294, 6));
  EXPECT_NEAR(hp, 8434.5, half_last_digit(8434.5, 5));
}

TEST(Units, ExactDefinitions) {
  // International yard and pound (1959); NIST SP 811 (2008), appendix B.9: exact factors.
  EXPECT_EQ(units::k_ft_m, 0.3048);
  EXPECT_EQ(units::k_mi_m, 1609.344);
  EXPECT_EQ(units::k_nmi_m, 1852.0);
  EXPECT_EQ(units::k_lb_kg, 0.45359237);
  EXPECT_EQ(units::k_rankine_k, 5.0 / 9.0);
  // lbf = lb x g_n = 4.4482216152605 N exactly (SP 811 B.9), to double rounding.
  EXPECT_NEAR(units::k_lbf_n, 4.4482216152605, 4.0 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(units::k_mi_m, 5280.0 * units::k_ft_m);
}

TEST(Units, DerivedFactorsToSp811Digits) {
  // NIST SP 811 (2008), appendix B.9, printed to 7 digits.
  EXPECT_NEAR(units::k_slug_kg, 14.59390, half_last_digit(14.59390, 7));
  EXPECT_NEAR(units::k_psf_pa, 47.88026, half_last_digit(47.88026, 7));
  EXPECT_NEAR(units::k_slug_ft3_kg_m3, 515.3788, half_last_digit(515.3788, 7));
  EXPECT_NEAR(units::k_slug_ft2_kg_m2, 1.355818, half_last_digit(1.355818, 7));
}

}  // namespace
}  // namespace simspace
