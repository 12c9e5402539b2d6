#pragma once
/// The incidence rates (paper eq. 15) of the flight, from its total translational acceleration
/// and the wind's change along the path (dynamics::incidence_rates).

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/env/wind.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "incidence_rates": reads r_eci, v_eci, d_v_eci (the inertial acceleration written by
/// the translational equation), v_ned, altitude, wind_ned, dcm_ned_from_eci, dcm_body_from_eci,
/// omega_body; writes wind_rate_ned (Wind::rate_ned_m_s2 at the climb rate -v_down) and
/// incidence_rates (alpha_p', alpha_y', beta').
class IncidenceRatesBlock final : public flow::Block {
 public:
  IncidenceRatesBlock(const FlightVariables& v, std::shared_ptr<const env::Wind> wind,
                      double earth_rate_rad_s);

 private:
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::shared_ptr<const env::Wind> wind_;
  double earth_rate_rad_s_;
};

}  // namespace simspace::dynamics
