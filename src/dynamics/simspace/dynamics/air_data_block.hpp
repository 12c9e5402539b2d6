#pragma once
/// Motion relative to the air (paper §2.1, eq. 9-10): air-relative velocity, airspeed, Mach
/// number and dynamic pressure (dynamics::air_data).

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "air_data": reads v_ned, wind_ned, density, speed_of_sound; writes v_air_ned,
/// airspeed, mach (NaN where the speed of sound is undefined: vacuum) and qbar.
class AirDataBlock final : public flow::Block {
 public:
  explicit AirDataBlock(const FlightVariables& v);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  bool has_exact_tangent() const noexcept override { return true; }
  void do_evaluate_tangent(double t_s, const RowVecX& dt, const flow::Workspace& ws,
                           flow::TangentWorkspace& tangent) const override;
  FlightVariables v_;
};

}  // namespace simspace::dynamics
