#include "simspace/dynamics/incidence_rates_block.hpp"

#include <utility>

#include "simspace/dynamics/incidence_rates.hpp"
#include "simspace/flow/access.hpp"

namespace simspace::dynamics {

using flow::get3;
using flow::get33;

IncidenceRatesBlock::IncidenceRatesBlock(const FlightVariables& v,
                                         std::shared_ptr<const env::Wind> wind,
                                         double earth_rate_rad_s)
    : Block("incidence_rates"), v_(v), wind_(std::move(wind)), earth_rate_rad_s_(earth_rate_rad_s) {
  for (VarId id : {v.r_eci, v.v_eci, v.d_v, v.v_ned, v.altitude, v.wind_ned, v.dcm_ned_from_eci,
                   v.dcm_body_from_eci, v.omega_body}) {
    declare_read(id);
  }
  declare_write(v.wind_rate_ned);
  declare_write(v.incidence_rates);
}

void IncidenceRatesBlock::do_evaluate(double t_s, flow::Workspace& ws) const {
  const double climb_m_s = -get3(ws, v_.v_ned).z();
  const Vec3 wind_rate =
      wind_ ? wind_->rate_ned_m_s2(ws.scalar(v_.altitude), climb_m_s, t_s) : Vec3::Zero();
  IncidenceRateInput in;
  in.dcm_body_from_eci = get33(ws, v_.dcm_body_from_eci);
  in.dcm_ned_from_eci = get33(ws, v_.dcm_ned_from_eci);
  in.r_eci_m = get3(ws, v_.r_eci);
  in.v_eci_m_s = get3(ws, v_.v_eci);
  in.accel_eci_m_s2 = get3(ws, v_.d_v);
  in.omega_body_rad_s = get3(ws, v_.omega_body);
  in.wind_ned_m_s = get3(ws, v_.wind_ned);
  in.wind_rate_ned_m_s2 = wind_rate;
  in.earth_rate_rad_s = earth_rate_rad_s_;
  const IncidenceRates r = incidence_rates(in);
  flow::put3(ws, v_.wind_rate_ned) = wind_rate;
  flow::put3(ws, v_.incidence_rates) =
      Vec3(r.alpha_p_dot_rad_s, r.alpha_y_dot_rad_s, r.beta_dot_rad_s);
}

}  // namespace simspace::dynamics
