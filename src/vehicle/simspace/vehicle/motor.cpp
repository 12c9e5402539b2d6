#include "simspace/vehicle/motor.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::vehicle {
namespace {

void require_finite_at_least(const std::string& key, const char* field, double value, double lower,
                             bool strict) {
  const bool ok = std::isfinite(value) && (strict ? value > lower : value >= lower);
  if (!ok) {
    throw InputError(key, std::string(field) + " must be finite and " + (strict ? "> " : ">= ") +
                              std::to_string(lower) + ", got " + std::to_string(value));
  }
}

void require_misalignment(const std::string& key, double xi_rad, double eta_rad) {
  if (!std::isfinite(xi_rad) || xi_rad < 0.0 || xi_rad >= 0.5 * constants::k_pi) {
    throw InputError(key,
                     "misalignment_xi_rad must be in [0, pi/2), got " + std::to_string(xi_rad));
  }
  if (!std::isfinite(eta_rad)) {
    throw InputError(key, "misalignment_eta_rad must be finite");
  }
}

void require_finite_point(const std::string& key, const Vec3& point) {
  if (!point.allFinite()) {
    throw InputError(key, "thrust_point_body_m must be finite");
  }
}

/// Integral of a 1-D table over its breakpoint range: 3-point Gauss-Legendre on each interval,
/// exact for polynomials of degree <= 5, hence for every method of the bank (step, linear,
/// Lagrange up to degree 5 and Akima's cubic are polynomials within an interval).
double integrate_over_breakpoints(const interp::Table1D& table) {
  // Nodes +-sqrt(3/5), 0 and weights 5/9, 8/9 on [-1, 1] (Abramowitz & Stegun 25.4.30).
  const double node = std::sqrt(0.6);
  const double nodes[3] = {-node, 0.0, node};
  const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const auto& bp = table.axes()[0].breakpoints;
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const double half = 0.5 * (bp[i + 1] - bp[i]);
    const double mid = 0.5 * (bp[i + 1] + bp[i]);
    for (int k = 0; k < 3; ++k) {
      sum += half * weights[k] * table(mid + half * nodes[k]);
    }
  }
  return sum;
}

/// An output with zero thrust and flow at the motor's thrust point.
MotorOutput idle_output(const Vec3& direction, const Vec3& point, bool burned_out) {
  MotorOutput out;
  out.direction_body = direction;
  out.thrust_point_body_m = point;
  out.burned_out = burned_out;
  return out;
}

}  // namespace

Vec3 thrust_direction_body(double xi_rad, double eta_rad) {
  const double s = std::sin(xi_rad);
  return {std::cos(xi_rad), s * std::cos(eta_rad), s * std::sin(eta_rad)};
}

double pressure_corrected_thrust_N(double thrust_at_design_N, double design_pressure_pa,
                                   double ambient_pressure_pa, double exit_area_m2) {
  return std::max(0.0,
                  thrust_at_design_N + (design_pressure_pa - ambient_pressure_pa) * exit_area_m2);
}

// ---- SolidMotor ----------------------------------------------------------------------------

SolidMotor::SolidMotor(SolidMotorConfig config) : config_(std::move(config)) {
  const std::string& key = config_.name;
  if (key.empty()) {
    throw InputError("motor", "a motor needs a non-empty name");
  }
  const auto& bp = config_.thrust_N_vs_time_s.axes()[0].breakpoints;
  if (bp.size() < 2) {
    throw InputError(key, "thrust_N_vs_time_s needs at least 2 breakpoints");
  }
  if (bp.front() != 0.0) {
    throw InputError(key, "thrust_N_vs_time_s must start at t = 0 (ignition), starts at " +
                              std::to_string(bp.front()));
  }
  for (double thrust_N : config_.thrust_N_vs_time_s.data()) {
    if (thrust_N < 0.0) {
      throw InputError(key, "thrust_N_vs_time_s has a negative thrust " + std::to_string(thrust_N));
    }
  }
  require_finite_at_least(key, "design_pressure_pa", config_.design_pressure_pa, 0.0, false);
  require_finite_at_least(key, "nozzle_exit_area_m2", config_.nozzle_exit_area_m2, 0.0, false);
  require_finite_at_least(key, "propellant_mass_kg", config_.propellant_mass_kg, 0.0, true);
  require_misalignment(key, config_.misalignment_xi_rad, config_.misalignment_eta_rad);
  require_finite_point(key, config_.thrust_point_body_m);

  if (!(config_.thrust_scale > 0.0) || !std::isfinite(config_.thrust_scale)) {
    throw InputError(key, "thrust_scale must be finite and > 0");
  }
  burn_time_s_ = bp.back() / config_.thrust_scale;
  total_impulse_Ns_ = integrate_over_breakpoints(config_.thrust_N_vs_time_s);
  if (!(total_impulse_Ns_ > 0.0)) {
    throw InputError(key, "thrust_N_vs_time_s has no impulse (its integral is not > 0)");
  }
  flow_per_thrust_kg_Ns_ = config_.propellant_mass_kg / total_impulse_Ns_;
  direction_body_ =
      thrust_direction_body(config_.misalignment_xi_rad, config_.misalignment_eta_rad);
}

MotorOutput SolidMotor::evaluate(double t_since_ignition_s, double ambient_pressure_pa,
                                 double propellant_left_kg) const {
  if (t_since_ignition_s < 0.0) {
    return idle_output(direction_body_, config_.thrust_point_body_m, false);
  }
  // Burning on the closed interval [0, burn time]: a step that ends on the burnout (the run
  // schedules it) evaluates the curve's last value there, so no impulse is lost at the end.
  if (t_since_ignition_s > burn_time_s_ || propellant_left_kg <= 0.0) {
    return idle_output(direction_body_, config_.thrust_point_body_m, true);
  }
  // A high-order interpolant may undershoot zero between breakpoints: neither thrust nor flow
  // may be negative.
  const double k = config_.thrust_scale;
  const double curve_N = k * std::max(0.0, config_.thrust_N_vs_time_s(k * t_since_ignition_s));
  MotorOutput out = idle_output(direction_body_, config_.thrust_point_body_m, false);
  out.thrust_N = pressure_corrected_thrust_N(curve_N, config_.design_pressure_pa,
                                             ambient_pressure_pa, config_.nozzle_exit_area_m2);
  out.mass_flow_kg_s = curve_N * flow_per_thrust_kg_Ns_;
  return out;
}

double SolidMotor::vacuum_total_impulse_Ns() const noexcept {
  return total_impulse_Ns_ +
         config_.design_pressure_pa * config_.nozzle_exit_area_m2 * burn_time_s_;
}

double SolidMotor::vacuum_isp_s() const noexcept {
  return vacuum_total_impulse_Ns() / (constants::k_g0_m_s2 * config_.propellant_mass_kg);
}

// ---- LiquidMotor ---------------------------------------------------------------------------

LiquidMotor::LiquidMotor(LiquidMotorConfig config) : config_(std::move(config)) {
  const std::string& key = config_.name;
  if (key.empty()) {
    throw InputError("motor", "a motor needs a non-empty name");
  }
  require_finite_at_least(key, "vacuum_thrust_N", config_.vacuum_thrust_N, 0.0, true);
  require_finite_at_least(key, "vacuum_isp_s", config_.vacuum_isp_s, 0.0, true);
  require_finite_at_least(key, "isp_gravity_m_s2", config_.isp_gravity_m_s2, 0.0, true);
  require_misalignment(key, config_.misalignment_xi_rad, config_.misalignment_eta_rad);
  require_finite_point(key, config_.thrust_point_body_m);
  if (config_.sea_level_thrust_N && config_.sea_level_isp_s) {
    throw InputError(key, "give sea_level_thrust_N or sea_level_isp_s, not both");
  }
  const bool has_sea_level = config_.sea_level_thrust_N || config_.sea_level_isp_s;
  if (has_sea_level) {
    require_finite_at_least(key, "sea_level_pressure_pa", config_.sea_level_pressure_pa, 0.0, true);
    if (config_.nozzle_exit_area_m2 != 0.0) {
      throw InputError(key, "nozzle_exit_area_m2 follows from the sea-level figure; give one");
    }
    double sea_level_thrust_N = 0.0;
    if (config_.sea_level_thrust_N) {
      sea_level_thrust_N = *config_.sea_level_thrust_N;
      if (!(sea_level_thrust_N > 0.0 && sea_level_thrust_N <= config_.vacuum_thrust_N)) {
        throw InputError(key, "sea_level_thrust_N must be in (0, vacuum_thrust_N], got " +
                                  std::to_string(sea_level_thrust_N));
      }
    } else {
      const double isp_sl = *config_.sea_level_isp_s;
      if (!(isp_sl > 0.0 && isp_sl <= config_.vacuum_isp_s)) {
        throw InputError(
            key, "sea_level_isp_s must be in (0, vacuum_isp_s], got " + std::to_string(isp_sl));
      }
      // Same mass flow at sea level and in vacuum: thrust scales with Isp.
      sea_level_thrust_N = config_.vacuum_thrust_N * isp_sl / config_.vacuum_isp_s;
    }
    exit_area_m2_ = (config_.vacuum_thrust_N - sea_level_thrust_N) / config_.sea_level_pressure_pa;
  } else {
    require_finite_at_least(key, "nozzle_exit_area_m2", config_.nozzle_exit_area_m2, 0.0, false);
    exit_area_m2_ = config_.nozzle_exit_area_m2;
  }
  // The scale changes the flow through the same nozzle: thrust and flow by k, A_e kept.
  if (!(config_.thrust_scale > 0.0) || !std::isfinite(config_.thrust_scale)) {
    throw InputError(key, "thrust_scale must be finite and > 0");
  }
  config_.vacuum_thrust_N *= config_.thrust_scale;
  if (config_.sea_level_thrust_N) *config_.sea_level_thrust_N *= config_.thrust_scale;
  if (config_.throttle_vs_time_s) {
    for (double throttle : config_.throttle_vs_time_s->data()) {
      if (throttle < 0.0) {
        throw InputError(key,
                         "throttle_vs_time_s has a negative throttle " + std::to_string(throttle));
      }
    }
  }
  direction_body_ =
      thrust_direction_body(config_.misalignment_xi_rad, config_.misalignment_eta_rad);
}

double LiquidMotor::full_mass_flow_kg_s() const noexcept {
  return config_.vacuum_thrust_N / (config_.isp_gravity_m_s2 * config_.vacuum_isp_s);
}

MotorOutput LiquidMotor::evaluate(double t_since_ignition_s, double ambient_pressure_pa,
                                  double propellant_left_kg) const {
  if (t_since_ignition_s < 0.0) {
    return idle_output(direction_body_, config_.thrust_point_body_m, false);
  }
  if (propellant_left_kg <= 0.0) {
    return idle_output(direction_body_, config_.thrust_point_body_m, true);
  }
  const double throttle = config_.throttle_vs_time_s
                              ? std::max(0.0, (*config_.throttle_vs_time_s)(t_since_ignition_s))
                              : 1.0;
  MotorOutput out = idle_output(direction_body_, config_.thrust_point_body_m, false);
  out.thrust_N = pressure_corrected_thrust_N(throttle * config_.vacuum_thrust_N, 0.0,
                                             ambient_pressure_pa, exit_area_m2_);
  out.mass_flow_kg_s = throttle * full_mass_flow_kg_s();
  return out;
}

// ---- Motor ---------------------------------------------------------------------------------

namespace {
std::variant<SolidMotor, LiquidMotor> make_motor(MotorConfig config) {
  if (auto* solid = std::get_if<SolidMotorConfig>(&config)) {
    return SolidMotor(std::move(*solid));
  }
  return LiquidMotor(std::move(std::get<LiquidMotorConfig>(config)));
}
}  // namespace

Motor::Motor(MotorConfig config) : impl_(make_motor(std::move(config))) {}

MotorOutput Motor::evaluate(double t_since_ignition_s, double ambient_pressure_pa,
                            double propellant_left_kg) const {
  return std::visit(
      [&](const auto& motor) {
        return motor.evaluate(t_since_ignition_s, ambient_pressure_pa, propellant_left_kg);
      },
      impl_);
}

const std::string& Motor::name() const noexcept {
  return std::visit([](const auto& motor) -> const std::string& { return motor.name(); }, impl_);
}

double Motor::vacuum_isp_s() const noexcept {
  return std::visit([](const auto& motor) { return motor.vacuum_isp_s(); }, impl_);
}

double Motor::vacuum_total_impulse_Ns(double propellant_kg) const noexcept {
  if (const SolidMotor* s = solid()) {
    return s->vacuum_total_impulse_Ns() * propellant_kg / s->config().propellant_mass_kg;
  }
  const LiquidMotor& l = std::get<LiquidMotor>(impl_);
  return l.config().isp_gravity_m_s2 * l.vacuum_isp_s() * propellant_kg;
}

}  // namespace simspace::vehicle
