#pragma once
/// Rotations: direction-cosine matrices (DCM), Euler sequences, quaternions and their kinematics.
///
/// Conventions (used throughout simspace):
/// - A DCM `C_b_from_a`, built by functions named `dcm_<b>_from_<a>`, maps the components of a
///   vector in frame a to its components in frame b: v_b = C_b_from_a * v_a. Composition reads
///   right to left: C_c_from_a = C_c_from_b * C_b_from_a; the inverse is the transpose.
/// - Elementary rotations rot_x/rot_y/rot_z(angle) are passive: the DCM C_b_from_a of a frame b
///   obtained by turning frame a by +angle (right-hand rule) about that axis.
/// - A quaternion `q_b_from_a` (Eigen's Hamilton convention, w + xi + yj + zk, ij = k) is the
///   one whose Eigen rotation matrix equals the DCM: q.toRotationMatrix() == C_b_from_a, so
///   v_b = q * v_a * q^-1 (Eigen's `q * v_a`) and q_c_from_a = q_c_from_b * q_b_from_a, exactly
///   like the DCMs. Frame b turned by +angle about unit axis u from a gives
///   q_b_from_a = (cos(angle/2), -sin(angle/2) u). Functions returning a quaternion return the
///   representative with w >= 0.
/// - Angular velocity `omega_b` is the rate of frame b relative to frame a, in b components
///   (body rates p, q, r for b = body). Then dC_b_from_a/dt = -skew(omega_b) * C_b_from_a.

#include <string_view>

#include "simspace/math/types.hpp"

namespace simspace::math {

/// The cross-product matrix: skew(v) * w == v.cross(w). Any units.
Mat3 skew(const Vec3& v);

/// Passive elementary rotation about x by angle_rad (any real):
/// [[1, 0, 0], [0, c, s], [0, -s, c]].
Mat3 rot_x(double angle_rad);
/// Passive elementary rotation about y by angle_rad: [[c, 0, -s], [0, 1, 0], [s, 0, c]].
Mat3 rot_y(double angle_rad);
/// Passive elementary rotation about z by angle_rad: [[c, s, 0], [-s, c, 0], [0, 0, 1]].
Mat3 rot_z(double angle_rad);
/// Passive elementary rotation about axis 0 (x), 1 (y) or 2 (z); throws InputError otherwise.
Mat3 rot_axis(int axis, double angle_rad);

/// The 12 Euler sequences, named by the axes in the order the rotations are applied. For
/// sequence "ijk" with angles (a1, a2, a3): C_b_from_a = rot_k(a3) * rot_j(a2) * rot_i(a1).
/// zyx is the aerospace 3-2-1 sequence NED -> body: yaw psi, pitch theta, roll phi.
/// The first six are Tait-Bryan (three distinct axes), the last six proper Euler (i j i).
enum class EulerSequence { xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz };

/// Lower-case name of a sequence ("zyx").
std::string_view to_string(EulerSequence seq);
/// Parses "zyx" or "321" style names (case-insensitive letters or digits 1-3); throws
/// InputError(key, ...) listing the accepted names when the text is none of the 12.
EulerSequence euler_sequence_from_string(std::string_view text, const std::string& key);

/// DCM C_b_from_a of an Euler sequence; angles_rad = (a1, a2, a3) in order of application.
Mat3 dcm_from_euler(EulerSequence seq, const Vec3& angles_rad);

/// Euler angles (a1, a2, a3) [rad] of a DCM (assumed orthonormal, det +1).
/// Ranges: a1, a3 in [-pi, pi]; a2 in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler).
/// Gimbal lock (|cos a2| < 1e-12 for Tait-Bryan, |sin a2| < 1e-12 for proper Euler), where only
/// a1 +- a3 is defined: a3 is set to 0 and the whole rotation about the locked axis is put in
/// a1. In every case dcm_from_euler(seq, result) reproduces the DCM to rounding: a3 is
/// computed from what is left after removing the a1 and a2 rotations.
Vec3 euler_from_dcm(EulerSequence seq, const Mat3& dcm);

/// C_body_from_ned = rot_x(roll) * rot_y(pitch) * rot_z(yaw) (3-2-1 sequence), radians.
Mat3 dcm_from_euler321(double yaw_rad, double pitch_rad, double roll_rad);
/// The sine and cosine of an angle, for the rotations built without a trigonometric call.
struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
};
/// The same 3-2-1 DCM from the angles' sines and cosines:
///     [ cp cy,             cp sy,             -sp   ]
///     [ sr sp cy - cr sy,  sr sp sy + cr cy,  sr cp ]
///     [ cr sp cy + sr sy,  cr sp sy - sr cy,  cr cp ].
Mat3 dcm_from_euler321(const SinCos& yaw, const SinCos& pitch, const SinCos& roll);
/// (yaw, pitch, roll) [rad] of a 3-2-1 DCM; yaw, roll in [-pi, pi], pitch in [-pi/2, pi/2].
/// At pitch = +-90 deg, roll = 0 and yaw carries the rotation (see euler_from_dcm).
Vec3 euler321_from_dcm(const Mat3& dcm);

/// The unit quaternion q_b_from_a of a DCM C_b_from_a (Shepperd 1978, J. Guidance Control 1(3):
/// the largest of w^2, x^2, y^2, z^2 is taken from the diagonal, the other three components from
/// off-diagonal sums, so no division by a small number). Returned with w >= 0.
Quat quat_from_dcm(const Mat3& dcm);
/// The DCM C_b_from_a of q_b_from_a; q need not be unit (it is scaled by 1/|q|^2) but not zero.
Mat3 dcm_from_quat(const Quat& q);

/// Matrix B(angles) with omega_b = B * d(angles)/dt for the sequence (body rates from Euler
/// angle rates). omega_b = a1' rot_3(a3) rot_2(a2) e_1 + a2' rot_3(a3) e_2 + a3' e_3.
Mat3 body_rates_matrix(EulerSequence seq, const Vec3& angles_rad);
/// Body rates omega_b [rad/s] from Euler angle rates [rad/s].
Vec3 body_rates_from_euler_rates(EulerSequence seq, const Vec3& angles_rad,
                                 const Vec3& euler_rates_rad_s);
/// Euler angle rates [rad/s] from body rates omega_b [rad/s]. Singular at gimbal lock
/// (det B = +-cos a2 or +-sin a2): throws NumericalError when |det B| < 1e-12.
///
/// SIMSPACE II eq. 31 is this relation for the 2-3-1 (yzx) sequence with theta the first
/// (pitch), psi the second (yaw) and phi the third (roll) angle. As printed, its theta' line is
/// garbled; derived here it reads theta' = (q2 cos phi - q3 sin phi) / cos psi (the phi' and
/// psi' lines are right). simspace integrates a quaternion instead, so this is for output.
Vec3 euler_rates_from_body_rates(EulerSequence seq, const Vec3& angles_rad,
                                 const Vec3& omega_b_rad_s);

/// 3-2-1 rates (yaw', pitch', roll') [rad/s] from body rates (p, q, r) [rad/s], closed form:
/// roll' = p + (q sin roll + r cos roll) tan pitch, pitch' = q cos roll - r sin roll,
/// yaw' = (q sin roll + r cos roll) / cos pitch. Throws NumericalError if |cos pitch| < 1e-12.
Vec3 euler321_rates_from_body_rates(const Vec3& yaw_pitch_roll_rad, const Vec3& omega_b_rad_s);
/// Body rates (p, q, r) [rad/s] from 3-2-1 rates (yaw', pitch', roll') [rad/s]:
/// p = roll' - yaw' sin pitch, q = pitch' cos roll + yaw' cos pitch sin roll,
/// r = -pitch' sin roll + yaw' cos pitch cos roll.
Vec3 body_rates_from_euler321_rates(const Vec3& yaw_pitch_roll_rad,
                                    const Vec3& euler321_rates_rad_s);

/// Time derivative of q_b_from_a for frame b turning at omega_b (rad/s, b relative to a, in b
/// components): dq/dt = -1/2 (0, omega_b) * q, Hamilton product. This is the quaternion form of
/// dC/dt = -skew(omega_b) C. The result is not a rotation: its components are rates [1/s].
Quat quat_derivative(const Quat& q_b_from_a, const Vec3& omega_b_rad_s);

}  // namespace simspace::math
