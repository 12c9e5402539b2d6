#pragma once
/// The wind at the vehicle (paper §2.1, eq. 9): the air's velocity relative to the earth.

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/env/wind.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "wind": reads altitude; writes wind_ned (zero without a wind model).
class WindBlock final : public flow::Block {
 public:
  WindBlock(const FlightVariables& v, std::shared_ptr<const env::Wind> wind);

 private:
  bool uses_instants() const noexcept override { return false; }  // the time alone
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::shared_ptr<const env::Wind> wind_;
};

}  // namespace simspace::dynamics
