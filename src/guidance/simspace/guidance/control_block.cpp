#include "simspace/guidance/control_block.hpp"

#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/flow/access.hpp"

namespace simspace::guidance {

using dynamics::VarId;
using flow::get3;
using flow::get33;
using flow::put3;

ControlBlock::ControlBlock(const dynamics::FlightVariables& v, std::shared_ptr<const ControlLaw> law,
                           double actuator_time_constant_s)
    : Block("control"), v_(v), law_(std::move(law)), tau_s_(actuator_time_constant_s) {
  if (!(tau_s_ > 0.0)) {
    throw InputError("simulation.actuator_time_constant", "must be > 0");
  }
  for (VarId id : {v.cmd_dcm_body_from_eci, v.cmd_omega_body, v.dcm_body_from_eci, v.omega_body,
                   v.inertia_body, v.thrust, v.jet_exit_body, v.cg_body, v.qbar, v.gimbal}) {
    declare_read(id);
  }
  for (VarId id : {v.control_force_body, v.control_moment_body, v.d_gimbal}) declare_write(id);
}

void ControlBlock::do_evaluate(double, flow::Workspace& ws) const {
  const auto gimbal = ws.view(v_.gimbal);
  auto d_gimbal = ws.view(v_.d_gimbal);
  if (!law_) {
    put3(ws, v_.control_force_body) = Vec3::Zero();
    put3(ws, v_.control_moment_body) = Vec3::Zero();
    d_gimbal[0] = -gimbal[0] / tau_s_;
    d_gimbal[1] = -gimbal[1] / tau_s_;
    return;
  }
  ControlInput in;
  in.cmd.dcm_body_from_eci = get33(ws, v_.cmd_dcm_body_from_eci);
  in.cmd.omega_body_rad_s = get3(ws, v_.cmd_omega_body);
  in.dcm_body_from_eci = get33(ws, v_.dcm_body_from_eci);
  in.omega_body_rad_s = get3(ws, v_.omega_body);
  in.inertia_body_kg_m2 = get33(ws, v_.inertia_body);
  in.thrust_N = ws.scalar(v_.thrust);
  in.thrust_point_from_cg_body_m = get3(ws, v_.jet_exit_body) - get3(ws, v_.cg_body);
  in.qbar_pa = ws.scalar(v_.qbar);
  in.gimbal_pitch_prev_rad = gimbal[0];
  in.gimbal_yaw_prev_rad = gimbal[1];
  in.dt_s = tau_s_;
  const ControlOutput out = law_->control(in);
  put3(ws, v_.control_force_body) = out.force_body_N;
  put3(ws, v_.control_moment_body) = out.moment_body_Nm;
  d_gimbal[0] = (out.gimbal_pitch_rad - gimbal[0]) / tau_s_;
  d_gimbal[1] = (out.gimbal_yaw_rad - gimbal[1]) / tau_s_;
}

}  // namespace simspace::guidance
