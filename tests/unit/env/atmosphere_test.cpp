#include "simspace/env/atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::env {
namespace {

namespace us76 = simspace::constants::us76;

// Closed-form expressions evaluated in double precision: a few ulps.
constexpr double k_closed_form_rel = 1e-14;

TEST(ExponentialAtmosphere, FollowsItsClosedForm) {
  const ExponentialAtmosphere atm(1.225, 7200.0, 250.0);
  const double h = 14400.0;  // two scale heights
  const AtmosphereSample s = atm.at(h);
  const double rho = 1.225 * std::exp(-2.0);
  EXPECT_NEAR(s.density_kg_m3, rho, k_closed_form_rel * rho);
  EXPECT_NEAR(s.pressure_pa, rho * us76::k_r_star * 250.0 / us76::k_m0,
              k_closed_form_rel * s.pressure_pa);
  EXPECT_DOUBLE_EQ(s.temperature_k, 250.0);
  EXPECT_NEAR(s.speed_of_sound_m_s, std::sqrt(1.4 * us76::k_r_star * 250.0 / us76::k_m0), 1e-12);
  EXPECT_DOUBLE_EQ(s.molecular_weight_kg_kmol, us76::k_m0);
}

TEST(ExponentialAtmosphere, RejectsNonPositiveArguments) {
  EXPECT_THROW(ExponentialAtmosphere(0.0, 7200.0), InputError);
  EXPECT_THROW(ExponentialAtmosphere(1.2, -1.0), InputError);
  EXPECT_THROW(ExponentialAtmosphere(1.2, 7200.0, std::nan("")), InputError);
  try {
    ExponentialAtmosphere(1.2, 0.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "exponential.scale_height");
  }
}

TEST(Atmosphere, BelowRangeThrowsOutOfRangeNamingModelAndRange) {
  const ExponentialAtmosphere atm(1.225, 7200.0);
  try {
    (void)atm.at(-6000.0);
    FAIL() << "expected OutOfRange";
  } catch (const OutOfRange& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exponential"), std::string::npos) << what;
    EXPECT_NE(what.find("-6000"), std::string::npos) << what;
    EXPECT_NE(what.find("-5000"), std::string::npos) << what;
    EXPECT_DOUBLE_EQ(e.altitude_m(), -6000.0);
  }
  // OutOfRange is a std::out_of_range, so generic handlers catch it too.
  EXPECT_THROW((void)atm.at(-6000.0), std::out_of_range);
}

TEST(Atmosphere, IdealGasSpeedOfSoundIsTheStandardsFormula) {
  // US76 sea level: a0 = sqrt(1.4 x 8314.32 x 288.15 / 28.9644) = 340.294 m/s (NOAA-S/T
  // 76-1562, table I, printed to 6 digits).
  EXPECT_NEAR(ideal_gas_speed_of_sound_m_s(288.15, 28.9644), 340.294, 0.0005);
  // Above 86 km the mean molecular weight falls: at 16 kg/kmol the speed scales as 1/sqrt(M).
  EXPECT_NEAR(ideal_gas_speed_of_sound_m_s(288.15, 16.0) /
                  ideal_gas_speed_of_sound_m_s(288.15, 28.9644),
              std::sqrt(28.9644 / 16.0), 1e-14);
  EXPECT_TRUE(std::isnan(ideal_gas_speed_of_sound_m_s(0.0, 28.9644)));
  EXPECT_TRUE(std::isnan(ideal_gas_speed_of_sound_m_s(288.15, std::nan(""))));
  // Every model uses it.
  EXPECT_EQ(ExponentialAtmosphere(1.225, 7200.0, 250.0).at(0.0).speed_of_sound_m_s,
            ideal_gas_speed_of_sound_m_s(250.0, 28.9644));
}

TEST(Atmosphere, NanAltitudeIsANumericalError) {
  const ExponentialAtmosphere atm(1.225, 7200.0);
  EXPECT_THROW((void)atm.at(std::nan("")), NumericalError);
}

TEST(MakeAtmosphere, BuildsKnownModelsByName) {
  EXPECT_EQ(make_atmosphere("us76")->name(), "us76");
  const auto exp = make_atmosphere("exponential");
  EXPECT_EQ(exp->name(), "exponential");
  EXPECT_NEAR(exp->at(0.0).density_kg_m3, 1.225, 1e-15);
  EXPECT_NEAR(exp->at(7200.0).density_kg_m3, 1.225 / std::exp(1.0), 1e-15);
}

TEST(MakeAtmosphere, UnknownNameListsTheKnownNames) {
  try {
    (void)make_atmosphere("isa");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where().key, "atmosphere");
    EXPECT_NE(what.find("'isa'"), std::string::npos) << what;
    EXPECT_NE(what.find("us76"), std::string::npos) << what;
    EXPECT_NE(what.find("exponential"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace simspace::env
