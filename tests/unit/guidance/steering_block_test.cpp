/// AttitudeSteeringBlock (3-DOF: the law's command is the attitude) and SteeringCommandBlock
/// (6-DOF: the command is the control law's reference): what they declare, what a law is
/// given (a probe law that records its input), and the fallbacks without a law.

#include "simspace/guidance/steering_block.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "../dynamics/block_fixture.hpp"
#include "simspace/core/error.hpp"
#include "simspace/flow/discrete_state.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::guidance {
namespace {

using dynamics::FlightVariables;
using dynamics::VarId;
using dynamics::testing::expect_near;
using dynamics::testing::FlightWorkspace;
using dynamics::testing::rows;

/// A law that remembers what it was given and commands that input's current attitude with the
/// rate (1, 2, 3) rad/s.
class ProbeLaw final : public SteeringLaw {
 public:
  mutable GuidanceInput last;

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override {
    last = in;
    return {in.dcm_body_from_eci, Vec3(1.0, 2.0, 3.0)};
  }
};

constexpr double k_earth_rate_rad_s = 7.292115e-5;
// Attitudes: the launch frame, the local NED frame, the attitude at phase start and the
// current one, all different.
const Mat3 k_launch_from_eci = math::rot_z(0.4);
const Mat3 k_ned_from_eci = math::rot_y(-0.7);
const Mat3 k_at_phase_start = math::rot_x(0.2);
const Mat3 k_attitude = rows({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0});
const Vec3 k_r(6.4e6, 1.0e5, -2.0e5), k_v(100.0, 7000.0, 50.0), k_v_air(30.0, 40.0, -500.0);
const Vec3 k_omega(0.01, -0.02, 0.03), k_gravity(-9.0, 0.1, 0.2);
constexpr double k_t_s = 42.0, k_t_phase_s = 12.0;

std::vector<VarId> translational_reads(const FlightVariables& v) {
  return {v.t_phase, v.dcm_ned_from_eci, v.r_eci, v.v_eci, v.v_air_ned};
}

/// A flight state with every variable a steering block reads, and a discrete state whose phase
/// began with attitude k_at_phase_start.
struct SteeringFixture {
  vehicle::Vehicle vehicle = dynamics::testing::inert_vehicle();
  flow::DiscreteState ds{vehicle};
  FlightWorkspace f;

  SteeringFixture() {
    ds.begin_phase(1, k_t_s - k_t_phase_s, k_at_phase_start);
    f.ws().set_discrete(ds);
    const FlightVariables& v = f.v();
    f.set(v.t_phase, k_t_phase_s);
    f.set(v.dcm_ned_from_eci, k_ned_from_eci);
    f.set(v.r_eci, k_r);
    f.set(v.v_eci, k_v);
    f.set(v.v_air_ned, k_v_air);
    f.set(v.dcm_body_from_eci, k_attitude);
    f.set(v.omega_body, k_omega);
    f.set(v.gravity_eci, k_gravity);
  }

  SteeringSetup setup(std::shared_ptr<const SteeringLaw> law) const {
    return {std::move(law), k_launch_from_eci, k_earth_rate_rad_s};
  }
};

/// Expects `in` to carry the fixture's translational state.
void expect_translational_input(const GuidanceInput& in) {
  constexpr double k_exact = 0.0;  // copied, not computed
  EXPECT_EQ(in.t_s, k_t_s);
  EXPECT_EQ(in.t_phase_s, k_t_phase_s);
  expect_near(in.dcm_ned_from_eci, k_ned_from_eci, k_exact, "ned");
  expect_near(in.dcm_launch_i_from_eci, k_launch_from_eci, k_exact, "launch");
  expect_near(in.r_eci_m, k_r, k_exact, "r");
  expect_near(in.v_eci_m_s, k_v, k_exact, "v");
  expect_near(in.v_rel_ned_m_s, k_v_air, k_exact, "v_air");
  expect_near(in.dcm_body_from_eci_at_phase_start, k_at_phase_start, k_exact, "phase start");
  EXPECT_EQ(in.earth_rate_rad_s, k_earth_rate_rad_s);
}

TEST(AttitudeSteeringBlock, WithoutALawIsAnInputErrorNamingThePhasesGuidance) {
  FlightWorkspace f;
  try {
    AttitudeSteeringBlock block(f.v(), SteeringSetup{}, "coast");
    FAIL() << "a 3-DOF steering block without a law was built";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "phases.coast.guidance");
  }
}

TEST(AttitudeSteeringBlock, ReadsTheTranslationalStateAndWritesTheAttitude) {
  SteeringFixture s;
  s.f.expect_declares(
      AttitudeSteeringBlock(s.f.v(), s.setup(std::make_shared<ProbeLaw>()), "ascent"), "guidance",
      translational_reads(s.f.v()), {s.f.v().dcm_body_from_eci});
}

TEST(AttitudeSteeringBlock, TheLawSeesThePhaseStartAttitudeAsTheCurrentOne) {
  SteeringFixture s;
  auto law = std::make_shared<ProbeLaw>();
  s.f.evaluate(AttitudeSteeringBlock(s.f.v(), s.setup(law), "ascent"), k_t_s);
  expect_translational_input(law->last);
  // A 3-DOF flight has no attitude of its own: the law is told the phase-start one.
  expect_near(law->last.dcm_body_from_eci, k_at_phase_start, 0.0, "current attitude");
  expect_near(s.f.mat3(s.f.v().dcm_body_from_eci), k_at_phase_start, 0.0, "command");
}

TEST(AttitudeSteeringBlock, HoldAtPhaseStartKeepsTheAttitudeOfTheDiscreteState) {
  SteeringFixture s;
  const auto hold = std::make_shared<HoldAttitude>(HoldAttitude::at_phase_start());
  s.f.evaluate(AttitudeSteeringBlock(s.f.v(), s.setup(hold), "coast"), k_t_s);
  expect_near(s.f.mat3(s.f.v().dcm_body_from_eci), k_at_phase_start, 0.0, "attitude");
}

TEST(SteeringCommandBlock, ReadsTheAttitudeRateAndGravityTooAndWritesTheCommand) {
  SteeringFixture s;
  const FlightVariables& v = s.f.v();
  std::vector<VarId> reads = translational_reads(v);
  reads.insert(reads.end(), {v.dcm_body_from_eci, v.omega_body, v.gravity_eci});
  s.f.expect_declares(SteeringCommandBlock(v, s.setup(nullptr)), "guidance", reads,
                      {v.cmd_dcm_body_from_eci, v.cmd_omega_body});
}

TEST(SteeringCommandBlock, WithoutALawTheCommandIsTheCurrentAttitudeAndRate) {
  SteeringFixture s;
  s.f.evaluate(SteeringCommandBlock(s.f.v(), s.setup(nullptr)), k_t_s);
  expect_near(s.f.mat3(s.f.v().cmd_dcm_body_from_eci), k_attitude, 0.0, "command");
  expect_near(s.f.vec3(s.f.v().cmd_omega_body), k_omega, 0.0, "command rate");
}

TEST(SteeringCommandBlock, TheLawSeesTheRotationalStateAndGravity) {
  SteeringFixture s;
  auto law = std::make_shared<ProbeLaw>();
  s.f.evaluate(SteeringCommandBlock(s.f.v(), s.setup(law)), k_t_s);
  expect_translational_input(law->last);
  expect_near(law->last.dcm_body_from_eci, k_attitude, 0.0, "attitude");
  expect_near(law->last.omega_body_rad_s, k_omega, 0.0, "rate");
  expect_near(law->last.gravity_eci_m_s2, k_gravity, 0.0, "gravity");
  expect_near(s.f.mat3(s.f.v().cmd_dcm_body_from_eci), k_attitude, 0.0, "command");
  expect_near(s.f.vec3(s.f.v().cmd_omega_body), Vec3(1.0, 2.0, 3.0), 0.0, "command rate");
}

}  // namespace
}  // namespace simspace::guidance
