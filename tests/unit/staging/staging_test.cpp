#include "simspace/staging/staging.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::staging {
namespace {

/// Published answers are quoted to the kilogram: half a kilogram covers their rounding.
constexpr double k_published_kg = 0.5;

StagingProblem equal_two_stage_problem() {
  // Two-stage rocket, payload 100 kg to 6000 m/s in free space, exhaust speed 1500 m/s, each
  // stage carrying ten times its own inert mass in propellant (eps = 1/11). Physics Forums
  // thread 616513 "2-stage rocket - minimum mass necessary" (2012), also posted on Chegg.
  return {100.0, 6000.0, {{1500.0, 1.0 / 11.0}, {1500.0, 1.0 / 11.0}}};
}

TEST(MinLiftoffStaging, EqualTwoStageExampleToTheKilogram) {
  const StagingResult r = min_liftoff_mass_staging(equal_two_stage_problem());
  ASSERT_EQ(r.status, StagingStatus::optimal) << r.message;
  ASSERT_EQ(r.stages.size(), 2u);
  // Equal stages: R = exp(V / (2c)) = e^2, pi = (1/R - eps) / (1 - eps), m0 = 100 / pi^2.
  EXPECT_NEAR(r.stages[0].stage_mass_kg, 39827.0, k_published_kg);
  EXPECT_NEAR(r.stages[1].stage_mass_kg, 1946.0, 0.5);
  EXPECT_NEAR(r.liftoff_mass_kg, 41873.0, k_published_kg);
  EXPECT_NEAR(r.stages[0].mass_ratio, std::exp(2.0), 1e-9);
  EXPECT_NEAR(r.stages[0].delta_v_m_s, 3000.0, 1e-6);
  // Structure is 1/11 of each stage; propellant the rest; the totals add up.
  EXPECT_NEAR(r.stages[0].structure_kg, r.stages[0].stage_mass_kg / 11.0, 1e-6);
  EXPECT_NEAR(r.liftoff_mass_kg, 100.0 + r.stages[0].stage_mass_kg + r.stages[1].stage_mass_kg,
              1e-6);
  EXPECT_NEAR(r.growth_factor, r.liftoff_mass_kg / 100.0, 1e-9);
  // Optimality condition c_i (1 - eps_i R_i) = p.
  EXPECT_NEAR(1500.0 * (1.0 - r.stages[1].mass_ratio / 11.0), r.multiplier, 1e-6);
}

TEST(MinLiftoffStaging, CurtisRestrictedTwoStageProblem) {
  // Curtis, Orbital Mechanics for Engineering Students, problem 11.4 (holooly "Question
  // 11.4"): payload 10 000 kg, overall payload fraction pi_PL = 0.05, eps = 0.15,
  // Isp = 350 s, g0 = 9.81 m/s^2, restricted (identical) two-stage vehicle. Each stage then
  // has pi = sqrt(0.05) and the burnout speed is 2 c ln(1 / (pi + eps (1 - pi))) (7.407 km/s).
  // Asking the optimiser for that speed must give back the lift-off mass 10 000 / 0.05.
  const double c = 350.0 * 9.81;
  const double pi = std::sqrt(0.05);
  const double v_bo = 2.0 * c * std::log(1.0 / (pi + 0.15 * (1.0 - pi)));
  EXPECT_NEAR(v_bo, 7407.0, 0.5);  // the published burnout speed, rounded to 1 m/s
  const StagingResult r = min_liftoff_mass_staging({10000.0, v_bo, {{c, 0.15}, {c, 0.15}}});
  ASSERT_EQ(r.status, StagingStatus::optimal) << r.message;
  EXPECT_NEAR(r.liftoff_mass_kg, 200000.0, k_published_kg);
  EXPECT_NEAR(r.stages[0].payload_fraction, pi, 1e-12);
  // Empty (structure) and propellant masses of the whole vehicle.
  EXPECT_NEAR(r.structure_mass_kg, 0.15 * (200000.0 - 10000.0), k_published_kg);
  EXPECT_NEAR(r.propellant_mass_kg, 0.85 * (200000.0 - 10000.0), k_published_kg);
}

TEST(MinLiftoffStaging, UnequalThreeStageMultiplierInPublishedBracket) {
  // Exam problem in the style of Curtis §11.6 (answerhappy.com t=249687): 4000 kg to
  // 10 km/s, Isp 320/350/390 s, eps 0.12/0.15/0.18; Curtis' multiplier eta = 1/p (s/km) is
  // to be found by bisection on the stated bracket [0.4, 0.5].
  const double g = constants::k_g0_m_s2;
  const StagingProblem prob{4000.0, 10000.0, {{320 * g, 0.12}, {350 * g, 0.15}, {390 * g, 0.18}}};
  const StagingResult r = min_liftoff_mass_staging(prob);
  ASSERT_EQ(r.status, StagingStatus::optimal) << r.message;
  const double eta_s_km = 1000.0 / r.multiplier;
  EXPECT_GT(eta_s_km, 0.4);
  EXPECT_LT(eta_s_km, 0.5);
  double v = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double c = prob.stages[i].exhaust_speed_m_s;
    v += r.stages[i].delta_v_m_s;
    // Each stage satisfies the stationarity condition c_i (1 - eps_i R_i) = p.
    EXPECT_NEAR(c * (1.0 - prob.stages[i].structural_ratio * r.stages[i].mass_ratio), r.multiplier,
                1e-6 * c);
  }
  EXPECT_NEAR(v, 10000.0, 1e-6);
}

/// Lift-off mass [kg] after moving `shift_m_s` of ideal velocity from stage `from` to `to`.
double perturbed_liftoff(const StagingProblem& prob, const StagingResult& opt, std::size_t from,
                         std::size_t to, double shift_m_s) {
  std::vector<double> dv;
  for (const StageSizing& s : opt.stages) dv.push_back(s.delta_v_m_s);
  dv[from] -= shift_m_s;
  dv[to] += shift_m_s;
  const StagingResult r = size_for_velocity_split(prob.payload_kg, dv, prob.stages);
  EXPECT_EQ(r.status, StagingStatus::optimal);
  return r.liftoff_mass_kg;
}

TEST(MinLiftoffStaging, PerturbingTheSplitRaisesTheLiftoffMass) {
  const double g = constants::k_g0_m_s2;
  const StagingProblem prob{4000.0, 10000.0, {{320 * g, 0.12}, {350 * g, 0.15}, {390 * g, 0.18}}};
  const StagingResult opt = min_liftoff_mass_staging(prob);
  ASSERT_EQ(opt.status, StagingStatus::optimal);
  for (std::size_t from = 0; from < 3; ++from) {
    for (std::size_t to = 0; to < 3; ++to) {
      if (from == to) continue;
      for (double shift : {1.0, 10.0, 100.0}) {
        EXPECT_GT(perturbed_liftoff(prob, opt, from, to, shift), opt.liftoff_mass_kg)
            << "shift " << shift << " m/s from stage " << from + 1 << " to " << to + 1;
      }
    }
  }
  // Near the minimum the increase is quadratic: 10x the shift gives ~100x the increase.
  const double d1 = perturbed_liftoff(prob, opt, 0, 2, 10.0) - opt.liftoff_mass_kg;
  const double d10 = perturbed_liftoff(prob, opt, 0, 2, 100.0) - opt.liftoff_mass_kg;
  EXPECT_NEAR(d10 / d1, 100.0, 10.0);  // third-order terms: ~10 % at a 100 m/s shift
}

TEST(MinLiftoffStaging, InfeasibleVelocityIsAStatusNotNaN) {
  StagingProblem prob = equal_two_stage_problem();
  prob.ideal_velocity_m_s = 2.0 * 1500.0 * std::log(11.0) + 1.0;
  const StagingResult r = min_liftoff_mass_staging(prob);
  EXPECT_EQ(r.status, StagingStatus::infeasible_velocity);
  EXPECT_TRUE(r.stages.empty());
  EXPECT_EQ(r.liftoff_mass_kg, 0.0);
  EXPECT_NEAR(r.max_ideal_velocity_m_s, 2.0 * 1500.0 * std::log(11.0), 1e-9);
  EXPECT_FALSE(r.message.empty());
}

TEST(MinLiftoffStaging, UselessStageIsNamed) {
  // A weak stage (c = 300 m/s) below a strong one: the optimum would give it R < 1.
  const StagingProblem prob{100.0, 3000.0, {{300.0, 0.1}, {4000.0, 0.05}}};
  const StagingResult r = min_liftoff_mass_staging(prob);
  EXPECT_EQ(r.status, StagingStatus::stage_not_useful);
  EXPECT_NE(r.message.find("stage 1"), std::string::npos) << r.message;
}

TEST(MinLiftoffStaging, BadStagesThrowNamingTheStage) {
  StagingProblem prob = equal_two_stage_problem();
  prob.stages[1].structural_ratio = 1.0;
  try {
    min_liftoff_mass_staging(prob);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "stages[1].structural_ratio");
  }
  prob.stages[1].structural_ratio = 0.0;
  EXPECT_THROW(min_liftoff_mass_staging(prob), InputError);
  prob = equal_two_stage_problem();
  prob.stages[0].exhaust_speed_m_s = -1.0;
  EXPECT_THROW(min_liftoff_mass_staging(prob), InputError);
  prob = equal_two_stage_problem();
  prob.payload_kg = 0.0;
  EXPECT_THROW(min_liftoff_mass_staging(prob), InputError);
}

TEST(MinStructureStaging, EqualStructuralRatiosGiveTheMinimumLiftoffSolution) {
  // With one eps for all stages, sum ms_i = eps (m0_1 - payload): both objectives coincide.
  const double g = constants::k_g0_m_s2;
  const StagingProblem prob{1000.0, 9000.0, {{290 * g, 0.1}, {330 * g, 0.1}, {450 * g, 0.1}}};
  const StagingResult a = min_liftoff_mass_staging(prob);
  const StagingResult b = min_structure_mass_staging(prob);
  ASSERT_EQ(b.status, StagingStatus::optimal) << b.message;
  for (std::size_t i = 0; i < 3; ++i) {
    // Newton stops at a relative gradient of 1e-10: the split agrees to well under 1e-3 m/s.
    EXPECT_NEAR(a.stages[i].delta_v_m_s, b.stages[i].delta_v_m_s, 1e-3);
  }
}

TEST(MinStructureStaging, LighterStructureHeavierLiftoffAndStationary) {
  // Unequal structural ratios with an interior minimum of the structure mass (a brute-force
  // 25 m/s grid search puts it near a split of 1675 / 2525 / 4800 m/s).
  const double g = constants::k_g0_m_s2;
  const StagingProblem prob{1000.0, 9000.0, {{300 * g, 0.09}, {340 * g, 0.10}, {440 * g, 0.12}}};
  const StagingResult a = min_liftoff_mass_staging(prob);
  const StagingResult b = min_structure_mass_staging(prob);
  ASSERT_EQ(b.status, StagingStatus::optimal) << b.message;
  EXPECT_LT(b.structure_mass_kg, a.structure_mass_kg - 1.0);
  EXPECT_GT(b.liftoff_mass_kg, a.liftoff_mass_kg);
  double v = 0.0;
  for (const StageSizing& s : b.stages) v += s.delta_v_m_s;
  EXPECT_NEAR(v, 9000.0, 1e-6);
  // The minimum is a minimum: any shift of the split adds structure.
  for (std::size_t from = 0; from < 3; ++from) {
    for (std::size_t to = 0; to < 3; ++to) {
      if (from == to) continue;
      std::vector<double> dv;
      for (const StageSizing& s : b.stages) dv.push_back(s.delta_v_m_s);
      dv[from] -= 20.0;
      dv[to] += 20.0;
      const StagingResult p = size_for_velocity_split(prob.payload_kg, dv, prob.stages);
      EXPECT_GT(p.structure_mass_kg, b.structure_mass_kg);
    }
  }
  EXPECT_GT(b.multiplier, 0.0);                        // more velocity costs structure
  EXPECT_NEAR(b.stages[0].delta_v_m_s, 1675.0, 25.0);  // the grid's resolution
  EXPECT_NEAR(b.stages[1].delta_v_m_s, 2525.0, 25.0);
}

TEST(MinStructureStaging, MinimumOnTheBoundaryIsReported) {
  // Here the structure is least with stage 1 removed (grid search: dv1 = 0): not an interior
  // stationary point, so the status says so instead of returning a false optimum.
  const double g = constants::k_g0_m_s2;
  const StagingProblem prob{1000.0, 9000.0, {{300 * g, 0.12}, {330 * g, 0.08}, {380 * g, 0.1}}};
  const StagingResult b = min_structure_mass_staging(prob);
  EXPECT_EQ(b.status, StagingStatus::not_converged);
  EXPECT_FALSE(b.message.empty());
}

}  // namespace
}  // namespace simspace::staging
