#include "simspace/vehicle/scaled_aero.hpp"

#include <cmath>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::vehicle {
namespace {

const std::string& name_of(const std::shared_ptr<const AeroModel>& base) {
  if (!base) throw InputError("aerodynamics", "a scaled aerodynamic model needs a model to scale");
  return base->name();
}

}  // namespace

ScaledAero::ScaledAero(std::shared_ptr<const AeroModel> base, double axial_scale,
                       double normal_scale)
    : AeroModel(name_of(base)), base_(std::move(base)), axial_(axial_scale), normal_(normal_scale) {
  if (!(axial_ >= 0.0 && std::isfinite(axial_)) || !(normal_ >= 0.0 && std::isfinite(normal_))) {
    throw InputError(name(), "axial_scale and normal_scale must be finite and >= 0");
  }
}

AeroOutput ScaledAero::do_evaluate(const AeroInput& input) const {
  AeroOutput out = base_->evaluate(input);
  out.force_body_N.x() *= axial_;
  out.force_body_N.tail<2>() *= normal_;
  out.moment_cg_body_Nm *= normal_;
  out.moment_per_alpha_dot_Nm_s *= normal_;
  out.moment_per_alpha_y_dot_Nm_s *= normal_;
  out.moment_per_beta_dot_Nm_s *= normal_;
  return out;
}

}  // namespace simspace::vehicle
