// The burns a multi-stage explicit guidance predicts (sim/burn_plan.hpp), read from the guided
// Delta II mission that looks across the staging (examples/delta2/mission_guided_across.yaml),
// against values computed by hand from its vehicle.yaml: the RS-27A's 1054.2 kN at 302 s, the
// core's 5680 kg dry mass dropped at separation, the 8 s coast, the AJ10's 43.657 kN at
// 319.2 s on 6004 kg.

#include <gtest/gtest.h>

#include <cstddef>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/burn_plan.hpp"
#include "simspace/sim/phase_runner.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

constexpr double k_g0 = constants::k_g0_m_s2;
constexpr double k_rs27a_thrust_N = 1054.2e3;
constexpr double k_rs27a_flow_kg_s = k_rs27a_thrust_N / (302.0 * k_g0);
constexpr double k_aj10_thrust_N = 43.657e3;
constexpr double k_aj10_flow_kg_s = k_aj10_thrust_N / (319.2 * k_g0);
constexpr double k_core_dry_kg = 5680.0;
constexpr double k_stage2_propellant_kg = 6004.0;
/// The sums are exact up to round-off of a few operations on numbers of 1e3-1e6.
constexpr double k_tol = 1e-9;

/// Indices of mission_guided_across.yaml's phases.
constexpr std::size_t k_core_guided = 9;
constexpr std::size_t k_stage2_burn1 = 11;
constexpr std::size_t k_ground_lit_boost = 2;
constexpr int k_core_tank = 9;

/// The mission with the transitions of phases 0..p applied and the core holding `core_kg`.
struct Guided {
  Guided(std::size_t p, double core_kg)
      : model(io::load_mission(testing::source_dir() / "examples/delta2/mission_guided_across.yaml",
                               std::vector<std::string>{"simulation.dof=3"})),
        ds(*model.mission().vehicle),
        x(sim::initial_state(model)) {
    for (std::size_t q = 0; q <= p; ++q) {
      sim::apply_transitions(*model.mission().vehicle, model.mission().phases[q], 0.0, ds);
    }
    x[model.layout().propellant + k_core_tank] = core_kg;
  }
  sim::FlightModel model;
  sim::DiscreteState ds;
  VecX x;
};

TEST(BurnPlan, TheCoresBurnThenTheCoastTheDropAndTheSecondStage) {
  constexpr double k_core_left_kg = 20000.0;
  const Guided g(k_core_guided, k_core_left_kg);
  std::string why;
  const auto burn =
      sim::plan_burns({g.model, k_core_guided, k_stage2_burn1, g.ds, g.x, 0.0}, why);
  ASSERT_TRUE(burn) << why;
  EXPECT_NEAR(burn->thrust_N, k_rs27a_thrust_N, k_tol * k_rs27a_thrust_N);
  EXPECT_NEAR(burn->mass_flow_kg_s, k_rs27a_flow_kg_s, k_tol * k_rs27a_flow_kg_s);
  const double core_burn_s = k_core_left_kg / k_rs27a_flow_kg_s;
  EXPECT_NEAR(burn->max_burn_s, core_burn_s, k_tol * core_burn_s);
  ASSERT_EQ(burn->later.size(), 1u);
  const guidance::LaterBurn& s2 = burn->later[0];
  EXPECT_DOUBLE_EQ(s2.coast_s, 8.0);
  EXPECT_NEAR(s2.dropped_kg, k_core_dry_kg, k_tol * k_core_dry_kg);
  EXPECT_NEAR(s2.thrust_N, k_aj10_thrust_N, k_tol * k_aj10_thrust_N);
  EXPECT_NEAR(s2.mass_flow_kg_s, k_aj10_flow_kg_s, k_tol * k_aj10_flow_kg_s);
  const double stage2_burn_s = k_stage2_propellant_kg / k_aj10_flow_kg_s;
  EXPECT_NEAR(s2.max_burn_s, stage2_burn_s, k_tol * stage2_burn_s);
  EXPECT_NEAR(burn->fixed_s(), core_burn_s + 8.0, k_tol * core_burn_s);
  EXPECT_NEAR(burn->longest_s(), core_burn_s + 8.0 + stage2_burn_s, k_tol * core_burn_s);
  // The free burn starts with the vehicle less the core's propellant and dry mass.
  const double mass_now_kg = 30000.0;
  EXPECT_NEAR(burn->free_burn_mass_kg(mass_now_kg),
              mass_now_kg - k_core_left_kg - k_core_dry_kg, k_tol * mass_now_kg);
}

TEST(BurnPlan, WithoutALookAcrossOnlyTheBurningEngines) {
  const Guided g(k_core_guided, 1000.0);
  std::string why;
  const auto burn = sim::plan_burns({g.model, k_core_guided, k_core_guided, g.ds, g.x, 0.0}, why);
  ASSERT_TRUE(burn) << why;
  EXPECT_TRUE(burn->later.empty());
  EXPECT_NEAR(burn->max_burn_s, 1000.0 / k_rs27a_flow_kg_s, k_tol * 1000.0);
  EXPECT_EQ(burn->fixed_s(), 0.0);
}

TEST(BurnPlan, ASolidMotorBurningCannotBePredicted) {
  const Guided g(k_ground_lit_boost, 90000.0);
  std::string why;
  EXPECT_FALSE(sim::plan_burns({g.model, k_ground_lit_boost, k_stage2_burn1, g.ds, g.x, 0.0}, why));
  EXPECT_NE(why.find("is solid"), std::string::npos) << why;
}

}  // namespace
}  // namespace simspace
