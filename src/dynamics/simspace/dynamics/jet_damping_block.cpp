#include "simspace/dynamics/jet_damping_block.hpp"

#include "simspace/dynamics/rigid_body.hpp"
#include "simspace/flow/access.hpp"

namespace simspace::dynamics {

JetDampingBlock::JetDampingBlock(const FlightVariables& v, bool enabled)
    : Block("jet_damping"), v_(v), enabled_(enabled) {
  for (VarId id : {v.mass_flow, v.jet_exit_body, v.cg_body, v.omega_body}) declare_read(id);
  declare_write(v.jet_force_body);
  declare_write(v.jet_moment_body);
}

void JetDampingBlock::do_evaluate(double, flow::Workspace& ws) const {
  const double mdot = enabled_ ? ws.scalar(v_.mass_flow) : 0.0;
  const Vec3 r_exit = flow::get3(ws, v_.jet_exit_body) - flow::get3(ws, v_.cg_body);
  const Vec3 omega = flow::get3(ws, v_.omega_body);
  flow::put3(ws, v_.jet_force_body) = jet_damping_force(mdot, r_exit, omega);
  flow::put3(ws, v_.jet_moment_body) = jet_damping_moment(mdot, r_exit, omega);
}

}  // namespace simspace::dynamics
