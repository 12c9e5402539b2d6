#include "simspace/dynamics/atmosphere_block.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace simspace::dynamics {

AtmosphereBlock::AtmosphereBlock(const FlightVariables& v,
                                 std::shared_ptr<const env::Atmosphere> atmosphere)
    : Block("atmosphere"), v_(v), atmosphere_(std::move(atmosphere)) {
  declare_read(v.altitude);
  for (VarId id : {v.temperature, v.pressure, v.density, v.speed_of_sound}) declare_write(id);
}

void AtmosphereBlock::do_evaluate(double, flow::Workspace& ws) const {
  constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
  if (!atmosphere_) {
    ws.scalar(v_.temperature) = k_nan;
    ws.scalar(v_.pressure) = 0.0;
    ws.scalar(v_.density) = 0.0;
    ws.scalar(v_.speed_of_sound) = k_nan;
    return;
  }
  const env::AtmosphereSample s = atmosphere_->at(ws.scalar(v_.altitude));
  ws.scalar(v_.temperature) = s.temperature_k;
  ws.scalar(v_.pressure) = s.pressure_pa;
  ws.scalar(v_.density) = s.density_kg_m3;
  ws.scalar(v_.speed_of_sound) =
      std::isfinite(s.speed_of_sound_m_s)
          ? s.speed_of_sound_m_s
          : env::ideal_gas_speed_of_sound_m_s(s.temperature_k, s.molecular_weight_kg_kmol);
}

}  // namespace simspace::dynamics
