#include "simspace/env/us76_atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "simspace/core/error.hpp"

namespace simspace::env {
namespace {

// The standard's table 4 base pressures (P_b, Pa) are printed with 6-7 significant digits;
// the layer recursion reproduces them to that precision.
constexpr double k_base_pressure_rel = 2e-6;
// Halving every node spacing (and the Runge-Kutta step with it) moves T, p, rho above 86 km
// by < 1e-6 relative (observed 6.7e-7, at the end of the elliptical segment): the grid error
// is two orders below the 1e-4 target.
constexpr double k_grid_convergence_rel = 2e-6;

TEST(Us76Atmosphere, LayerBasePressuresMatchTable4) {
  const Us76Atmosphere atm;
  // Geopotential bases [m'] and the standard's base pressures [Pa].
  const double bases_m[] = {11000, 20000, 32000, 47000, 51000, 71000};
  const double p_pa[] = {22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420};
  for (int i = 0; i < 6; ++i) {
    const double z = 6356766.0 * bases_m[i] / (6356766.0 - bases_m[i]);
    EXPECT_NEAR(atm.at(z).pressure_pa / p_pa[i], 1.0, k_base_pressure_rel) << bases_m[i];
  }
}

TEST(Us76Atmosphere, GeopotentialAltitudeOf86KmIs84852m) {
  // Table 4: H = 84.8520 km' at Z7 = 86 km (printed to 0.1 m').
  EXPECT_NEAR(Us76Atmosphere::geopotential_altitude_m(86000.0), 84852.0, 0.05);
  EXPECT_NEAR(Us76Atmosphere::gravity_m_s2(0.0), 9.80665, 1e-15);
}

TEST(Us76Atmosphere, NumberDensitiesStartAtTheirZ7Values) {
  const Us76Atmosphere atm;
  const Us76NumberDensities n = atm.number_densities(86000.0);
  const double expected[] = {1.129794e20, 8.6e16, 3.030898e19, 1.351400e18, 7.5817e14, 0.0};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(n[i] / expected[i], 1.0, 1e-14) << i;
  }
  EXPECT_EQ(n[5], 0.0);  // no hydrogen below 150 km
  EXPECT_GT(atm.number_densities(150000.0)[5], 0.0);
  EXPECT_THROW((void)atm.number_densities(85000.0), OutOfRange);
}

TEST(Us76Atmosphere, HydrogenMeetsItsReferenceDensityAt500Km) {
  const Us76Atmosphere atm;
  EXPECT_NEAR(atm.number_densities(500000.0)[5] / 8.0e10, 1.0, 1e-12);
}

TEST(Us76Atmosphere, SpeedOfSoundOnlyUpTo86Km) {
  const Us76Atmosphere atm;
  EXPECT_NEAR(atm.at(0.0).speed_of_sound_m_s, 340.294, 5e-4);  // table I, 340.294 m/s
  EXPECT_FALSE(std::isnan(atm.at(85999.0).speed_of_sound_m_s));
  EXPECT_TRUE(std::isnan(atm.at(86000.0).speed_of_sound_m_s));
  EXPECT_TRUE(std::isnan(atm.at(400000.0).speed_of_sound_m_s));
}

TEST(Us76Atmosphere, RangeIsMinus5To1000Km) {
  const Us76Atmosphere atm;
  EXPECT_NO_THROW((void)atm.at(-5000.0));
  EXPECT_NO_THROW((void)atm.at(1.0e6));
  EXPECT_THROW((void)atm.at(-5000.1), OutOfRange);
  EXPECT_THROW((void)atm.at(1.0e6 + 1.0), OutOfRange);
}

TEST(Us76Atmosphere, VacuumOptionAboveTop) {
  const Us76Atmosphere atm(Us76Atmosphere::Options{.vacuum_above_top = true});
  const AtmosphereSample s = atm.at(2.0e6);
  EXPECT_EQ(s.density_kg_m3, 0.0);
  EXPECT_EQ(s.pressure_pa, 0.0);
  EXPECT_TRUE(std::isnan(s.speed_of_sound_m_s));
  EXPECT_GT(atm.at(1.0e6).density_kg_m3, 0.0);      // the top itself is still the standard
  EXPECT_THROW((void)atm.at(-6000.0), OutOfRange);  // the option only concerns the top
}

TEST(Us76Atmosphere, GridIsConverged) {
  const Us76Atmosphere coarse;
  const Us76Atmosphere fine(Us76Atmosphere::Options{.grid_scale = 0.5});
  for (double z = 86000.0; z <= 1.0e6; z += 731.0) {  // off-node altitudes
    const AtmosphereSample a = coarse.at(z);
    const AtmosphereSample b = fine.at(z);
    ASSERT_NEAR(a.pressure_pa / b.pressure_pa, 1.0, k_grid_convergence_rel) << z;
    ASSERT_NEAR(a.density_kg_m3 / b.density_kg_m3, 1.0, k_grid_convergence_rel) << z;
  }
}

TEST(Us76Atmosphere, RejectsBadGridScale) {
  EXPECT_THROW(Us76Atmosphere(Us76Atmosphere::Options{.grid_scale = 0.0}), InputError);
  EXPECT_THROW(Us76Atmosphere(Us76Atmosphere::Options{.grid_scale = 10.0}), InputError);
}

TEST(Us76Atmosphere, MeanMolecularWeightFallsFromM0ToLightGases) {
  const Us76Atmosphere atm;
  EXPECT_NEAR(atm.at(50000.0).molecular_weight_kg_kmol, 28.9644, 1e-12);
  // COESA.jl tests quoting the standard: 28.40 at 100 km, 21.30 at 200 km, 3.94 at 1000 km.
  EXPECT_NEAR(atm.at(100000.0).molecular_weight_kg_kmol, 28.40, 0.005);
  EXPECT_NEAR(atm.at(200000.0).molecular_weight_kg_kmol, 21.30, 0.005);
  EXPECT_NEAR(atm.at(1.0e6).molecular_weight_kg_kmol, 3.94, 0.005);
}

TEST(Us76Atmosphere, UpperGridIsBuiltOnTheFirstEvaluationAboveItsBase) {
  // A flight that stays below 86 km never integrates the upper species; the first look above
  // builds them, with the same values as a model that built them first.
  const Us76Atmosphere lazy;
  (void)lazy.at(10e3);
  (void)lazy.at(Us76Atmosphere::k_z7_m - 1.0);
  EXPECT_FALSE(lazy.upper_grid_built());
  const Us76Atmosphere eager;
  (void)eager.number_densities(500e3);
  EXPECT_TRUE(eager.upper_grid_built());
  for (double z : {86e3, 120e3, 333e3, 1.0e6}) {
    EXPECT_EQ(lazy.at(z).density_kg_m3, eager.at(z).density_kg_m3) << z;
  }
  EXPECT_TRUE(lazy.upper_grid_built());
}

TEST(Us76Atmosphere, ConcurrentFirstEvaluationsAboveTheBaseAgree) {
  // Two threads ask a fresh model for the upper air at once: one builds the grid, the other
  // waits for it (std::call_once); both read the values a sequential model gives.
  const Us76Atmosphere shared;
  const double reference = Us76Atmosphere().at(300e3).density_kg_m3;
  double a = 0.0, b = 0.0;
  std::thread first([&] { a = shared.at(300e3).density_kg_m3; });
  std::thread second([&] { b = shared.at(300e3).density_kg_m3; });
  first.join();
  second.join();
  EXPECT_EQ(a, reference);
  EXPECT_EQ(b, reference);
}

}  // namespace
}  // namespace simspace::env
