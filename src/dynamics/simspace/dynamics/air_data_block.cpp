#include "simspace/dynamics/air_data_block.hpp"

#include "simspace/dynamics/air_data.hpp"
#include "simspace/flow/access.hpp"
#include "simspace/flow/tangent.hpp"

namespace simspace::dynamics {

using flow::get3;
using flow::put3;

AirDataBlock::AirDataBlock(const FlightVariables& v) : Block("air_data"), v_(v) {
  for (VarId id : {v.v_ned, v.wind_ned, v.density, v.speed_of_sound}) declare_read(id);
  for (VarId id : {v.v_air_ned, v.airspeed, v.mach, v.qbar}) declare_write(id);
}

void AirDataBlock::do_evaluate(double, flow::Workspace& ws) const {
  const AirData a = air_data(get3(ws, v_.v_ned), get3(ws, v_.wind_ned), ws.scalar(v_.density),
                             ws.scalar(v_.speed_of_sound));
  put3(ws, v_.v_air_ned) = a.v_air_ned_m_s;
  ws.scalar(v_.airspeed) = a.airspeed_m_s;
  ws.scalar(v_.mach) = a.mach;
  ws.scalar(v_.qbar) = a.qbar_pa;
}

void AirDataBlock::do_evaluate_tangent(double, const RowVecX&, const flow::Workspace& ws,
                                       flow::TangentWorkspace& tangent) const {
  const AirDataT<flow::AutoDiff> a = air_data<flow::AutoDiff>(
      flow::ad_vec3(ws, tangent, v_.v_ned), flow::ad_vec3(ws, tangent, v_.wind_ned),
      flow::ad_scalar(ws, tangent, v_.density), flow::ad_scalar(ws, tangent, v_.speed_of_sound));
  flow::put_tangent(tangent, v_.v_air_ned, a.v_air_ned_m_s);
  flow::put_tangent(tangent, v_.airspeed, a.airspeed_m_s);
  flow::put_tangent(tangent, v_.mach, a.mach);
  flow::put_tangent(tangent, v_.qbar, a.qbar_pa);
}

}  // namespace simspace::dynamics
