#include "simspace/dynamics/aerodynamics_block.hpp"

#include <utility>

#include "simspace/flow/access.hpp"

namespace simspace::dynamics {

using flow::get3;
using flow::get33;
using flow::put3;

AerodynamicsBlock::AerodynamicsBlock(const FlightVariables& v,
                                     std::shared_ptr<const vehicle::AeroModel> model,
                                     AeroWiring wiring)
    : Block("aerodynamics"),
      v_(v),
      model_(std::move(model)),
      wiring_(wiring),
      moment_out_(wiring.incidence_rate_terms ? v.aero_moment_rate_free_body
                                              : v.aero_moment_body) {
  for (VarId id : {v.mach, v.alpha, v.beta, v.alpha_p, v.alpha_y, v.alpha_total, v.qbar,
                   v.airspeed}) {
    declare_read(id);
  }
  if (wiring.body_rate) declare_read(v.omega_air_body);
  declare_read(v.cg_body);
  declare_read(v.altitude);
  declare_write(v.aero_force_body);
  declare_write(moment_out_);
  if (wiring.incidence_rate_terms) declare_write(v.aero_moment_per_rate);
}

void AerodynamicsBlock::do_evaluate(double, flow::Workspace& ws) const {
  if (!model_) {
    put3(ws, v_.aero_force_body) = Vec3::Zero();
    put3(ws, moment_out_) = Vec3::Zero();
    if (wiring_.incidence_rate_terms) flow::put33(ws, v_.aero_moment_per_rate) = Mat3::Zero();
    return;
  }
  vehicle::AeroInput in;
  in.mach = ws.scalar(v_.mach);
  in.alpha_rad = ws.scalar(v_.alpha);
  in.beta_rad = ws.scalar(v_.beta);
  in.alpha_p_rad = ws.scalar(v_.alpha_p);
  in.alpha_y_rad = ws.scalar(v_.alpha_y);
  in.alpha_total_rad = ws.scalar(v_.alpha_total);
  in.qbar_pa = ws.scalar(v_.qbar);
  in.airspeed_m_s = ws.scalar(v_.airspeed);
  in.omega_rel_body_rad_s = wiring_.body_rate ? Vec3(get3(ws, v_.omega_air_body)) : Vec3::Zero();
  in.cg_body_m = get3(ws, v_.cg_body);
  in.altitude_m = ws.scalar(v_.altitude);
  const vehicle::AeroOutput out = model_->evaluate(in);
  put3(ws, v_.aero_force_body) = out.force_body_N;
  put3(ws, moment_out_) = out.moment_cg_body_Nm;
  if (wiring_.incidence_rate_terms) {
    Eigen::Map<Mat3> per_rate = flow::put33(ws, v_.aero_moment_per_rate);
    per_rate.col(0) = out.moment_per_alpha_dot_Nm_s;
    per_rate.col(1) = out.moment_per_alpha_y_dot_Nm_s;
    per_rate.col(2) = out.moment_per_beta_dot_Nm_s;
  }
}

AeroMomentBlock::AeroMomentBlock(const FlightVariables& v) : Block("aero_moment"), v_(v) {
  for (VarId id : {v.aero_moment_rate_free_body, v.aero_moment_per_rate, v.incidence_rates}) {
    declare_read(id);
  }
  declare_write(v.aero_moment_body);
}

void AeroMomentBlock::do_evaluate(double, flow::Workspace& ws) const {
  put3(ws, v_.aero_moment_body) = get3(ws, v_.aero_moment_rate_free_body) +
                                  get33(ws, v_.aero_moment_per_rate) * get3(ws, v_.incidence_rates);
}

}  // namespace simspace::dynamics
