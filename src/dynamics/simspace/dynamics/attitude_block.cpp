#include "simspace/dynamics/attitude_block.hpp"

#include "simspace/flow/access.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::dynamics {

AttitudeBlock::AttitudeBlock(const FlightVariables& v) : Block("attitude"), v_(v) {
  declare_read(v.q_body_from_eci);
  declare_write(v.dcm_body_from_eci);
}

void AttitudeBlock::do_evaluate(double, flow::Workspace& ws) const {
  const auto q = ws.view(v_.q_body_from_eci);
  flow::put33(ws, v_.dcm_body_from_eci) =
      math::dcm_from_quat(Quat(q[0], q[1], q[2], q[3]).normalized());
}

AirRelativeRatesBlock::AirRelativeRatesBlock(const FlightVariables& v, double earth_rate_rad_s)
    : Block("air_relative_rates"), v_(v), earth_rate_rad_s_(earth_rate_rad_s) {
  declare_read(v.omega_body);
  declare_read(v.dcm_body_from_eci);
  declare_write(v.omega_air_body);
}

void AirRelativeRatesBlock::do_evaluate(double, flow::Workspace& ws) const {
  flow::put3(ws, v_.omega_air_body) =
      flow::get3(ws, v_.omega_body) -
      flow::get33(ws, v_.dcm_body_from_eci) * Vec3(0, 0, earth_rate_rad_s_);
}

}  // namespace simspace::dynamics
