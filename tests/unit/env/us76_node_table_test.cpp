/// The precomputed US76 node states (us76_node_states.inc) are the integration's: a change to
/// the number-density equations or the grid that is not followed by regenerating the file
/// (tools/us76_node_table.cpp) fails here.

#include <gtest/gtest.h>

#include <cmath>

#include "simspace/env/us76_atmosphere.hpp"

namespace simspace::env {
namespace {

/// The file holds the integration's doubles exactly (hexadecimal floating point). Another libm
/// may round exp and log differently in the last place; over the ~700 Runge-Kutta intervals
/// such differences stay below 1e-12 relative in ln n.
constexpr double k_rel_tol = 1e-12;

TEST(Us76NodeTable, EqualsTheIntegrationOfTheDefaultGrid) {
  const auto table = Us76Atmosphere::precomputed_node_states();
  const auto integrated = Us76Atmosphere::integrate_node_states(1.0);
  ASSERT_EQ(table.size(), integrated.size());
  for (std::size_t k = 0; k < table.size(); ++k) {
    for (std::size_t i = 0; i < table[k].size(); ++i) {
      const double scale = std::max(1.0, std::abs(integrated[k][i]));
      ASSERT_NEAR(table[k][i], integrated[k][i], k_rel_tol * scale) << "node " << k << ", " << i;
    }
  }
}

TEST(Us76NodeTable, TheModelFromTheTableEqualsTheIntegratedModel) {
  const Us76Atmosphere from_table;
  Us76Atmosphere::Options options;
  options.integrate_upper_grid = true;
  const Us76Atmosphere integrated(options);
  for (double z_m = 86e3; z_m <= 1000e3; z_m += 7.3e3) {
    const AtmosphereSample a = from_table.at(z_m);
    const AtmosphereSample b = integrated.at(z_m);
    EXPECT_NEAR(a.density_kg_m3, b.density_kg_m3, k_rel_tol * 10 * b.density_kg_m3) << z_m;
    EXPECT_NEAR(a.pressure_pa, b.pressure_pa, k_rel_tol * 10 * b.pressure_pa) << z_m;
  }
}

}  // namespace
}  // namespace simspace::env
