/// A liquid engine that draws from another stage's tank (cross-feed, LiquidMotorConfig::tank) stops
/// when that stage is jettisoned: the tank and its propellant have left the vehicle (the mass model
/// no longer counts them), so no thrust and no flow may come from it.

#include <gtest/gtest.h>

#include <memory>

#include "block_fixture.hpp"
#include "cross_fed_vehicle.hpp"
#include "simspace/dynamics/mass_properties_block.hpp"
#include "simspace/dynamics/propulsion_block.hpp"

namespace simspace::dynamics {
namespace {

TEST(PropulsionBlock, AnEngineDoesNotBurnTheTankOfAJettisonedStage) {
  const vehicle::Vehicle vehicle = simspace::testing::cross_fed_vehicle();

  flow::DiscreteState ds(vehicle);
  ds.ignite(vehicle.motor_index("core_engine"), 0.0);
  ds.jettison_stage(vehicle.stage_index("booster"));  // the core engine's tank leaves with it

  testing::FlightWorkspace f(2);
  const FlightVariables& v = f.v();
  f.ws().set_discrete(ds);
  f.set(v.propellant, {0.0, 1500.0});  // 1500 kg left in the booster's tank at separation
  f.set(v.pressure, 0.0);
  auto model = std::make_shared<const vehicle::AttachedMassModel>(vehicle, ds.attached());
  f.evaluate(MassPropertiesBlock(v, model, 2));
  f.set(v.cg_body, f.vec3(v.cg_body));
  f.evaluate(PropulsionBlock(v, vehicle), 10.0);

  // The mass model has left the booster's 1500 kg out: only the core's dry mass.
  EXPECT_EQ(f.scalar(v.mass), 1000.0);
  // So nothing may flow from the booster's tank, and no thrust come from it.
  EXPECT_EQ(f.values(v.propellant_rate)[1], 0.0) << "flow from a tank no longer on the vehicle";
  EXPECT_EQ(f.scalar(v.thrust), 0.0) << "thrust from propellant no longer on the vehicle";
}

}  // namespace
}  // namespace simspace::dynamics
