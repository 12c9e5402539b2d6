#pragma once
/// Attitude control as a block of a 6-DOF flight (paper §2.3): the control law's force and
/// moment, and the thrust-vector actuator.

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/guidance/control.hpp"

namespace simspace::guidance {

/// Block "control": reads the command (cmd_dcm_body_from_eci, cmd_omega_body), the attitude,
/// body rate, inertia, thrust, jet_exit_body, cg_body, qbar and the gimbal state; writes
/// control_force_body, control_moment_body and d_gimbal.
///
/// The gimbal actuator is a first-order lag of time constant tau with the control law's rate
/// limit: the law is asked for the angles it would reach from the current ones (the state)
/// within tau, and the actuator rate is their difference over tau. Without a law (null) the
/// force and moment are zero and the actuator relaxes to neutral (angles -> 0).
class ControlBlock final : public flow::Block {
 public:
  ControlBlock(const dynamics::FlightVariables& v, std::shared_ptr<const ControlLaw> law,
               double actuator_time_constant_s);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  dynamics::FlightVariables v_;
  std::shared_ptr<const ControlLaw> law_;
  double tau_s_;
};

}  // namespace simspace::guidance
