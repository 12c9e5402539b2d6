/// A phase's transitions (sim::apply_transitions, paper §2.6) with a cross-fed engine: when the
/// stage whose tank feeds it is jettisoned the engine stops, and it cannot be ignited again.

#include <gtest/gtest.h>

#include <cmath>

#include "cross_fed_vehicle.hpp"
#include "simspace/core/error.hpp"
#include "simspace/sim/phase_events.hpp"
#include "simspace/sim/phase_runner.hpp"

namespace simspace::sim {
namespace {

using testing::cross_fed_vehicle;

TEST(Transitions, JettisoningTheTankOfACrossFedEngineStopsIt) {
  const vehicle::Vehicle veh = cross_fed_vehicle();
  const std::size_t engine = veh.motor_index("core_engine");
  DiscreteState ds(veh);
  PhaseConfig burn;
  burn.name = "burn";
  burn.ignite = {"core_engine"};
  apply_transitions(veh, burn, 0.0, ds);
  EXPECT_TRUE(ds.burning(veh, engine));
  PhaseConfig separation;
  separation.name = "separation";
  separation.jettison = {"booster"};
  apply_transitions(veh, separation, 10.0, ds);
  EXPECT_TRUE(ds.cut_off(engine));
  EXPECT_FALSE(ds.burning(veh, engine));
}

TEST(Transitions, AnEngineFedFromAJettisonedTankCannotBeIgnited) {
  const vehicle::Vehicle veh = cross_fed_vehicle();
  DiscreteState ds(veh);
  PhaseConfig phase;
  phase.name = "relight";
  phase.jettison = {"booster"};
  phase.ignite = {"core_engine"};
  try {
    apply_transitions(veh, phase, 0.0, ds);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "phases.relight.ignite");
    EXPECT_NE(std::string(e.what()).find("tank of stage 'booster'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simspace::sim
