#pragma once
/// Rocket motors (paper §2.4): solid motors driven by a thrust-time curve with mass flow
/// proportional to thrust (eq. 18), liquid engines with constant vacuum specific impulse and an
/// optional throttle schedule, the ambient-pressure correction of eq. 25 and the thrust
/// misalignment angles of eq. 26. Each motor is an immutable model: the time since ignition,
/// the ambient pressure and the propellant left are passed in.

#include <optional>
#include <string>
#include <variant>

#include "simspace/core/constants.hpp"
#include "simspace/math/interp/table.hpp"
#include "simspace/math/types.hpp"

namespace simspace::vehicle {

/// A solid rocket motor.
struct SolidMotorConfig {
  std::string name;  ///< unique motor name, used as the key of its errors
  /// Thrust [N] at the design ambient pressure versus time since ignition [s]; the first
  /// breakpoint must be 0, the last is the burn time; values >= 0; at least 2 breakpoints.
  interp::Table1D thrust_N_vs_time_s;
  /// Ambient pressure [Pa] at which the curve was measured (0: the curve is vacuum thrust).
  double design_pressure_pa = 0.0;
  double nozzle_exit_area_m2 = 0.0;  ///< nozzle exit area A_e of eq. 25 [m^2], >= 0
  double propellant_mass_kg = 0.0;   ///< propellant burned over the curve [kg], > 0
  /// Angle between the thrust vector and the body x axis, xi of eq. 26 [rad], in [0, pi/2).
  double misalignment_xi_rad = 0.0;
  /// Angle from the body y axis of the thrust's projection on the y-z plane, eta of eq. 26
  /// [rad], positive toward +z.
  double misalignment_eta_rad = 0.0;
  Vec3 thrust_point_body_m = Vec3::Zero();  ///< where the thrust acts, body axes [m]
  /// Thrust and flow multiplier k > 0 at the same total impulse: T(t) = k T_curve(k t), the
  /// burn lasting t_burn / k (a dispersion of the burn rate, e.g. with grain temperature).
  double thrust_scale = 1.0;
};

/// A liquid rocket engine with constant vacuum specific impulse.
struct LiquidMotorConfig {
  std::string name;              ///< unique motor name, used as the key of its errors
  double vacuum_thrust_N = 0.0;  ///< full-throttle vacuum thrust T_vac [N], > 0
  double vacuum_isp_s = 0.0;     ///< vacuum specific impulse [s], > 0
  /// Full-throttle thrust at sea_level_pressure_pa [N], 0 < T_sl <= T_vac; gives the exit area
  /// A_e = (T_vac - T_sl) / p_sl. At most one of sea_level_thrust_N and sea_level_isp_s.
  std::optional<double> sea_level_thrust_N;
  /// Specific impulse at sea_level_pressure_pa [s], 0 < Isp_sl <= Isp_vac; the mass flow being
  /// the same, T_sl = T_vac Isp_sl / Isp_vac.
  std::optional<double> sea_level_isp_s;
  /// Nozzle exit area [m^2] when neither sea-level figure is given (0: no pressure loss).
  double nozzle_exit_area_m2 = 0.0;
  /// Ambient pressure the sea-level figures refer to [Pa] (US76 sea level by default).
  double sea_level_pressure_pa = constants::us76::k_p0_pa;
  /// Throttle [-] (fraction of full thrust and flow, >= 0) versus time since ignition [s];
  /// none means full throttle. Its axis extrapolation policy applies beyond its range.
  std::optional<interp::Table1D> throttle_vs_time_s;
  /// Name of the stage whose tank the engine draws from; empty means its own stage.
  std::string tank;
  double misalignment_xi_rad = 0.0;         ///< as SolidMotorConfig::misalignment_xi_rad
  double misalignment_eta_rad = 0.0;        ///< as SolidMotorConfig::misalignment_eta_rad
  Vec3 thrust_point_body_m = Vec3::Zero();  ///< where the thrust acts, body axes [m]
  /// Gravity constant in mdot = T / (g Isp) [m/s^2]; standard g0 by default (the NESC
  /// two-stage model, twostage_prop.dml, uses 9.8066).
  double isp_gravity_m_s2 = constants::k_g0_m_s2;
  /// Thrust and flow multiplier k > 0 at the same specific impulse (vacuum and sea-level
  /// thrust times k; the constructor applies it to vacuum_thrust_N and sea_level_thrust_N).
  double thrust_scale = 1.0;
};

/// What a motor delivers at one instant.
struct MotorOutput {
  double thrust_N = 0.0;                    ///< thrust magnitude [N], >= 0
  Vec3 direction_body = Vec3::UnitX();      ///< unit thrust direction, body axes (eq. 26)
  Vec3 thrust_point_body_m = Vec3::Zero();  ///< point of application, body axes [m]
  double mass_flow_kg_s = 0.0;              ///< propellant consumption rate [kg/s], >= 0
  bool burned_out = false;                  ///< curve ended or propellant exhausted
};

/// Unit thrust direction in body axes from the misalignment angles of eq. 26:
/// (cos xi, sin xi cos eta, sin xi sin eta).
Vec3 thrust_direction_body(double xi_rad, double eta_rad);

/// Thrust corrected from the design ambient pressure to the actual one (eq. 25), clamped at 0
/// [N]. The paper prints T = T_av + (P_a - P_des) A_e; the momentum balance of the nozzle,
/// T = mdot v_e + (p_e - p_a) A_e, shows that a higher ambient pressure lowers the thrust, so
/// the consistent form is T = T_des + (P_des - P_a) A_e.
double pressure_corrected_thrust_N(double thrust_at_design_N, double design_pressure_pa,
                                   double ambient_pressure_pa, double exit_area_m2);

/// A solid motor: thrust from the curve corrected by eq. 25; mass flow proportional to the
/// curve thrust, mdot = T_curve(t) m_p / I_total (eq. 18 in rate form), with I_total the
/// integral of the curve, exact for the table's interpolation method (3-point Gauss-Legendre
/// per interval integrates every method of the bank, at most degree 5 per interval, exactly).
class SolidMotor {
 public:
  /// Validates `config` (InputError keyed by the motor name).
  explicit SolidMotor(SolidMotorConfig config);

  /// Output at `t_since_ignition_s` [s], ambient pressure [Pa] and propellant left [kg].
  /// Before ignition (t < 0) and after burn-out, thrust and flow are zero.
  MotorOutput evaluate(double t_since_ignition_s, double ambient_pressure_pa,
                       double propellant_left_kg) const;

  const std::string& name() const noexcept { return config_.name; }    ///< motor name
  const SolidMotorConfig& config() const noexcept { return config_; }  ///< the input
  /// Last curve breakpoint divided by thrust_scale [s].
  double burn_time_s() const noexcept { return burn_time_s_; }
  /// Mission time of the burnout of a motor ignited at `ignition_time_s` [s]. The one
  /// expression for it: the run schedules the burnout there and the flight caps the time since
  /// ignition up to it, and both must round alike.
  double burnout_time_s(double ignition_time_s) const noexcept {
    return ignition_time_s + burn_time_s_;
  }
  /// Integral of the curve (impulse at the design pressure) [N s].
  double design_total_impulse_Ns() const noexcept { return total_impulse_Ns_; }
  /// Vacuum impulse I_total + P_des A_e t_burn [N s].
  double vacuum_total_impulse_Ns() const noexcept;
  /// Mean vacuum specific impulse I_vac / (g0 m_p) [s] (the Tsiolkovsky figure).
  double vacuum_isp_s() const noexcept;

 private:
  SolidMotorConfig config_;
  double burn_time_s_ = 0.0;
  double total_impulse_Ns_ = 0.0;
  double flow_per_thrust_kg_Ns_ = 0.0;  // m_p / I_total
  Vec3 direction_body_ = Vec3::UnitX();
};

/// A liquid engine: mdot = throttle T_vac / (g Isp_vac) and T = throttle T_vac - P_a A_e
/// (eq. 25 with a vacuum design pressure; the pressure term does not scale with throttle).
class LiquidMotor {
 public:
  /// Validates `config` (InputError keyed by the motor name) and derives the exit area.
  explicit LiquidMotor(LiquidMotorConfig config);

  /// Output at `t_since_ignition_s` [s], ambient pressure [Pa] and propellant left in its
  /// tank [kg]. Before ignition (t < 0) and once the tank is empty, thrust and flow are zero.
  MotorOutput evaluate(double t_since_ignition_s, double ambient_pressure_pa,
                       double propellant_left_kg) const;

  const std::string& name() const noexcept { return config_.name; }      ///< motor name
  const LiquidMotorConfig& config() const noexcept { return config_; }   ///< the input
  double exit_area_m2() const noexcept { return exit_area_m2_; }         ///< A_e used by eq. 25
  double vacuum_isp_s() const noexcept { return config_.vacuum_isp_s; }  ///< [s]
  /// Full-throttle mass flow T_vac / (g Isp_vac) [kg/s].
  double full_mass_flow_kg_s() const noexcept;

 private:
  LiquidMotorConfig config_;
  double exit_area_m2_ = 0.0;
  Vec3 direction_body_ = Vec3::UnitX();
};

/// A motor configuration of either kind.
using MotorConfig = std::variant<SolidMotorConfig, LiquidMotorConfig>;

/// Any motor, solid or liquid, behind one interface.
class Motor {
 public:
  /// Builds a solid or liquid motor from `config` (validated by its constructor).
  explicit Motor(MotorConfig config);

  /// See SolidMotor::evaluate and LiquidMotor::evaluate.
  MotorOutput evaluate(double t_since_ignition_s, double ambient_pressure_pa,
                       double propellant_left_kg) const;

  const std::string& name() const noexcept;  ///< motor name
  bool is_solid() const noexcept { return std::holds_alternative<SolidMotor>(impl_); }
  /// The solid motor, or nullptr for a liquid one.
  const SolidMotor* solid() const noexcept { return std::get_if<SolidMotor>(&impl_); }
  /// The liquid motor, or nullptr for a solid one.
  const LiquidMotor* liquid() const noexcept { return std::get_if<LiquidMotor>(&impl_); }
  /// Vacuum specific impulse [s] (the mean over the burn for a solid motor).
  double vacuum_isp_s() const noexcept;
  /// Vacuum impulse delivered by burning `propellant_kg` [N s]: g Isp_vac m for a liquid
  /// engine (g its isp_gravity_m_s2); for a solid motor its vacuum total impulse scaled by
  /// propellant_kg / propellant_mass_kg (exactly the total impulse for its own propellant).
  double vacuum_total_impulse_Ns(double propellant_kg) const noexcept;

 private:
  std::variant<SolidMotor, LiquidMotor> impl_;
};

}  // namespace simspace::vehicle
