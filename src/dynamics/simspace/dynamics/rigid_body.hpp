#pragma once
/// Equations of motion of a rigid body of varying mass (paper §2.5, eq. 27-29), in the form
/// used by simspace: translation integrated in the inertial frame, rotation in body axes.
///
/// The paper writes the translational equations in body axes (eq. 28 with the inertial terms
/// F_I of eq. 26); integrating r and v in ECI instead removes those terms and the Euler-angle
/// singularity of eq. 31, and gives the same motion. The attitude quaternion q_body_from_eci
/// follows math::quat_derivative. Rotation: Euler's equations with the
/// full, time-varying inertia tensor,
///     I w' = M - w x (I w) - I' w,
/// where M includes the jet-damping moment (see jet_damping_moment).
///
/// The -I' w term. For a control volume fixed in the body, d(I w)/dt = M minus the angular
/// momentum the exhaust carries out, so I w' = M - w x (I w) - I' w + M_J (W. T. Thomson,
/// "Introduction to Space Dynamics", 1961, §7.8; Ellis & McArthur 1959). I' < 0 while burning,
/// so -I' w alone speeds the body up; the jet-damping moment M_J = -mdot l_e^2 w (transverse)
/// takes the momentum out. Net of the two, the transverse moment is -mdot (l_e^2 - k^2) w with
/// k^2 = |I'| / mdot (Davis, Follin & Blitzer, "Exterior Ballistics of Rockets", 1958): damping
/// when the exit is farther from the cg than the radius of gyration of the burned mass. Some
/// simulations omit both (they integrate I w' = M - w x (I w) from forces and moments, as the
/// NESC check-case frameworks and models without mass-flow data do): then a body keeps its rate
/// rather than its angular momentum. Keeping -I' w without jet damping is the one inconsistent
/// choice. simspace keeps both by default (sim::SimulationConfig::inertia_rate_term, per-phase
/// jet_damping). The paper's eq. 28
/// (q_i' = M_i / I_i) is the special case of a principal-axis body with constant inertia and
/// no gyroscopic coupling; its M_I of eq. 26 is the gyroscopic term written for an
/// axisymmetric body.

#include <Eigen/Dense>

#include "simspace/math/types.hpp"

namespace simspace::dynamics {

// Each equation is a template on the scalar type T (double, or an automatic-differentiation
// scalar for exact derivatives), with a double overload for the flight's blocks.

/// Inertial acceleration [m/s^2] in ECI from the non-gravitational force in body axes [N],
/// the mass [kg] and the gravitational acceleration in ECI [m/s^2].
template <typename T>
Vec3T<T> translational_acceleration_eci(const Mat3T<T>& dcm_eci_from_body,
                                        const Vec3T<T>& force_body_n, const T& mass_kg,
                                        const Vec3T<T>& gravity_eci_m_s2) {
  return dcm_eci_from_body * force_body_n / mass_kg + gravity_eci_m_s2;
}
inline Vec3 translational_acceleration_eci(const Mat3& dcm_eci_from_body, const Vec3& force_body_n,
                                           double mass_kg, const Vec3& gravity_eci_m_s2) {
  return translational_acceleration_eci<double>(dcm_eci_from_body, force_body_n, mass_kg,
                                                gravity_eci_m_s2);
}

/// The solution x of a x = b for a symmetric 3x3 matrix a (the inertia tensor: symmetric
/// positive definite), by the adjugate over the determinant: 40 flops and no pivoting, exact
/// to rounding for the well-conditioned tensors of rigid bodies (condition numbers below ~1e6
/// lose at most ~1e-10 relative).
template <typename T>
Vec3T<T> solve_symmetric_3x3(const Mat3T<T>& a, const Vec3T<T>& b) {
  // The cofactors of a symmetric matrix (the adjugate is symmetric too).
  const T c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2);
  const T c01 = a(0, 2) * a(1, 2) - a(0, 1) * a(2, 2);
  const T c02 = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
  const T c11 = a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2);
  const T c12 = a(0, 1) * a(0, 2) - a(0, 0) * a(1, 2);
  const T c22 = a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1);
  const T det = a(0, 0) * c00 + a(0, 1) * c01 + a(0, 2) * c02;
  return Vec3T<T>(c00 * b.x() + c01 * b.y() + c02 * b.z(),
                  c01 * b.x() + c11 * b.y() + c12 * b.z(),
                  c02 * b.x() + c12 * b.y() + c22 * b.z()) /
         det;
}
Vec3 solve_symmetric_3x3(const Mat3& a, const Vec3& b);

/// Angular acceleration [rad/s^2] in body axes: I^-1 (M - w x (I w) - I' w); pass a zero
/// inertia_rate for I w' = M - w x (I w).
/// inertia and its rate about the centre of mass in body axes [kg m^2, kg m^2/s]; omega is
/// the body's rate relative to inertial space in body axes [rad/s]; moment about the centre
/// of mass in body axes [N m].
template <typename T>
Vec3T<T> angular_acceleration_body(const Mat3T<T>& inertia_kg_m2, const Mat3T<T>& inertia_rate_kg_m2_s,
                                   const Vec3T<T>& omega_body_rad_s, const Vec3T<T>& moment_body_nm) {
  const Vec3T<T> rhs = moment_body_nm - omega_body_rad_s.cross(inertia_kg_m2 * omega_body_rad_s) -
                       inertia_rate_kg_m2_s * omega_body_rad_s;
  return solve_symmetric_3x3<T>(inertia_kg_m2, rhs);
}
Vec3 angular_acceleration_body(const Mat3& inertia_kg_m2, const Mat3& inertia_rate_kg_m2_s,
                               const Vec3& omega_body_rad_s, const Vec3& moment_body_nm);

/// Jet-damping moment [N m] (paper eq. 26, M_J): the exhaust leaving the nozzle exit at
/// r_exit (from the centre of mass, body axes [m]) carries angular momentum away,
///     M_J = -mdot_out r_e x (w x r_e),
/// with mdot_out >= 0 the propellant mass flow [kg/s]. For an exit on the axis at distance l
/// this is -mdot l^2 (0, q, r): the paper's -mdot C_g^2 q_i. Reference: W. T. Thomson,
/// "Introduction to Space Dynamics", 1961, §7.8; F. J. Regan, "Re-entry Vehicle Dynamics".
template <typename T>
Vec3T<T> jet_damping_moment(const T& mdot_out_kg_s, const Vec3T<T>& r_exit_from_cg_body_m,
                            const Vec3T<T>& omega_body_rad_s) {
  return -mdot_out_kg_s * r_exit_from_cg_body_m.cross(omega_body_rad_s.cross(r_exit_from_cg_body_m));
}
Vec3 jet_damping_moment(double mdot_out_kg_s, const Vec3& r_exit_from_cg_body_m,
                        const Vec3& omega_body_rad_s);

/// Coriolis (jet-damping) force [N] of the exhaust flowing aft inside a rotating body
/// (paper eq. 26, F_J): F_J = -2 mdot_out w x r_e. Reference: Thomson 1961, §7.8.
template <typename T>
Vec3T<T> jet_damping_force(const T& mdot_out_kg_s, const Vec3T<T>& r_exit_from_cg_body_m,
                           const Vec3T<T>& omega_body_rad_s) {
  return -2.0 * mdot_out_kg_s * omega_body_rad_s.cross(r_exit_from_cg_body_m);
}
Vec3 jet_damping_force(double mdot_out_kg_s, const Vec3& r_exit_from_cg_body_m,
                       const Vec3& omega_body_rad_s);

}  // namespace simspace::dynamics
