/// AtmosphereBlock: vacuum without a model, a model's values passed through, and the ideal-gas
/// speed of sound a = sqrt(gamma R* T / M) (NOAA-S/T 76-1562 eq. 50) where the model defines
/// none.

#include "simspace/dynamics/atmosphere_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "block_fixture.hpp"
#include "simspace/env/table_atmosphere.hpp"
#include "simspace/env/us76_atmosphere.hpp"

namespace simspace::dynamics {
namespace {

using testing::FlightWorkspace;

// The U.S. Standard Atmosphere 1976 constants, written out: gamma and R* [J/(kmol K)].
constexpr double k_gamma = 1.40;
constexpr double k_r_star = 8314.32;
constexpr double k_m0_kg_kmol = 28.9644;
// A square root and a few products of O(1e4) numbers: a few roundings, relative.
constexpr double k_rounding_rel = 1e-14;

/// An atmosphere that returns one fixed sample at every altitude.
class FixedAtmosphere final : public env::Atmosphere {
 public:
  explicit FixedAtmosphere(const env::AtmosphereSample& sample)
      : Atmosphere(-1.0e4, 1.0e6, false), sample_(sample) {}
  std::string_view name() const override { return "fixed"; }

 private:
  env::AtmosphereSample do_at(double) const override { return sample_; }
  env::AtmosphereSample sample_;
};

/// Evaluates an atmosphere block on `model` at `altitude_m`; returns the workspace.
FlightWorkspace sample_at(std::shared_ptr<const env::Atmosphere> model, double altitude_m) {
  FlightWorkspace f;
  f.set(f.v().altitude, altitude_m);
  f.evaluate(AtmosphereBlock(f.v(), std::move(model)));
  return f;
}

TEST(AtmosphereBlock, ReadsTheAltitudeAndWritesTheFourAmbientValues) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(AtmosphereBlock(v, nullptr), "atmosphere", {v.altitude},
                    {v.temperature, v.pressure, v.density, v.speed_of_sound});
}

TEST(AtmosphereBlock, WithoutAModelIsAVacuum) {
  const FlightWorkspace f = sample_at(nullptr, 5000.0);
  const FlightVariables& v = f.v();
  EXPECT_EQ(f.scalar(v.pressure), 0.0);
  EXPECT_EQ(f.scalar(v.density), 0.0);
  EXPECT_TRUE(std::isnan(f.scalar(v.temperature)));
  EXPECT_TRUE(std::isnan(f.scalar(v.speed_of_sound)));
}

TEST(AtmosphereBlock, Us76SeaLevelValues) {
  const FlightWorkspace f = sample_at(std::make_shared<env::Us76Atmosphere>(), 0.0);
  const FlightVariables& v = f.v();
  // The standard's sea level: T0 = 288.15 K and p0 = 101325 Pa exactly (by definition).
  constexpr double k_defined_tol = 1e-9;
  EXPECT_NEAR(f.scalar(v.temperature), 288.15, k_defined_tol);
  EXPECT_NEAR(f.scalar(v.pressure), 101325.0, k_defined_tol * 101325.0);
  // Its tables print rho0 = 1.2250 kg/m^3 and a0 = 340.294 m/s: half a unit of the last
  // printed digit.
  EXPECT_NEAR(f.scalar(v.density), 1.2250, 0.5e-4);
  EXPECT_NEAR(f.scalar(v.speed_of_sound), 340.294, 0.5e-3);
}

TEST(AtmosphereBlock, TableValuesBetweenTwoRows) {
  // Rows at 0 and 1000 m; at 500 m the temperature is the mean and pressure and density the
  // geometric means (both interpolated linearly in their logarithms).
  auto table = std::make_shared<env::TableAtmosphere>(
      std::vector<double>{0.0, 1000.0}, std::vector<double>{288.0, 280.0},
      std::vector<double>{1.0e5, 9.0e4}, std::vector<double>{1.2, 1.1});
  const FlightWorkspace f = sample_at(table, 500.0);
  const FlightVariables& v = f.v();
  EXPECT_NEAR(f.scalar(v.temperature), 284.0, k_rounding_rel * 284.0);
  const double p = std::sqrt(1.0e5 * 9.0e4), rho = std::sqrt(1.2 * 1.1);
  // exp(log) round trips: a few roundings of ln p ~ 11.5, relative ~1e-15 each.
  constexpr double k_log_interp_rel = 1e-13;
  EXPECT_NEAR(f.scalar(v.pressure), p, k_log_interp_rel * p);
  EXPECT_NEAR(f.scalar(v.density), rho, k_log_interp_rel * rho);
  // The table's own speed of sound, sqrt(gamma R* T / M0): passed through.
  const double a = std::sqrt(k_gamma * k_r_star * 284.0 / k_m0_kg_kmol);
  EXPECT_NEAR(f.scalar(v.speed_of_sound), a, k_rounding_rel * a);
}

TEST(AtmosphereBlock, AModelsOwnSpeedOfSoundIsKept) {
  // Not the ideal-gas value of T and M (which would be ~853 m/s here).
  auto model =
      std::make_shared<FixedAtmosphere>(env::AtmosphereSample{1000.0, 0.02, 1.0e-7, 123.0, 16.0});
  const FlightWorkspace f = sample_at(model, 120e3);
  EXPECT_EQ(f.scalar(f.v().speed_of_sound), 123.0);
  EXPECT_EQ(f.scalar(f.v().temperature), 1000.0);
  EXPECT_EQ(f.scalar(f.v().pressure), 0.02);
  EXPECT_EQ(f.scalar(f.v().density), 1.0e-7);
}

TEST(AtmosphereBlock, WhereTheModelHasNoSpeedOfSoundItIsTheIdealGasValue) {
  auto model = std::make_shared<FixedAtmosphere>(
      env::AtmosphereSample{1000.0, 0.02, 1.0e-7, std::nan(""), 16.0});
  const FlightWorkspace f = sample_at(model, 120e3);
  // a = sqrt(gamma R* T / M) with the sample's own T = 1000 K and M = 16 kg/kmol.
  const double a = std::sqrt(k_gamma * k_r_star * 1000.0 / 16.0);
  EXPECT_NEAR(f.scalar(f.v().speed_of_sound), a, k_rounding_rel * a);
}

TEST(AtmosphereBlock, Us76Above86KmUsesTheLocalMolecularWeight) {
  // The standard defines no speed of sound at 100 km; the block's is that of the model's
  // kinetic temperature and mean molecular weight there (M < M0 above 86 km).
  auto us76 = std::make_shared<env::Us76Atmosphere>();
  const env::AtmosphereSample s = us76->at(100e3);
  ASSERT_TRUE(std::isnan(s.speed_of_sound_m_s));
  ASSERT_LT(s.molecular_weight_kg_kmol, k_m0_kg_kmol);
  const FlightWorkspace f = sample_at(us76, 100e3);
  const double a = std::sqrt(k_gamma * k_r_star * s.temperature_k / s.molecular_weight_kg_kmol);
  EXPECT_NEAR(f.scalar(f.v().speed_of_sound), a, k_rounding_rel * a);
}

}  // namespace
}  // namespace simspace::dynamics
