#include "simspace/guidance/steering_block.hpp"

#include <array>
#include <string>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/flow/access.hpp"
#include "simspace/flow/discrete_state.hpp"

namespace simspace::guidance {

using dynamics::VarId;
using flow::get3;
using flow::get33;

namespace {

/// What every steering law may read of the translational motion (translational_input).
std::array<VarId, 5> translational_reads(const dynamics::FlightVariables& v) {
  return {v.t_phase, v.dcm_ned_from_eci, v.r_eci, v.v_eci, v.v_air_ned};
}

GuidanceInput translational_input(const dynamics::FlightVariables& v, const SteeringSetup& s,
                                  double t_s, const flow::Workspace& ws) {
  GuidanceInput in;
  in.t_s = t_s;
  in.t_phase_s = ws.scalar(v.t_phase);
  in.dcm_ned_from_eci = get33(ws, v.dcm_ned_from_eci);
  in.dcm_launch_i_from_eci = s.dcm_launch_i_from_eci;
  in.r_eci_m = get3(ws, v.r_eci);
  in.v_eci_m_s = get3(ws, v.v_eci);
  in.v_rel_ned_m_s = get3(ws, v.v_air_ned);
  in.dcm_body_from_eci_at_phase_start = ws.discrete().dcm_body_from_eci_at_phase_start();
  in.earth_rate_rad_s = s.earth_rate_rad_s;
  in.steering_program = ws.discrete().steering_program();
  return in;
}

}  // namespace

AttitudeSteeringBlock::AttitudeSteeringBlock(const dynamics::FlightVariables& v,
                                             SteeringSetup setup, const std::string& phase_name)
    : Block("guidance"), v_(v), setup_(std::move(setup)) {
  if (!setup_.law) {
    throw InputError("phases." + phase_name + ".guidance",
                     "a 3-DOF run needs a guidance law in every phase (the attitude follows it)");
  }
  for (VarId id : translational_reads(v)) declare_read(id);
  declare_write(v.dcm_body_from_eci);
}

void AttitudeSteeringBlock::do_evaluate(double t_s, flow::Workspace& ws) const {
  GuidanceInput in = translational_input(v_, setup_, t_s, ws);
  in.dcm_body_from_eci = in.dcm_body_from_eci_at_phase_start;
  in.needs_rate = false;  // the attitude is the state's: no rate is read
  flow::put33(ws, v_.dcm_body_from_eci) = setup_.law->command(in).dcm_body_from_eci;
}

SteeringCommandBlock::SteeringCommandBlock(const dynamics::FlightVariables& v, SteeringSetup setup)
    : Block("guidance"), v_(v), setup_(std::move(setup)) {
  for (VarId id : translational_reads(v)) declare_read(id);
  for (VarId id : {v.dcm_body_from_eci, v.omega_body, v.gravity_eci}) declare_read(id);
  declare_write(v.cmd_dcm_body_from_eci);
  declare_write(v.cmd_omega_body);
}

void SteeringCommandBlock::do_evaluate(double t_s, flow::Workspace& ws) const {
  if (!setup_.law) {
    flow::put33(ws, v_.cmd_dcm_body_from_eci) = get33(ws, v_.dcm_body_from_eci);
    flow::put3(ws, v_.cmd_omega_body) = get3(ws, v_.omega_body);
    return;
  }
  GuidanceInput in = translational_input(v_, setup_, t_s, ws);
  in.dcm_body_from_eci = get33(ws, v_.dcm_body_from_eci);
  in.omega_body_rad_s = get3(ws, v_.omega_body);
  in.gravity_eci_m_s2 = get3(ws, v_.gravity_eci);
  const AttitudeCommand c = setup_.law->command(in);
  flow::put33(ws, v_.cmd_dcm_body_from_eci) = c.dcm_body_from_eci;
  flow::put3(ws, v_.cmd_omega_body) = c.omega_body_rad_s;
}

}  // namespace simspace::guidance
