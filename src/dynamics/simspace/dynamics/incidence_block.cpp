#include "simspace/dynamics/incidence_block.hpp"

#include "simspace/dynamics/air_data.hpp"
#include "simspace/flow/access.hpp"
#include "simspace/flow/tangent.hpp"

namespace simspace::dynamics {

using flow::get3;
using flow::get33;
using flow::put3;

IncidenceBlock::IncidenceBlock(const FlightVariables& v) : Block("incidence"), v_(v) {
  for (VarId id : {v.dcm_body_from_eci, v.dcm_ned_from_eci, v.v_air_ned}) declare_read(id);
  for (VarId id : {v.v_air_body, v.alpha, v.beta, v.alpha_p, v.alpha_y, v.alpha_total}) {
    declare_write(id);
  }
}

void IncidenceBlock::do_evaluate(double, flow::Workspace& ws) const {
  const Vec3 v_air_body = get33(ws, v_.dcm_body_from_eci) *
                          get33(ws, v_.dcm_ned_from_eci).transpose() * get3(ws, v_.v_air_ned);
  const Incidence inc = incidence(v_air_body);
  put3(ws, v_.v_air_body) = v_air_body;
  ws.scalar(v_.alpha) = inc.alpha_rad;
  ws.scalar(v_.beta) = inc.beta_rad;
  ws.scalar(v_.alpha_p) = inc.alpha_p_rad;
  ws.scalar(v_.alpha_y) = inc.alpha_y_rad;
  ws.scalar(v_.alpha_total) = inc.alpha_total_rad;
}

void IncidenceBlock::do_evaluate_tangent(double, const RowVecX&, const flow::Workspace& ws,
                                         flow::TangentWorkspace& tangent) const {
  using flow::AutoDiff;
  const Vec3T<AutoDiff> v_air_body = flow::ad_mat3(ws, tangent, v_.dcm_body_from_eci) *
                                     flow::ad_mat3(ws, tangent, v_.dcm_ned_from_eci).transpose() *
                                     flow::ad_vec3(ws, tangent, v_.v_air_ned);
  const IncidenceT<AutoDiff> inc = incidence<AutoDiff>(v_air_body);
  flow::put_tangent(tangent, v_.v_air_body, v_air_body);
  flow::put_tangent(tangent, v_.alpha, inc.alpha_rad);
  flow::put_tangent(tangent, v_.beta, inc.beta_rad);
  flow::put_tangent(tangent, v_.alpha_p, inc.alpha_p_rad);
  flow::put_tangent(tangent, v_.alpha_y, inc.alpha_y_rad);
  flow::put_tangent(tangent, v_.alpha_total, inc.alpha_total_rad);
}

}  // namespace simspace::dynamics
