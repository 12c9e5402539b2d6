#pragma once
/// Attitude kinematics of the rotational motion: the ECI -> body rotation from the integrated
/// quaternion, and the body's rate relative to the air (paper eq. 2-3).

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "attitude": reads q_body_from_eci; writes dcm_body_from_eci of the normalised
/// quaternion (the integrator does not keep |q| = 1 exactly).
class AttitudeBlock final : public flow::Block {
 public:
  explicit AttitudeBlock(const FlightVariables& v);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
};

/// Block "air_relative_rates": reads omega_body, dcm_body_from_eci; writes omega_air_body =
/// omega_body - C_body_eci (0, 0, omega_e) (eq. 2-3: the atmosphere turns with the earth).
class AirRelativeRatesBlock final : public flow::Block {
 public:
  AirRelativeRatesBlock(const FlightVariables& v, double earth_rate_rad_s);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  double earth_rate_rad_s_;
};

}  // namespace simspace::dynamics
