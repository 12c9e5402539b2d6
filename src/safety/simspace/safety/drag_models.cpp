#include "simspace/safety/drag_models.hpp"

#include <algorithm>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::safety {

DebrisDrag::DebrisDrag(DebrisConfig debris, double reference_area_m2, double scale)
    : debris_(std::move(debris)), area_m2_(reference_area_m2 * scale) {
  if (!(reference_area_m2 > 0) || !(scale >= 0)) {
    throw InputError("debris.reference_area", "a debris reference area must be > 0");
  }
}

double DebrisDrag::drag_area_m2(const AirState& air) const {
  return std::max(0.0, debris_.drag_coefficient_at(air.mach)) * area_m2_;
}

double AxialDrag::drag_area_m2(const AirState& air) const {
  vehicle::AeroInput in;
  in.mach = air.mach;
  in.qbar_pa = air.qbar_pa;
  in.airspeed_m_s = air.airspeed_m_s;
  in.altitude_m = air.altitude_m;
  const vehicle::AeroOutput out = model_.evaluate(in);
  return air.qbar_pa > 0 ? std::max(0.0, -out.force_body_N.x() / air.qbar_pa) : 0.0;
}

double reference_area_m2(const vehicle::AeroModel& model) {
  if (const auto* rocket = dynamic_cast<const vehicle::RocketAero*>(&model)) {
    return rocket->config().reference_area_m2;
  }
  if (const auto* body = dynamic_cast<const vehicle::BodyAxisAero*>(&model)) {
    return body->config().reference_area_m2;
  }
  return 0.0;
}

}  // namespace simspace::safety
