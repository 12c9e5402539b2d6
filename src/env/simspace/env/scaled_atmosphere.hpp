#pragma once
/// An atmosphere whose density is another's times a factor: the density dispersion of a Monte
/// Carlo campaign or a study (environment.density_scale, docs/mission-format.md). Temperature,
/// pressure and speed of sound are the base model's: the factor moves the aerodynamic forces
/// and the dynamic pressure, not the nozzle's back-pressure or the Mach number.

#include <memory>
#include <string_view>

#include "simspace/env/atmosphere.hpp"

namespace simspace::env {

class ScaledDensityAtmosphere final : public Atmosphere {
 public:
  /// `base` non-null; `density_scale` finite and >= 0 (InputError "density_scale" otherwise).
  ScaledDensityAtmosphere(std::shared_ptr<const Atmosphere> base, double density_scale);

  std::string_view name() const override { return base_->name(); }
  double density_scale() const noexcept { return scale_; }

 private:
  AtmosphereSample do_at(double alt_geometric_m) const override;

  std::shared_ptr<const Atmosphere> base_;
  double scale_;
};

}  // namespace simspace::env
