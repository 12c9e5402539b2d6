#include "simspace/dynamics/equations_of_motion.hpp"

#include <utility>

#include "simspace/dynamics/rigid_body.hpp"
#include "simspace/flow/access.hpp"
#include "simspace/flow/tangent.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::dynamics {

using flow::get3;
using flow::get33;
using flow::put3;

namespace {

Vec3 sum3(const flow::Workspace& ws, const std::vector<VarId>& ids) {
  Vec3 total = Vec3::Zero();
  for (VarId id : ids) total += get3(ws, id);
  return total;
}

}  // namespace

TranslationalMotion::TranslationalMotion(const FlightVariables& v, std::vector<VarId> forces_body)
    : Block("translational_motion"), v_(v), forces_(std::move(forces_body)) {
  for (VarId id : {v.v_eci, v.dcm_body_from_eci, v.mass, v.gravity_eci, v.propellant_rate}) {
    declare_read(id);
  }
  for (VarId id : forces_) declare_read(id);
  for (VarId id : {v.d_r, v.d_v, v.d_propellant}) declare_write(id);
}

void TranslationalMotion::do_evaluate(double, flow::Workspace& ws) const {
  put3(ws, v_.d_r) = get3(ws, v_.v_eci);
  put3(ws, v_.d_v) = translational_acceleration_eci(get33(ws, v_.dcm_body_from_eci).transpose(),
                                                    sum3(ws, forces_), ws.scalar(v_.mass),
                                                    get3(ws, v_.gravity_eci));
  const auto rate = ws.view(v_.propellant_rate);
  auto dp = ws.view(v_.d_propellant);
  for (std::size_t i = 0; i < dp.size(); ++i) dp[i] = -rate[i];
}

void TranslationalMotion::do_evaluate_tangent(double, const RowVecX&, const flow::Workspace& ws,
                                              flow::TangentWorkspace& tangent) const {
  using flow::AutoDiff;
  tangent.of(v_.d_r) = tangent.of(v_.v_eci);
  Vec3T<AutoDiff> force = Vec3T<AutoDiff>::Zero();
  for (VarId id : forces_) force += flow::ad_vec3(ws, tangent, id);
  flow::put_tangent(tangent, v_.d_v,
                    translational_acceleration_eci<AutoDiff>(
                        flow::ad_mat3(ws, tangent, v_.dcm_body_from_eci).transpose(), force,
                        flow::ad_scalar(ws, tangent, v_.mass),
                        flow::ad_vec3(ws, tangent, v_.gravity_eci)));
  tangent.of(v_.d_propellant) = -tangent.of(v_.propellant_rate);
}

RotationalMotion::RotationalMotion(const FlightVariables& v, std::vector<VarId> moments_body,
                                   bool inertia_rate_term)
    : Block("rotational_motion"),
      v_(v),
      moments_(std::move(moments_body)),
      inertia_rate_term_(inertia_rate_term) {
  for (VarId id : {v.q_body_from_eci, v.omega_body, v.inertia_body}) declare_read(id);
  if (inertia_rate_term) declare_read(v.inertia_rate_body);
  for (VarId id : moments_) declare_read(id);
  declare_write(v_.d_q);
  declare_write(v_.d_omega);
}

void RotationalMotion::do_evaluate(double, flow::Workspace& ws) const {
  const Vec3 omega = get3(ws, v_.omega_body);
  const Mat3 inertia_rate =
      inertia_rate_term_ ? Mat3(get33(ws, v_.inertia_rate_body)) : Mat3::Zero();
  put3(ws, v_.d_omega) = angular_acceleration_body(get33(ws, v_.inertia_body), inertia_rate, omega,
                                                   sum3(ws, moments_));
  const auto qv = ws.view(v_.q_body_from_eci);
  const Quat dq = math::quat_derivative(Quat(qv[0], qv[1], qv[2], qv[3]), omega);
  auto out = ws.view(v_.d_q);
  out[0] = dq.w();
  out[1] = dq.x();
  out[2] = dq.y();
  out[3] = dq.z();
}

}  // namespace simspace::dynamics
