#pragma once
/// The flight condition an aerodynamic model reads and the force and moment it returns
/// (paper §2.1-2.2: eq. 3, 10-12, 15). Body axes: x forward along the vehicle axis, y right,
/// z down (docs/conventions.md).

#include "simspace/math/types.hpp"

namespace simspace::vehicle {

/// Flight condition relative to the air mass. Angles follow docs/conventions.md:
/// alpha = atan2(w, u), beta = asin(v / V), alpha_p = atan2(w, u), alpha_y = atan2(v, u) (eq.
/// 11), alpha_total = atan(sqrt(v^2 + w^2) / u) (eq. 12), for the air-relative velocity
/// (u, v, w) in body axes.
struct AeroInput {
  double mach = 0.0;             ///< Mach number U_R / a [-], >= 0
  double alpha_rad = 0.0;        ///< angle of attack [rad]
  double beta_rad = 0.0;         ///< sideslip [rad], positive with the wind in the right ear
  double alpha_p_rad = 0.0;      ///< pitch incidence of eq. 11 [rad]
  double alpha_y_rad = 0.0;      ///< yaw incidence of eq. 11 [rad]
  double alpha_total_rad = 0.0;  ///< total incidence of eq. 12 [rad], in [0, pi]
  double qbar_pa = 0.0;          ///< dynamic pressure rho U_R^2 / 2 [Pa], >= 0
  double airspeed_m_s = 0.0;     ///< U_R of eq. 10 [m/s], >= 0
  /// Body rates relative to the air (eq. 3: inertial rates minus the earth's rotation, in
  /// body axes) [rad/s].
  Vec3 omega_rel_body_rad_s = Vec3::Zero();
  double alpha_dot_rad_s = 0.0;    ///< d(alpha)/dt = d(alpha_p)/dt [rad/s] (eq. 15)
  double alpha_y_dot_rad_s = 0.0;  ///< d(alpha_y)/dt [rad/s] (eq. 15)
  double beta_dot_rad_s = 0.0;     ///< d(beta)/dt [rad/s]
  Vec3 cg_body_m = Vec3::Zero();  ///< current centre of gravity, body axes [m]
  double altitude_m = 0.0;        ///< geometric altitude [m]
};

/// Aerodynamic force and its moment about the centre of gravity, body axes.
///
/// Models are linear in the incidence rates (alpha_dot, alpha_y_dot, beta_dot), which enter
/// the moment only: moment(rates) = moment(0) + the sensitivities below times the rates. A
/// flight computes the force first, then the rates from the acceleration it causes
/// (dynamics::incidence_rates), then the moment, without an algebraic loop.
struct AeroOutput {
  Vec3 force_body_N = Vec3::Zero();       ///< [N]
  Vec3 moment_cg_body_Nm = Vec3::Zero();  ///< about AeroInput::cg_body_m [N m]
  Vec3 moment_per_alpha_dot_Nm_s = Vec3::Zero();    ///< d(moment)/d(alpha_dot) [N m s]
  Vec3 moment_per_alpha_y_dot_Nm_s = Vec3::Zero();  ///< d(moment)/d(alpha_y_dot) [N m s]
  Vec3 moment_per_beta_dot_Nm_s = Vec3::Zero();     ///< d(moment)/d(beta_dot) [N m s]
};

}  // namespace simspace::vehicle
