/// ControlBlock: what it declares, what the control law is given (a probe law that records
/// its input), the actuator as a first-order lag d(gimbal)/dt = (target - gimbal) / tau, and
/// without a law zero force and moment with the gimbal relaxing at -angle / tau.

#include "simspace/guidance/control_block.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "../dynamics/block_fixture.hpp"
#include "simspace/core/error.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::guidance {
namespace {

using dynamics::FlightVariables;
using dynamics::testing::expect_near;
using dynamics::testing::FlightWorkspace;

/// A law that remembers its input and asks for fixed outputs.
class ProbeControl final : public ControlLaw {
 public:
  mutable ControlInput last;

 private:
  ControlOutput do_control(const ControlInput& in) const override {
    last = in;
    return {Vec3(1.0, -2.0, 3.0), Vec3(40.0, 50.0, -60.0), 0.05, -0.03};
  }
};

constexpr double k_tau_s = 0.1;
constexpr double k_gimbal_pitch = 0.02, k_gimbal_yaw = -0.01;
// Differences of O(0.05) angles over tau: a rounding or two.
constexpr double k_gimbal_rate_tol = 1e-15;
const Vec3 k_jet_exit(-12.0, 0.1, 0.0), k_cg(6.0, 0.0, -0.2);
const Mat3 k_cmd = math::rot_z(0.3), k_attitude = math::rot_y(0.1);
const Vec3 k_cmd_omega(0.0, 0.01, 0.0), k_omega(0.001, 0.002, -0.003);
const Mat3 k_inertia = Vec3(1.0e4, 2.0e5, 2.1e5).asDiagonal();
constexpr double k_thrust_n = 8.0e5, k_qbar_pa = 3.0e4;

FlightWorkspace control_inputs() {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.cmd_dcm_body_from_eci, k_cmd);
  f.set(v.cmd_omega_body, k_cmd_omega);
  f.set(v.dcm_body_from_eci, k_attitude);
  f.set(v.omega_body, k_omega);
  f.set(v.inertia_body, k_inertia);
  f.set(v.thrust, k_thrust_n);
  f.set(v.jet_exit_body, k_jet_exit);
  f.set(v.cg_body, k_cg);
  f.set(v.qbar, k_qbar_pa);
  f.set(v.gimbal, {k_gimbal_pitch, k_gimbal_yaw});
  return f;
}

TEST(ControlBlock, ATimeConstantOfZeroIsAnInputError) {
  FlightWorkspace f;
  try {
    ControlBlock block(f.v(), nullptr, 0.0);
    FAIL() << "a control block with tau = 0 was built";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "simulation.actuator_time_constant");
  }
}

TEST(ControlBlock, ReadsCommandStateAndGimbalAndWritesForceMomentAndGimbalRate) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(ControlBlock(v, nullptr, k_tau_s), "control",
                    {v.cmd_dcm_body_from_eci, v.cmd_omega_body, v.dcm_body_from_eci, v.omega_body,
                     v.inertia_body, v.thrust, v.jet_exit_body, v.cg_body, v.qbar, v.gimbal},
                    {v.control_force_body, v.control_moment_body, v.d_gimbal});
}

TEST(ControlBlock, WithoutALawNoForceAndTheGimbalRelaxesToNeutral) {
  FlightWorkspace f = control_inputs();
  const FlightVariables& v = f.v();
  f.evaluate(ControlBlock(v, nullptr, k_tau_s));
  expect_near(f.vec3(v.control_force_body), Vec3::Zero(), 0.0, "force");
  expect_near(f.vec3(v.control_moment_body), Vec3::Zero(), 0.0, "moment");
  const std::vector<double> rate = f.values(v.d_gimbal);
  EXPECT_NEAR(rate[0], -k_gimbal_pitch / k_tau_s, k_gimbal_rate_tol);
  EXPECT_NEAR(rate[1], -k_gimbal_yaw / k_tau_s, k_gimbal_rate_tol);
}

TEST(ControlBlock, TheLawSeesTheStateAndTheActuatorLagsItsAngles) {
  FlightWorkspace f = control_inputs();
  const FlightVariables& v = f.v();
  auto law = std::make_shared<ProbeControl>();
  f.evaluate(ControlBlock(v, law, k_tau_s));
  const ControlInput& in = law->last;
  expect_near(in.cmd.dcm_body_from_eci, k_cmd, 0.0, "command");
  expect_near(in.cmd.omega_body_rad_s, k_cmd_omega, 0.0, "command rate");
  expect_near(in.dcm_body_from_eci, k_attitude, 0.0, "attitude");
  expect_near(in.omega_body_rad_s, k_omega, 0.0, "rate");
  expect_near(in.inertia_body_kg_m2, k_inertia, 0.0, "inertia");
  EXPECT_EQ(in.thrust_N, k_thrust_n);
  // The gimbal point from the cg: jet exit - cg = (-18, 0.1, 0.2).
  expect_near(in.thrust_point_from_cg_body_m, Vec3(-18.0, 0.1, 0.2), 0.0,
              "thrust point");  // differences of these values are exact
  EXPECT_EQ(in.qbar_pa, k_qbar_pa);
  EXPECT_EQ(in.gimbal_pitch_prev_rad, k_gimbal_pitch);
  EXPECT_EQ(in.gimbal_yaw_prev_rad, k_gimbal_yaw);
  EXPECT_EQ(in.dt_s, k_tau_s);  // the angles the law would reach within tau
  expect_near(f.vec3(v.control_force_body), Vec3(1.0, -2.0, 3.0), 0.0, "force");
  expect_near(f.vec3(v.control_moment_body), Vec3(40.0, 50.0, -60.0), 0.0, "moment");
  const std::vector<double> rate = f.values(v.d_gimbal);
  EXPECT_NEAR(rate[0], (0.05 - k_gimbal_pitch) / k_tau_s, k_gimbal_rate_tol);
  EXPECT_NEAR(rate[1], (-0.03 - k_gimbal_yaw) / k_tau_s, k_gimbal_rate_tol);
}

}  // namespace
}  // namespace simspace::guidance
