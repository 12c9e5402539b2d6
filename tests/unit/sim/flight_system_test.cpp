/// FlightSystem's memo of the last evaluation against changes of the discrete state.

#include <gtest/gtest.h>

#include "free_space_mission.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {
namespace {

TEST(FlightSystem, AChangeOfTheDiscreteStateAtTheSameInstantIsSeen) {
  // A motor shut down at an event leaves (t, x) unchanged: the memo must not hand back the
  // thrust of before.
  auto m = testing::free_space_mission(
      testing::make_vehicle(1000.0, 3000.0, 60e3, 300.0, Vec3(500, 4000, 4000)), Dof::six);
  m->phases.push_back(testing::phase("burn", "rk4", 0.1, testing::at_phase_time(10.0)));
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

}  // namespace
}  // namespace simspace::sim
