#include "simspace/hste/hste_sizing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "simspace/core/constants.hpp"
#include "simspace/env/atmosphere.hpp"
#include "two_stage_sizing_problem.hpp"

namespace simspace::hste {
namespace {

TEST(HsteSizing, DiscreteDescentFindsTheLightestVehicleThatReachesOrbit) {
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  SizingProblem p = testing::two_stage_sizing_problem();
  const SizingResult s = size_by_discrete_descent(p, &air);
  ASSERT_TRUE(s.converged) << s.message;
  EXPECT_TRUE(s.best.feasible);
  EXPECT_LE(s.best.propellant_fraction, 1.0);
  // The search stops with a step below min_step: a vehicle sized for V_id - 2 * min_step is
  // infeasible (it is in the history, or the search would have gone there).
  bool lower_infeasible = false;
  for (const SizingIteration& it : s.history) {
    if (it.ideal_velocity_m_s < s.best.ideal_velocity_m_s &&
        it.ideal_velocity_m_s >= s.best.ideal_velocity_m_s - 2.0 * p.min_step_m_s) {
      lower_infeasible = lower_infeasible || !it.feasible;
    }
  }
  EXPECT_TRUE(lower_infeasible);
  // At the lightest vehicle nearly all the last stage's propellant is used.
  EXPECT_GT(s.best.propellant_fraction, 0.98);
  EXPECT_TRUE(s.trajectory.converged);
  EXPECT_NEAR(s.trajectory.flight.final.altitude_m, 200.0e3, 1.0);
  // Observed: 11 vehicles, V_id 9364 m/s, 48.5 t at lift-off, P_n = 0.99998. A vehicle sized
  // for the first guess (9500 m/s) is heavier: the descent went downhill.
  EXPECT_LT(s.best.liftoff_mass_kg, s.history.front().liftoff_mass_kg);
}

}  // namespace
}  // namespace simspace::hste
