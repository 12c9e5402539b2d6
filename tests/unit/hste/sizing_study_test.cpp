/// The sizing-study driver on studies built in C++ (no files): the thrusts as given become the
/// sizing's thrust-to-weight ratios on the analytic vehicle, the default target speed is the
/// circular one, and a study runs the same solvers a hand-built problem does.

#include "simspace/hste/sizing_study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"
#include "two_stage_sizing_problem.hpp"

namespace simspace::hste {
namespace {

constexpr double k_g0 = constants::k_g0_m_s2;

/// The two-stage vehicle of two_stage_sizing_problem.hpp as a study in the exponential
/// atmosphere of the sizing tests: exhaust speeds g0 Isp_vac, stage 1 by its thrust-to-weight,
/// stage 2 by `second` (sea-level Isp left to its default).
SizingStudy two_stage_study(const StudyThrust& second) {
  const SizingProblem p = testing::two_stage_sizing_problem();
  SizingStudy s;
  s.staging.payload_kg = p.payload_kg;
  s.staging.ideal_velocity_m_s = p.initial_ideal_velocity_m_s;
  StudyTrajectory t;
  for (const SizingStage& st : p.stages) {
    s.staging.stages.push_back({k_g0 * st.isp_vac_s, st.structural_ratio});
    t.stages.push_back({st.isp_sl_s, {}, st.reference_area_m2, st.drag_coefficient});
  }
  t.stages[0].thrust = {StudyThrust::Kind::thrust_to_weight, p.stages[0].thrust_to_weight};
  t.stages[1].thrust = second;
  t.stages[1].isp_sl_s.reset();
  t.atmosphere = std::make_shared<env::ExponentialAtmosphere>(1.225, 7200.0);
  t.profile = p.profile;
  t.altitude_m = p.target.altitude_m;
  t.initial_step_m_s = p.initial_step_m_s;
  t.min_step_m_s = p.min_step_m_s;
  s.trajectory = t;
  return s;
}

TEST(SizingStudy, ThrustsBecomeThrustToWeightOnTheAnalyticVehicle) {
  const SizingStudy by_ratio = two_stage_study({StudyThrust::Kind::thrust_to_weight, 0.9});
  const staging::StagingResult analytic = staging::min_liftoff_mass_staging(by_ratio.staging);
  ASSERT_EQ(analytic.status, staging::StagingStatus::optimal) << analytic.message;
  const double m0_2 = analytic.stages[1].initial_mass_kg;
  const double isp_vac_s = 340.0;
  // 0.9 g0 m0 of vacuum thrust, and the mass flow giving it at the vacuum Isp.
  const double thrust_n = 0.9 * k_g0 * m0_2;
  const SizingStudy by_thrust = two_stage_study({StudyThrust::Kind::thrust, thrust_n});
  const SizingStudy by_flow =
      two_stage_study({StudyThrust::Kind::mass_flow, thrust_n / (k_g0 * isp_vac_s)});
  constexpr double k_rel_tol = 1e-14;  // a few roundings of products and quotients
  for (const SizingStudy* s : {&by_ratio, &by_thrust, &by_flow}) {
    const SizingProblem p = sizing_problem(*s, analytic);
    ASSERT_EQ(p.stages.size(), 2u);
    EXPECT_NEAR(p.stages[1].thrust_to_weight, 0.9, 0.9 * k_rel_tol);
    EXPECT_EQ(p.stages[0].thrust_to_weight, 1.7);
    EXPECT_NEAR(p.stages[1].isp_vac_s, isp_vac_s, isp_vac_s * k_rel_tol);
    EXPECT_EQ(p.stages[1].isp_sl_s, p.stages[1].isp_vac_s);  // default: the vacuum Isp
    EXPECT_EQ(p.stages[0].isp_sl_s, 270.0);
    // No speed given: circular at 200 km over the 6371 km sphere, sqrt(g0 R0^2 / r).
    const double r = 6371.0e3 + 200.0e3;
    EXPECT_NEAR(p.target.speed_m_s, std::sqrt(k_g0 * 6371.0e3 * 6371.0e3 / r), 1e-9);
    EXPECT_EQ(p.initial_ideal_velocity_m_s, 9500.0);
  }
}

TEST(SizingStudy, RunsTheSolversOfTheLevel) {
  SizingStudy s = two_stage_study({StudyThrust::Kind::thrust_to_weight, 0.9});
  const SizingStudyResult one = run_sizing_study(s);
  ASSERT_TRUE(one.discrete.has_value());
  EXPECT_FALSE(one.losses.has_value());
  // The study is two_stage_sizing_problem() up to the rounding of Isp -> c -> Isp.
  const SizingResult direct =
      size_by_discrete_descent(testing::two_stage_sizing_problem(), s.trajectory->atmosphere.get());
  ASSERT_TRUE(direct.converged) << direct.message;
  ASSERT_TRUE(one.discrete->converged) << one.discrete->message;
  EXPECT_EQ(one.discrete->history.size(), direct.history.size());
  constexpr double k_mass_tol_kg = 1e-6;
  EXPECT_NEAR(one.discrete->best.liftoff_mass_kg, direct.best.liftoff_mass_kg, k_mass_tol_kg);

  s.level = 2;
  const SizingStudyResult two = run_sizing_study(s);
  ASSERT_TRUE(two.losses.has_value());
  EXPECT_FALSE(two.discrete.has_value());
  EXPECT_TRUE(two.losses->converged) << two.losses->message;

  // Without a trajectory only the analytic staging runs.
  s.level = 1;
  s.trajectory.reset();
  const SizingStudyResult analytic = run_sizing_study(s);
  EXPECT_FALSE(analytic.discrete.has_value());
  EXPECT_EQ(analytic.analytic.liftoff_mass_kg,
            staging::min_liftoff_mass_staging(s.staging).liftoff_mass_kg);
}

TEST(SizingStudy, InconsistentStudiesThrowNamingTheKey) {
  const auto key_of = [](const SizingStudy& s) {
    try {
      (void)run_sizing_study(s);
    } catch (const InputError& e) {
      return e.where().key;
    }
    return std::string("(no error)");
  };
  SizingStudy s = two_stage_study({StudyThrust::Kind::thrust_to_weight, 0.9});
  s.level = 3;
  EXPECT_EQ(key_of(s), "level");
  s.level = 1;
  s.objective = StudyObjective::min_structure_mass;  // the trajectory sizing minimises W_1i
  EXPECT_EQ(key_of(s), "objective");
  s.objective = StudyObjective::min_liftoff_mass;
  s.trajectory->stages.pop_back();
  EXPECT_EQ(key_of(s), "trajectory.stages");
  s.trajectory.reset();
  s.level = 2;  // staging with losses needs a trajectory
  EXPECT_EQ(key_of(s), "trajectory");
}

}  // namespace
}  // namespace simspace::hste
