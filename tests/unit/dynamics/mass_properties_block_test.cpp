/// MassPropertiesBlock and InertiaRateBlock: the attached configuration's mass, cg and inertia
/// and the inertia's rate, against vehicle::Vehicle::mass_properties(_rate) (the part-by-part
/// reference) and against a two-part body worked out by hand.

#include "simspace/dynamics/mass_properties_block.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;

// Sums of a few products of O(1e4) kg and O(10) m arms, then a parallel-axis shift: rounding
// ~1e-16 relative each, with some cancellation in the shift (I about the cg is J - M P(C)).
constexpr double k_rounding_rel = 1e-12;

vehicle::MassProperties body(double mass_kg, const Vec3& cg_m, const Mat3& inertia_kg_m2) {
  return {mass_kg, cg_m, inertia_kg_m2};
}

Mat3 symmetric(double xx, double yy, double zz, double xy, double xz, double yz) {
  Mat3 m;
  m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return m;
}

vehicle::LiquidMotorConfig engine(const char* name) {
  vehicle::LiquidMotorConfig c;
  c.name = name;
  c.vacuum_thrust_N = 1.0e5;
  c.vacuum_isp_s = 300.0;
  return c;
}

/// Three stages (one off-axis, with products of inertia) and an item.
vehicle::Vehicle three_stage_vehicle() {
  vehicle::VehicleConfig c;
  c.stages.push_back({"first",
                      body(2.0e3, {5.0, 0.0, 0.1}, symmetric(2e3, 3e4, 3e4, 0, 50, 0)),
                      body(1.2e4, {6.0, 0.0, 0.0}, symmetric(6e3, 5e4, 5e4, 0, 0, 0)),
                      {engine("e1")}});
  c.stages.push_back({"side",
                      body(4.0e2, {4.0, 1.5, 0.0}, symmetric(1e2, 8e2, 8e2, 10, 0, 0)),
                      body(2.5e3, {4.0, 1.5, -0.2}, symmetric(4e2, 3e3, 3e3, 0, 0, 20)),
                      {engine("e2")}});
  c.stages.push_back({"upper",
                      body(5.0e2, {14.0, 0.0, 0.0}, symmetric(3e2, 2e3, 2e3, 0, 0, 0)),
                      body(3.0e3, {13.0, 0.05, 0.0}, symmetric(1e3, 6e3, 6e3, 5, 0, 0)),
                      {engine("e3")}});
  c.items.push_back({"fairing", body(3.0e2, {17.0, 0.0, 0.0}, symmetric(50, 400, 400, 0, 0, 0))});
  return vehicle::Vehicle(c);
}

const std::array<double, 3> k_left_kg = {7.0e3, 1.1e3, 3.0e3};
const std::array<double, 3> k_flow_kg_s = {60.0, 25.0, 0.0};  // out of each tank, >= 0

TEST(MassPropertiesBlock, ReadsThePropellantAndWritesMassCgAndInertia) {
  const vehicle::Vehicle vehicle = three_stage_vehicle();
  auto model = std::make_shared<const vehicle::AttachedMassModel>(vehicle, vehicle.all_attached());
  FlightWorkspace f(3);
  const FlightVariables& v = f.v();
  f.expect_declares(MassPropertiesBlock(v, model, 3), "mass_properties", {v.propellant},
                    {v.mass, v.cg_body, v.inertia_body});
  f.expect_declares(InertiaRateBlock(v, model, 3), "mass_rate",
                    {v.propellant, v.propellant_rate, v.mass, v.cg_body}, {v.inertia_rate_body});
}

TEST(MassPropertiesBlock, MatchesTheVehiclesPartByPartSumsWithAStageJettisoned) {
  const vehicle::Vehicle vehicle = three_stage_vehicle();
  vehicle::AttachedSet attached = vehicle.all_attached();
  attached.set_stage(vehicle.stage_index("side"), false);
  auto model = std::make_shared<const vehicle::AttachedMassModel>(vehicle, attached);
  FlightWorkspace f(3);
  const FlightVariables& v = f.v();
  f.set(v.propellant, {k_left_kg[0], k_left_kg[1], k_left_kg[2]});
  f.set(v.propellant_rate, {k_flow_kg_s[0], k_flow_kg_s[1], k_flow_kg_s[2]});
  f.evaluate(MassPropertiesBlock(v, model, 3));
  f.evaluate(InertiaRateBlock(v, model, 3));

  const vehicle::MassProperties mp = vehicle.mass_properties(k_left_kg, attached);
  EXPECT_NEAR(f.scalar(v.mass), mp.mass_kg, k_rounding_rel * mp.mass_kg);
  // Stations up to 17 m (the fairing): the scale of the cg's rounding.
  expect_near(f.vec3(v.cg_body), mp.cg_body_m, k_rounding_rel * 17.0, "cg");
  const double inertia_scale = mp.inertia_cg_body_kg_m2.norm();
  expect_near(f.mat3(v.inertia_body), mp.inertia_cg_body_kg_m2, k_rounding_rel * inertia_scale,
              "inertia");
  // The vehicle takes d(propellant left)/dt, the negative of the flow out of each tank.
  const std::array<double, 3> d_left = {-k_flow_kg_s[0], -k_flow_kg_s[1], -k_flow_kg_s[2]};
  const vehicle::MassPropertiesRate r = vehicle.mass_properties_rate(k_left_kg, d_left, attached);
  const double rate_scale = r.inertia_rate_body_kg_m2_s.norm();
  ASSERT_GT(rate_scale, 0.0);
  expect_near(f.mat3(v.inertia_rate_body), r.inertia_rate_body_kg_m2_s, k_rounding_rel * rate_scale,
              "inertia rate");
}

// Two parts by hand: a dry structure of 1000 kg at the origin with inertia diag(100, 2000, 2000)
// and a propellant body of 4000 kg at full load 10 m forward with diag(400, 8000, 8000) at full
// load (scaled by the fraction left: StageConfig's linear model).
constexpr double k_dry_kg = 1000.0, k_full_kg = 4000.0, k_arm_m = 10.0;
const Vec3 k_dry_inertia(100.0, 2000.0, 2000.0);
const Vec3 k_full_inertia(400.0, 8000.0, 8000.0);

vehicle::Vehicle two_part_vehicle() {
  vehicle::VehicleConfig c;
  c.stages.push_back({"stage",
                      body(k_dry_kg, Vec3::Zero(), k_dry_inertia.asDiagonal()),
                      body(k_full_kg, {k_arm_m, 0.0, 0.0}, k_full_inertia.asDiagonal()),
                      {engine("engine")}});
  return vehicle::Vehicle(c);
}

TEST(MassPropertiesBlock, TwoPartsByHand) {
  const vehicle::Vehicle vehicle = two_part_vehicle();
  auto model = std::make_shared<const vehicle::AttachedMassModel>(vehicle, vehicle.all_attached());
  FlightWorkspace f(1);
  const FlightVariables& v = f.v();
  constexpr double k_left = 2000.0, k_flow = 50.0;  // half full, burning 50 kg/s
  f.set(v.propellant, k_left);
  f.set(v.propellant_rate, k_flow);
  f.evaluate(MassPropertiesBlock(v, model, 1));
  f.evaluate(InertiaRateBlock(v, model, 1));

  const double m = k_dry_kg + k_left;  // 3000 kg
  const double fraction = k_left / k_full_kg;
  EXPECT_NEAR(f.scalar(v.mass), m, k_rounding_rel * m);
  // cg = L d / (m_dry + L) = 20/3 m.
  expect_near(f.vec3(v.cg_body), Vec3(k_left * k_arm_m / m, 0.0, 0.0), k_rounding_rel * k_arm_m,
              "cg");
  // About the cg: the parts' own inertias plus the reduced mass m_d L / (m_d + L) times d^2 on
  // the transverse axes (two point masses a distance d apart).
  const double transfer = k_dry_kg * k_left / m * k_arm_m * k_arm_m;
  const Vec3 inertia(k_dry_inertia.x() + fraction * k_full_inertia.x(),
                     k_dry_inertia.y() + fraction * k_full_inertia.y() + transfer,
                     k_dry_inertia.z() + fraction * k_full_inertia.z() + transfer);
  expect_near(f.mat3(v.inertia_body), Mat3(inertia.asDiagonal()),
              k_rounding_rel * inertia.maxCoeff(), "inertia");
  // d/dt of the same expressions with dL/dt = -flow: d(fraction I_full)/dt = -flow I_full / m_full;
  // d(m_d L / (m_d + L))/dL = m_d^2 / (m_d + L)^2.
  const double d_transfer = -k_flow * k_dry_kg * k_dry_kg / (m * m) * k_arm_m * k_arm_m;
  const Vec3 inertia_rate(-k_flow * k_full_inertia.x() / k_full_kg,
                          -k_flow * k_full_inertia.y() / k_full_kg + d_transfer,
                          -k_flow * k_full_inertia.z() / k_full_kg + d_transfer);
  expect_near(f.mat3(v.inertia_rate_body), Mat3(inertia_rate.asDiagonal()),
              k_rounding_rel * inertia_rate.cwiseAbs().maxCoeff(), "inertia rate");
}

}  // namespace
}  // namespace simspace::dynamics
