#pragma once
/// The ambient atmosphere at the vehicle (paper §2.4): temperature, pressure, density and
/// speed of sound at the geometric altitude, from an env::Atmosphere model.

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "atmosphere": reads altitude; writes temperature, pressure, density, speed_of_sound.
/// Without a model (vacuum) the pressure and density are 0 and the temperature and speed of
/// sound NaN (undefined). Where the model defines no speed of sound (US76 above 86 km) it is
/// the ideal-gas value sqrt(gamma R T / M) with the local molecular weight.
class AtmosphereBlock final : public flow::Block {
 public:
  AtmosphereBlock(const FlightVariables& v, std::shared_ptr<const env::Atmosphere> atmosphere);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::shared_ptr<const env::Atmosphere> atmosphere_;
};

}  // namespace simspace::dynamics
