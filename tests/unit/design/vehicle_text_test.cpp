// The vehicle a design writes: it loads as a normal vehicle file, and its masses, thrusts and
// impulses are those the requirements and the chosen masses give (docs/design.md, "The
// written vehicle").

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "simspace/core/constants.hpp"
#include "simspace/design/vehicle_text.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/vehicle_loader.hpp"

namespace simspace::design {
namespace {

constexpr double k_g0 = constants::k_g0_m_s2;
constexpr double k_mass_tol_kg = 1e-3;    // masses are written to 6 significant digits
constexpr double k_relative_tol = 2e-5;   // thrusts, impulses (6 digits, trapezoid exact)

DesignRequirements two_stage() {
  DesignRequirements r;
  r.file = "req.yaml";
  StageRequirement s1;
  s1.name = "booster";
  s1.solid = true;
  s1.isp_vacuum_s = 260.0;
  s1.isp_sea_level_s = 235.0;
  s1.thrust_to_weight = 2.5;
  s1.structural_ratio = 0.15;
  s1.diameter_m = 1.2;
  s1.thrust_shape = {1.0, 1.1, 0.9, 0.0};
  StageRequirement s2;
  s2.name = "upper";
  s2.solid = false;
  s2.isp_vacuum_s = 320.0;
  s2.isp_sea_level_s = 320.0;
  s2.thrust_to_weight = 0.9;
  s2.structural_ratio = 0.12;
  s2.diameter_m = 1.0;
  s2.propellant_density_kg_m3 = 1100.0;
  r.stages = {s1, s2};
  r.items = {ItemRequirement{"fairing", 80.0, 2.0, 1}};
  return r;
}

io::VehicleModels load(const std::string& text) {
  const io::ConfigNode root = io::parse_config(text, "vehicle.yaml");
  io::VehicleModels v = io::read_vehicle(root.at("vehicle"));
  root.require_all_used();
  return v;
}

TEST(DesignVehicle, ItsMassesAreTheLevelsAndThePayloadIsTheFirstItem) {
  const DesignRequirements req = two_stage();
  const std::vector<StageMasses> m{{9000.0, 1588.0}, {2000.0, 272.7}};
  const io::VehicleModels v = load(vehicle_text(req, m, 150.0, "level 1"));
  const std::vector<double> full{9000.0, 2000.0};
  const double total = v.vehicle->mass_properties(full, v.vehicle->all_attached()).mass_kg;
  EXPECT_NEAR(total, 9000.0 + 1588.0 + 2000.0 + 272.7 + 150.0 + 80.0, k_mass_tol_kg);
  EXPECT_EQ(v.vehicle->item(0).name, "payload");
  EXPECT_NEAR(v.vehicle->item(0).mass.mass_kg, 150.0, k_mass_tol_kg);
  EXPECT_EQ(v.aerodynamics.size(), 2u);  // stack1, stack2
}

TEST(DesignVehicle, ThrustAtIgnitionIsTheRequiredThrustToWeightAndTheImpulseG0IspMp) {
  const DesignRequirements req = two_stage();
  const std::vector<StageMasses> m{{9000.0, 1588.0}, {2000.0, 272.7}};
  const io::VehicleModels v = load(vehicle_text(req, m, 150.0, "level 1"));
  const double m0 = ignition_mass_kg(m, 0, req, 150.0);
  const vehicle::Motor& solid = v.vehicle->motor(v.vehicle->motor_index("booster_motor"));
  EXPECT_NEAR(solid.evaluate(0.0, 0.0, 9000.0).thrust_N, 2.5 * k_g0 * m0, k_relative_tol * 2.5 * k_g0 * m0);
  EXPECT_NEAR(solid.solid()->design_total_impulse_Ns(), k_g0 * 260.0 * 9000.0, k_relative_tol * k_g0 * 260.0 * 9000.0);
  // The nozzle gives the sea-level Isp on the mean flow: T_vac - T_sl = p0 A_e.
  const double t_vac = solid.evaluate(0.0, 0.0, 9000.0).thrust_N;
  const double t_sl = solid.evaluate(0.0, constants::us76::k_p0_pa, 9000.0).thrust_N;
  const double mean_flow = 9000.0 / solid.solid()->burn_time_s();
  EXPECT_NEAR(t_vac - t_sl, k_g0 * (260.0 - 235.0) * mean_flow, k_relative_tol * k_g0 * 25.0 * mean_flow);
  const double m0_2 = ignition_mass_kg(m, 1, req, 150.0);
  const vehicle::Motor& liquid = v.vehicle->motor(v.vehicle->motor_index("upper_motor"));
  EXPECT_NEAR(liquid.evaluate(0.0, 0.0, 2000.0).thrust_N, 0.9 * k_g0 * m0_2, k_relative_tol * 0.9 * k_g0 * m0_2);
  EXPECT_NEAR(liquid.vacuum_isp_s(), 320.0, 1e-9);
}

TEST(DesignVehicle, FixedMotorsKeepTheirBurnTimeAndThrustWhenTheLoadsChange) {
  const DesignRequirements req = two_stage();
  const std::vector<StageMasses> m{{9000.0, 1588.0}, {2000.0, 272.7}};
  std::vector<StageMasses> fixed = with_fixed_motors(req, m, 150.0);
  const io::VehicleModels before = load(vehicle_text(req, fixed, 150.0, "level 2"));
  fixed[0].propellant_kg = 8100.0;  // the profile step moves the loads
  fixed[1].propellant_kg = 2300.0;
  const io::VehicleModels after = load(vehicle_text(req, fixed, 150.0, "level 3"));
  const auto& s0 = *before.vehicle->motor(0).solid();
  const auto& s1 = *after.vehicle->motor(0).solid();
  EXPECT_DOUBLE_EQ(s0.burn_time_s(), s1.burn_time_s());
  EXPECT_NEAR(s1.design_total_impulse_Ns(), k_g0 * 260.0 * 8100.0, k_relative_tol * k_g0 * 260.0 * 8100.0);
  EXPECT_NEAR(after.vehicle->motor(1).evaluate(0.0, 0.0, 2300.0).thrust_N,
              before.vehicle->motor(1).evaluate(0.0, 0.0, 2000.0).thrust_N, 1e-6);
}

}  // namespace
}  // namespace simspace::design

namespace simspace::design {
namespace {

TEST(DesignVehicle, AnItemJettisonedWithALowerStageIsNotInTheNextIgnitionMass) {
  DesignRequirements req = two_stage();
  req.items = {ItemRequirement{"fairing", 80.0, 2.0, 0}};  // dropped with the booster
  const std::vector<StageMasses> m{{9000.0, 1588.0}, {2000.0, 272.7}};
  EXPECT_DOUBLE_EQ(ignition_mass_kg(m, 0, req, 150.0), 9000.0 + 1588.0 + 2000.0 + 272.7 + 150.0 + 80.0);
  EXPECT_DOUBLE_EQ(ignition_mass_kg(m, 1, req, 150.0), 2000.0 + 272.7 + 150.0);
}

}  // namespace
}  // namespace simspace::design
