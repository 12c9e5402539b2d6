#pragma once
/// An aerodynamic model whose coefficients are another's times factors: the aerodynamic
/// dispersions of a Monte Carlo campaign or a study (`axial_scale`, `normal_scale` of an entry
/// of vehicle.aerodynamics, docs/mission-format.md). The axial force (body x) scales by
/// `axial`; the normal and side forces (body y, z), the moments about the cg and their
/// incidence-rate sensitivities by `normal`, so that the centre of pressure stays where the
/// base model puts it.

#include <memory>

#include "simspace/vehicle/aerodynamics.hpp"

namespace simspace::vehicle {

class ScaledAero final : public AeroModel {
 public:
  /// `base` non-null; both factors finite and >= 0 (InputError keyed by the model's name).
  ScaledAero(std::shared_ptr<const AeroModel> base, double axial_scale, double normal_scale);

  bool uses_incidence_rates() const noexcept override { return base_->uses_incidence_rates(); }

 private:
  AeroOutput do_evaluate(const AeroInput& input) const override;

  std::shared_ptr<const AeroModel> base_;
  double axial_;
  double normal_;
};

}  // namespace simspace::vehicle
