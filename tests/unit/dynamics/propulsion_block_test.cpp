/// PropulsionBlock: the sum over the burning motors of the thrust F_i = T_i d_i, its moment
/// (r_i - cg) x F_i about the centre of mass (eq. 26, M_T), the flow per tank and the
/// flow-weighted exit point, with each motor's figures written out from motor.hpp (liquid:
/// mdot = T_vac / (g0 Isp), T = T_vac - p A_e; solid: mdot = T_curve m_p / I_total).

#include "simspace/dynamics/propulsion_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "block_fixture.hpp"
#include "simspace/flow/discrete_state.hpp"

namespace simspace::dynamics {
namespace {

using testing::cross;
using testing::expect_near;
using testing::FlightWorkspace;

constexpr double k_g0_m_s2 = 9.80665;  // standard gravity, the default isp_gravity_m_s2
// Sums and products of a few terms: a few roundings of 1e-16, relative to the magnitude.
constexpr double k_rounding_rel = 1e-13;
// The thrust points lie ~13 m from the cg: the scale of the moment arms and of the exit point.
constexpr double k_length_scale_m = 13.0;

vehicle::MassProperties point_mass(double mass_kg, const Vec3& cg_m) {
  return {mass_kg, cg_m, Mat3::Zero()};
}

vehicle::LiquidMotorConfig engine(const std::string& name, double vacuum_thrust_n, double isp_s,
                                  const Vec3& point_m) {
  vehicle::LiquidMotorConfig c;
  c.name = name;
  c.vacuum_thrust_N = vacuum_thrust_n;
  c.vacuum_isp_s = isp_s;
  c.thrust_point_body_m = point_m;
  return c;
}

// The two motors that burn in the four-motor case.
const Vec3 k_point_a(-10.0, 0.5, 0.0);
const Vec3 k_point_b(-9.0, 0.0, -0.4);
constexpr double k_xi_a = 0.02, k_eta_a = 0.5;  // lit_a's misalignment [rad]
constexpr double k_exit_area_a_m2 = 0.5;

/// Core stage: lit_a (misaligned, with a nozzle exit area), unlit, cut, and lit_b drawing from
/// the upper stage's tank (cross-feed); a booster with its own engine; an upper stage whose
/// tank only lit_b draws on.
vehicle::Vehicle four_motor_vehicle() {
  vehicle::StageConfig core{
      "core", point_mass(1000.0, {2.0, 0.0, 0.0}), point_mass(5000.0, {4.0, 0.0, 0.0}), {}};
  vehicle::LiquidMotorConfig lit_a = engine("lit_a", 1.0e5, 300.0, k_point_a);
  lit_a.nozzle_exit_area_m2 = k_exit_area_a_m2;
  lit_a.misalignment_xi_rad = k_xi_a;
  lit_a.misalignment_eta_rad = k_eta_a;
  core.motors.emplace_back(lit_a);
  core.motors.emplace_back(engine("unlit", 7.0e4, 280.0, {-10.0, -0.5, 0.0}));
  core.motors.emplace_back(engine("cut", 5.0e4, 290.0, {-10.0, 0.0, 0.5}));
  vehicle::LiquidMotorConfig lit_b = engine("lit_b", 2.0e4, 320.0, k_point_b);
  lit_b.tank = "upper";
  core.motors.emplace_back(lit_b);
  vehicle::StageConfig booster{
      "booster", point_mass(500.0, {3.0, 2.0, 0.0}), point_mass(2000.0, {3.0, 2.0, 0.0}), {}};
  booster.motors.emplace_back(engine("dropped", 3.0e4, 250.0, {-8.0, 2.0, 0.0}));
  vehicle::StageConfig upper{
      "upper", point_mass(300.0, {12.0, 0.0, 0.0}), point_mass(1500.0, {11.0, 0.0, 0.0}), {}};
  vehicle::VehicleConfig config;
  config.stages = {core, booster, upper};
  return vehicle::Vehicle(config);
}

/// A workspace with the tanks partly full, an ambient pressure and an off-axis cg.
const Vec3 k_cg(3.0, 0.1, -0.05);
constexpr double k_pressure_pa = 2.0e4;

FlightWorkspace propulsion_inputs(int tanks) {
  FlightWorkspace f(tanks);
  for (double& left_kg : f.ws().view(f.v().propellant)) left_kg = 1000.0;
  f.set(f.v().pressure, k_pressure_pa);
  f.set(f.v().cg_body, k_cg);
  return f;
}

TEST(PropulsionBlock, ReadsPropellantPressureAndCgAndWritesTheSums) {
  const vehicle::Vehicle vehicle = four_motor_vehicle();
  FlightWorkspace f(3);
  const FlightVariables& v = f.v();
  f.expect_declares(PropulsionBlock(v, vehicle), "propulsion",
                    {v.propellant, v.pressure, v.cg_body},
                    {v.thrust_force_body, v.thrust_moment_body, v.thrust, v.mass_flow,
                     v.propellant_rate, v.jet_exit_body});
}

TEST(PropulsionBlock, OnlyTheLitMotorsOfAttachedStagesThatAreNotCutOffBurn) {
  const vehicle::Vehicle vehicle = four_motor_vehicle();
  flow::DiscreteState ds(vehicle);
  for (const char* name : {"lit_a", "cut", "lit_b", "dropped"}) {
    ds.ignite(vehicle.motor_index(name), 1.0);
  }
  ds.shut_down(vehicle.motor_index("cut"));
  ds.jettison_stage(vehicle.stage_index("booster"));
  FlightWorkspace f = propulsion_inputs(3);
  f.ws().set_discrete(ds);
  const FlightVariables& v = f.v();
  f.evaluate(PropulsionBlock(v, vehicle), 5.0);

  // lit_a: T = T_vac - p A_e (eq. 25 with a vacuum design pressure), along
  // (cos xi, sin xi cos eta, sin xi sin eta) (eq. 26); mdot = T_vac / (g0 Isp).
  const double thrust_a = 1.0e5 - k_pressure_pa * k_exit_area_a_m2;
  const Vec3 dir_a(std::cos(k_xi_a), std::sin(k_xi_a) * std::cos(k_eta_a),
                   std::sin(k_xi_a) * std::sin(k_eta_a));
  const double mdot_a = 1.0e5 / (k_g0_m_s2 * 300.0);
  // lit_b: no exit area, aligned.
  const double thrust_b = 2.0e4;
  const Vec3 dir_b(1.0, 0.0, 0.0);
  const double mdot_b = 2.0e4 / (k_g0_m_s2 * 320.0);

  const Vec3 force_a = thrust_a * dir_a, force_b = thrust_b * dir_b;
  const Vec3 force = force_a + force_b;
  expect_near(f.vec3(v.thrust_force_body), force, k_rounding_rel * force.norm(), "force");
  const Vec3 moment = cross(k_point_a - k_cg, force_a) + cross(k_point_b - k_cg, force_b);
  expect_near(f.vec3(v.thrust_moment_body), moment,
              k_rounding_rel * k_length_scale_m * force.norm(), "moment");
  EXPECT_NEAR(f.scalar(v.thrust), thrust_a + thrust_b, k_rounding_rel * force.norm());
  EXPECT_NEAR(f.scalar(v.mass_flow), mdot_a + mdot_b, k_rounding_rel * mdot_a);
  // Per tank: lit_a from the core's, nothing from the booster's, lit_b from the upper's.
  const std::vector<double> rate = f.values(v.propellant_rate);
  EXPECT_NEAR(rate[0], mdot_a, k_rounding_rel * mdot_a);
  EXPECT_EQ(rate[1], 0.0);
  EXPECT_NEAR(rate[2], mdot_b, k_rounding_rel * mdot_b);
  const Vec3 exit = (mdot_a * k_point_a + mdot_b * k_point_b) / (mdot_a + mdot_b);
  expect_near(f.vec3(v.jet_exit_body), exit, k_rounding_rel * k_length_scale_m, "jet exit");
}

TEST(PropulsionBlock, NothingBurningGivesZerosAndTheExitAtTheCg) {
  const vehicle::Vehicle vehicle = four_motor_vehicle();
  const flow::DiscreteState ds(vehicle);  // nothing ignited
  FlightWorkspace f = propulsion_inputs(3);
  f.ws().set_discrete(ds);
  const FlightVariables& v = f.v();
  f.evaluate(PropulsionBlock(v, vehicle), 5.0);
  expect_near(f.vec3(v.thrust_force_body), Vec3::Zero(), 0.0, "force");
  expect_near(f.vec3(v.thrust_moment_body), Vec3::Zero(), 0.0, "moment");
  EXPECT_EQ(f.scalar(v.thrust), 0.0);
  EXPECT_EQ(f.scalar(v.mass_flow), 0.0);
  EXPECT_EQ(f.values(v.propellant_rate), std::vector<double>(3, 0.0));
  expect_near(f.vec3(v.jet_exit_body), k_cg, 0.0, "jet exit");
}

// A solid motor: linear curve 1000 N at ignition to 2000 N at 10 s, 6 kg of propellant.
constexpr double k_burn_time_s = 10.0;
constexpr double k_solid_propellant_kg = 6.0;

vehicle::Vehicle solid_vehicle() {
  vehicle::SolidMotorConfig srm{
      "srm",
      interp::Table1D(
          "thrust", {interp::Axis{"time", "s", {0.0, k_burn_time_s}, interp::Extrapolation::error}},
          {1000.0, 2000.0}, interp::Method::linear, "N")};
  srm.propellant_mass_kg = k_solid_propellant_kg;
  srm.thrust_point_body_m = Vec3(-2.0, 0.0, 0.0);
  vehicle::StageConfig stage{"stage",
                             point_mass(100.0, {1.0, 0.0, 0.0}),
                             point_mass(k_solid_propellant_kg, {0.0, 0.0, 0.0}),
                             {srm}};
  vehicle::VehicleConfig config;
  config.stages = {stage};
  return vehicle::Vehicle(config);
}

TEST(PropulsionBlock, ASolidMotorStillBurnsAtExactlyItsBurnoutInstant) {
  const vehicle::Vehicle vehicle = solid_vehicle();
  // An ignition time for which (t_ign + t_burn) - t_ign rounds one unit above t_burn.
  constexpr double k_ignition_s = 6.039;
  const double burnout_s = vehicle.motor(0).solid()->burnout_time_s(k_ignition_s);
  ASSERT_GT(burnout_s - k_ignition_s, k_burn_time_s);
  flow::DiscreteState ds(vehicle);
  ds.ignite(0, k_ignition_s);
  FlightWorkspace f = propulsion_inputs(1);
  f.set(f.v().pressure, 0.0);
  f.ws().set_discrete(ds);
  const FlightVariables& v = f.v();
  const PropulsionBlock block(v, vehicle);
  // Closed interval [0, t_burn]: the curve's last value, 2000 N; mdot = T m_p / I_total with
  // I_total = (1000 + 2000) / 2 * 10 = 15000 N s.
  f.evaluate(block, burnout_s);
  EXPECT_NEAR(f.scalar(v.thrust), 2000.0, k_rounding_rel * 2000.0);
  const double mdot = 2000.0 * k_solid_propellant_kg / 15000.0;
  EXPECT_NEAR(f.scalar(v.mass_flow), mdot, k_rounding_rel * mdot);
  // Just after it, burnt out.
  f.evaluate(block, burnout_s + 1e-9);
  EXPECT_EQ(f.scalar(v.thrust), 0.0);
  EXPECT_EQ(f.scalar(v.mass_flow), 0.0);
}

}  // namespace
}  // namespace simspace::dynamics
