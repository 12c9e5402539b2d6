#include "simspace/vehicle/aerodynamics.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::vehicle {
namespace {

void require_positive_length(const std::string& key, const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(key,
                     std::string(field) + " must be finite and > 0, got " + std::to_string(value));
  }
}

bool all_finite(const AeroInput& in) {
  const double sum = in.mach + in.alpha_rad + in.beta_rad + in.alpha_p_rad + in.alpha_y_rad +
                     in.alpha_total_rad + in.qbar_pa + in.airspeed_m_s + in.alpha_dot_rad_s +
                     in.alpha_y_dot_rad_s + in.beta_dot_rad_s + in.altitude_m;
  // A sum of finite values can only overflow for absurd magnitudes; NaN and inf propagate.
  return std::isfinite(sum) && in.omega_rel_body_rad_s.allFinite() && in.cg_body_m.allFinite();
}

}  // namespace

AeroModel::AeroModel(std::string name) : name_(std::move(name)) {
  if (name_.empty()) {
    throw InputError("aerodynamics", "an aerodynamic model needs a non-empty name");
  }
}

AeroOutput AeroModel::evaluate(const AeroInput& input) const {
  // No air, no force: in vacuum the Mach number and the incidence are undefined (NaN).
  if (input.qbar_pa == 0.0) return AeroOutput{};
  if (!all_finite(input)) {
    throw NumericalError("aerodynamic model '" + name_ + "': non-finite flight condition");
  }
  if (!(input.airspeed_m_s > 0.0) || !(input.qbar_pa > 0.0)) {
    return AeroOutput{};
  }
  return do_evaluate(input);
}

// ---- RocketAero ----------------------------------------------------------------------------

RocketAero::RocketAero(RocketAeroConfig config)
    : AeroModel(config.name), config_(std::move(config)) {
  require_positive_length(config_.name, "reference_area_m2", config_.reference_area_m2);
  require_positive_length(config_.name, "reference_diameter_m", config_.reference_diameter_m);
  const Coefficient& c6 = config_.c6_yaw_per_yaw_incidence_rate;
  uses_incidence_rates_ = !(c6.is_constant() && c6(AeroInput{}) == 0.0);
}

AeroOutput RocketAero::do_evaluate(const AeroInput& in) const {
  const RocketAeroConfig& c = config_;
  const double qs_N = in.qbar_pa * c.reference_area_m2;
  const double d_m = c.reference_diameter_m;
  const double cn_alpha = c.normal_force_slope_per_rad(in);

  AeroOutput out;
  out.force_body_N =
      qs_N * Vec3(-c.axial_force(in), -cn_alpha * in.alpha_y_rad, -cn_alpha * in.alpha_p_rad);
  const Vec3 arm_m = Vec3(c.cp_station_body_m(in), 0.0, 0.0) - in.cg_body_m;

  const Vec3& w = in.omega_rel_body_rad_s;
  const double rate_scale_s = d_m / (2.0 * in.airspeed_m_s);  // D / (2V)
  const Vec3 static_coeff(c.c1_roll_per_yaw_incidence_per_rad(in) * in.alpha_y_rad,
                          c.c4_pitch_per_pitch_incidence_per_rad(in) * in.alpha_p_rad, 0.0);
  const Vec3 rate_coeff(
      c.c2_roll_damping(in) * w.x() + c.c3_roll_per_yaw_rate(in) * w.z(),
      c.c5_pitch_damping(in) * w.y(),
      c.c6_yaw_per_yaw_incidence_rate(in) * in.alpha_y_dot_rad_s + c.c7_yaw_damping(in) * w.z());
  out.moment_cg_body_Nm =
      arm_m.cross(out.force_body_N) + qs_N * d_m * (static_coeff + rate_scale_s * rate_coeff);
  out.moment_per_alpha_y_dot_Nm_s =
      Vec3(0.0, 0.0, qs_N * d_m * rate_scale_s * c.c6_yaw_per_yaw_incidence_rate(in));
  return out;
}

// ---- BodyAxisAero --------------------------------------------------------------------------

BodyAxisAero::BodyAxisAero(BodyAxisAeroConfig config)
    : AeroModel(config.name), config_(std::move(config)) {
  require_positive_length(config_.name, "reference_area_m2", config_.reference_area_m2);
  require_positive_length(config_.name, "span_m", config_.span_m);
  require_positive_length(config_.name, "chord_m", config_.chord_m);
  if (!config_.moment_reference_body_m.allFinite()) {
    throw InputError(config_.name, "moment_reference_body_m must be finite");
  }
}

AeroOutput BodyAxisAero::do_evaluate(const AeroInput& in) const {
  const BodyAxisAeroConfig& c = config_;
  const Vec3& w = in.omega_rel_body_rad_s;
  const double p_hat = w.x() * c.span_m / (2.0 * in.airspeed_m_s);
  const double q_hat = w.y() * c.chord_m / (2.0 * in.airspeed_m_s);
  const double r_hat = w.z() * c.span_m / (2.0 * in.airspeed_m_s);
  const BodyAxisCoefficients k{
      .lift = c.lift(in),
      .drag = c.drag(in),
      .side_force = c.side_force(in),
      .roll = c.roll(in) + c.clp(in) * p_hat + c.clr(in) * r_hat,
      .pitch = c.pitch(in) + c.cmq(in) * q_hat,
      .yaw = c.yaw(in) + c.cnp(in) * p_hat + c.cnr(in) * r_hat,
  };
  return body_axis_output(
      k, BodyAxisGeometry{c.reference_area_m2, c.span_m, c.chord_m, c.moment_reference_body_m}, in);
}

AeroOutput body_axis_output(const BodyAxisCoefficients& k, const BodyAxisGeometry& g,
                            const AeroInput& in) {
  const double qs_N = in.qbar_pa * g.reference_area_m2;
  const double ca = std::cos(in.alpha_rad);
  const double sa = std::sin(in.alpha_rad);
  const double cb = std::cos(in.beta_rad);
  const double sb = std::sin(in.beta_rad);
  AeroOutput out;
  out.force_body_N = qs_N * Vec3(-k.drag * ca * cb + k.lift * sa, -k.drag * sb + k.side_force,
                                 -k.drag * sa * cb - k.lift * ca);
  const Vec3 moment_ref_Nm = qs_N * Vec3(g.span_m * k.roll, g.chord_m * k.pitch, g.span_m * k.yaw);
  out.moment_cg_body_Nm =
      moment_ref_Nm + (g.moment_reference_body_m - in.cg_body_m).cross(out.force_body_N);
  return out;
}

}  // namespace simspace::vehicle
