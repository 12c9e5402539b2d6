#include "simspace/env/scaled_atmosphere.hpp"

#include <cmath>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::env {
namespace {

const Atmosphere& checked(const std::shared_ptr<const Atmosphere>& base) {
  if (!base) throw InputError("density_scale", "a density scale needs an atmosphere to scale");
  return *base;
}

}  // namespace

ScaledDensityAtmosphere::ScaledDensityAtmosphere(std::shared_ptr<const Atmosphere> base,
                                                 double density_scale)
    : Atmosphere(checked(base).min_altitude_m(), base->max_altitude_m(),
                 base->vacuum_above_top()),
      base_(std::move(base)),
      scale_(density_scale) {
  if (!(scale_ >= 0.0) || !std::isfinite(scale_)) {
    throw InputError("density_scale", "the density scale must be finite and >= 0");
  }
}

AtmosphereSample ScaledDensityAtmosphere::do_at(double alt_geometric_m) const {
  AtmosphereSample s = base_->at(alt_geometric_m);
  s.density_kg_m3 *= scale_;
  return s;
}

}  // namespace simspace::env
