/// FlightSystem's memo of the last evaluation against changes of the discrete state, and its
/// evaluation of a few outputs by the blocks they need.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "free_space_mission.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {
namespace {

/// One motor (60 kN, 300 s) burning in free space for 10 s, 6-DOF.
std::shared_ptr<MissionConfig> burn_mission() {
  auto m = testing::free_space_mission(
      testing::make_vehicle(1000.0, 3000.0, 60e3, 300.0, Vec3(500, 4000, 4000)), Dof::six);
  m->phases.push_back(testing::phase("burn", "rk4", 0.1, testing::at_phase_time(10.0)));
  return m;
}

TEST(FlightSystem, AChangeOfTheDiscreteStateAtTheSameInstantIsSeen) {
  // A motor shut down at an event leaves (t, x) unchanged: the memo must not hand back the
  // thrust of before.
  const auto m = burn_mission();
  const FlightModel model(m);
  DiscreteState ds(*m->vehicle);
  ds.ignite(0, 0.0);
  const PhaseComputation burn(model, m->phases[0], ds);
  FlightSystem system(model);
  system.set_phase(&burn, 0.0);
  const VecX x = initial_state(model);
  const VarId thrust = model.vars().thrust;
  system.evaluate(1.0, x);
  EXPECT_EQ(system.workspace().scalar(thrust), 60e3);
  const std::uint64_t before = ds.version();
  ds.shut_down(0);
  EXPECT_GT(ds.version(), before);
  system.evaluate(1.0, x);
  EXPECT_EQ(system.workspace().scalar(thrust), 0.0);
  ds.ignite(0, 0.5);  // a relight
  system.evaluate(1.0, x);
  EXPECT_EQ(system.workspace().scalar(thrust), 60e3);
}

TEST(FlightSystem, OutputsComputedAloneEqualAWholeEvaluationBitForBit) {
  const auto m = burn_mission();
  const FlightModel model(m);
  DiscreteState ds(*m->vehicle);
  ds.ignite(0, 0.0);
  const PhaseComputation burn(model, m->phases[0], ds);
  FlightSystem whole(model), part(model);
  whole.set_phase(&burn, 0.0);
  part.set_phase(&burn, 0.0);
  const VarId thrust = model.vars().thrust, mass = model.vars().mass;
  const std::vector<VarId> outputs{thrust, mass};
  const VecX a = initial_state(model);
  VecX b = a;
  b[b.size() - 1] -= 100.0;  // another state: less mass
  for (const double t : {0.5, 3.25}) {
    whole.evaluate(t, b);
    part.evaluate_outputs(t, b, outputs);
    EXPECT_EQ(part.workspace().scalar(thrust), whole.workspace().scalar(thrust));
    EXPECT_EQ(part.workspace().scalar(mass), whole.workspace().scalar(mass));
  }
  // The memo is forgotten: a whole evaluation at an earlier point runs again.
  whole.evaluate(1.0, a);
  part.evaluate(1.0, a);
  part.evaluate_outputs(2.0, b, outputs);
  part.evaluate(1.0, a);
  EXPECT_TRUE(part.workspace().values().size() == whole.workspace().values().size());
  for (std::size_t i = 0; i < whole.workspace().values().size(); ++i) {
    const double w = whole.workspace().values()[i], p = part.workspace().values()[i];
    if (std::isnan(w)) continue;
    EXPECT_EQ(p, w) << "slot " << i;
  }
}

TEST(FlightSystem, OutputsOfAPhaseMadeWhereTheLastOneWasAreItsOwn) {
  // The next phase's computation may live at the address of the one destroyed before it: the
  // blocks of the outputs must be the new phase's.
  const auto m = burn_mission();
  const FlightModel model(m);
  DiscreteState ds(*m->vehicle);
  ds.ignite(0, 0.0);
  std::optional<PhaseComputation> phase;
  phase.emplace(model, m->phases[0], ds);
  FlightSystem system(model);
  system.set_phase(&*phase, 0.0);
  const VarId thrust = model.vars().thrust;
  const std::vector<VarId> outputs{thrust};
  const VecX x = initial_state(model);
  system.evaluate_outputs(1.0, x, outputs);
  EXPECT_EQ(system.workspace().scalar(thrust), 60e3);
  phase.reset();
  DiscreteState off(*m->vehicle);  // nothing burning
  phase.emplace(model, m->phases[0], off);
  system.set_phase(&*phase, 0.0);
  system.evaluate_outputs(1.0, x, outputs);
  EXPECT_EQ(system.workspace().scalar(thrust), 0.0);
}

}  // namespace
}  // namespace simspace::sim
