#pragma once
/// Gravitational acceleration at the vehicle (paper §2.1) from an env::Gravity model.

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "gravity": reads r_eci; writes gravity_eci. The zonal models are axisymmetric about
/// the spin axis, so evaluating them in ECI is exact.
class GravityBlock final : public flow::Block {
 public:
  GravityBlock(const FlightVariables& v, std::shared_ptr<const env::Gravity> gravity);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::shared_ptr<const env::Gravity> gravity_;
};

}  // namespace simspace::dynamics
