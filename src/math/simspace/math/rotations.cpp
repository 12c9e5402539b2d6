#include "simspace/math/rotations.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include "simspace/core/error.hpp"

namespace simspace::math {
namespace {

/// Below this, cos a2 (Tait-Bryan) or sin a2 (proper Euler) is treated as gimbal lock. At
/// 1e-12 the first and third angles computed the ordinary way would carry errors ~ eps / 1e-12
/// = 2e-4 rad; below it only their sum or difference means anything.
constexpr double k_gimbal_lock = 1e-12;

struct SequenceAxes {
  std::array<int, 3> axis;  // axes of the 1st, 2nd, 3rd rotation
  bool proper;              // proper Euler (i j i) rather than Tait-Bryan (i j k)
};

struct SequenceInfo {
  EulerSequence seq;
  std::string_view name;
  std::string_view digits;
};

constexpr std::array<SequenceInfo, 12> k_sequences{{
    {EulerSequence::xyz, "xyz", "123"},
    {EulerSequence::xzy, "xzy", "132"},
    {EulerSequence::yxz, "yxz", "213"},
    {EulerSequence::yzx, "yzx", "231"},
    {EulerSequence::zxy, "zxy", "312"},
    {EulerSequence::zyx, "zyx", "321"},
    {EulerSequence::xyx, "xyx", "121"},
    {EulerSequence::xzx, "xzx", "131"},
    {EulerSequence::yxy, "yxy", "212"},
    {EulerSequence::yzy, "yzy", "232"},
    {EulerSequence::zxz, "zxz", "313"},
    {EulerSequence::zyz, "zyz", "323"},
}};

SequenceAxes axes_of(EulerSequence seq) {
  const std::string_view digits = k_sequences[static_cast<std::size_t>(seq)].digits;
  const SequenceAxes out{{digits[0] - '1', digits[1] - '1', digits[2] - '1'},
                         digits[0] == digits[2]};
  return out;
}

/// The unit vector along axis 0, 1 or 2.
Vec3 unit(int axis) {
  return Vec3::Unit(axis);
}

/// Angle of the rotation left in `rest`, known to be an elementary passive rotation about
/// `axis`: for rot_m(t), element (n, p) = sin t and (n, n) = cos t with n, p the next axes.
double elementary_angle(const Mat3& rest, int axis) {
  const int n = (axis + 1) % 3;
  const int p = (axis + 2) % 3;
  return std::atan2(rest(n, p), rest(n, n));
}

}  // namespace

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

namespace {

SinCos sin_cos(double angle_rad) {
  return {std::sin(angle_rad), std::cos(angle_rad)};
}

}  // namespace

Mat3 rot_x(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c;
  return m;
}

Mat3 rot_y(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Mat3 m;
  m << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return m;
}

Mat3 rot_z(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Mat3 m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

Mat3 rot_axis(int axis, double angle_rad) {
  switch (axis) {
    case 0:
      return rot_x(angle_rad);
    case 1:
      return rot_y(angle_rad);
    case 2:
      return rot_z(angle_rad);
    default:
      throw InputError("axis", "expected 0 (x), 1 (y) or 2 (z), got " + std::to_string(axis));
  }
}

std::string_view to_string(EulerSequence seq) {
  return k_sequences[static_cast<std::size_t>(seq)].name;
}

EulerSequence euler_sequence_from_string(std::string_view text, const std::string& key) {
  std::string lower(text);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const SequenceInfo& info : k_sequences) {
    if (lower == info.name || lower == info.digits) return info.seq;
  }
  std::string accepted;
  for (const SequenceInfo& info : k_sequences) {
    accepted += std::string(accepted.empty() ? "" : ", ") + std::string(info.name);
  }
  throw InputError(key, "unknown Euler sequence '" + std::string(text) + "', expected one of " +
                            accepted + " (or the digits, e.g. 321)");
}

Mat3 dcm_from_euler(EulerSequence seq, const Vec3& angles_rad) {
  if (seq == EulerSequence::zyx) {  // the common 3-2-1: its closed form, no matrix products
    return dcm_from_euler321(sin_cos(angles_rad[0]), sin_cos(angles_rad[1]),
                             sin_cos(angles_rad[2]));
  }
  const SequenceAxes s = axes_of(seq);
  return rot_axis(s.axis[2], angles_rad[2]) * rot_axis(s.axis[1], angles_rad[1]) *
         rot_axis(s.axis[0], angles_rad[0]);
}

Vec3 euler_from_dcm(EulerSequence seq, const Mat3& dcm) {
  // Work with the active form R = C^T = A_i(a1) A_j(a2) A_k(a3), A_m(t) = rot_m(-t).
  // i, j: first two axes; k: the remaining axis; e = +1 when (i, j, k) is cyclic.
  const SequenceAxes s = axes_of(seq);
  const int i = s.axis[0];
  const int j = s.axis[1];
  const int k = 3 - i - j;
  const double e = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const Mat3 r = dcm.transpose();

  double a1 = 0.0;
  double a2 = 0.0;
  double lock = 0.0;  // cos a2 (Tait-Bryan) or sin a2 (proper), >= 0
  if (s.proper) {
    // R(i,i) = cos a2; R(j,i) = sin a1 sin a2, R(k,i) = -e cos a1 sin a2.
    lock = std::hypot(r(i, j), r(i, k));
    a2 = std::atan2(lock, r(i, i));
    if (lock >= k_gimbal_lock) a1 = std::atan2(r(j, i), -e * r(k, i));
  } else {
    // R(i,k) = e sin a2; R(j,k) = -e sin a1 cos a2, R(k,k) = cos a1 cos a2.
    lock = std::hypot(r(i, i), r(i, j));
    a2 = std::atan2(e * r(i, k), lock);
    if (lock >= k_gimbal_lock) a1 = std::atan2(-e * r(j, k), r(k, k));
  }
  if (lock < k_gimbal_lock) {
    // With a3 = 0, R e_j = A_i(a1) A_j(a2) e_j = A_i(a1) e_j = cos a1 e_j + e sin a1 e_k.
    a1 = std::atan2(e * r(k, j), r(j, j));
  }
  // a3 from what is left: rot_3(a3) = C * rot_1(a1)^T * rot_2(a2)^T.
  const Mat3 rest = dcm * rot_axis(i, a1).transpose() * rot_axis(j, a2).transpose();
  const double a3 = elementary_angle(rest, s.axis[2]);
  return {a1, a2, a3};
}

Mat3 dcm_from_euler321(double yaw_rad, double pitch_rad, double roll_rad) {
  return dcm_from_euler321(sin_cos(yaw_rad), sin_cos(pitch_rad), sin_cos(roll_rad));
}

Mat3 dcm_from_euler321(const SinCos& y, const SinCos& p, const SinCos& r) {
  Mat3 m;
  m << p.cos * y.cos, p.cos * y.sin, -p.sin,                                  //
      r.sin * p.sin * y.cos - r.cos * y.sin, r.sin * p.sin * y.sin + r.cos * y.cos,
      r.sin * p.cos,  //
      r.cos * p.sin * y.cos + r.sin * y.sin, r.cos * p.sin * y.sin - r.sin * y.cos,
      r.cos * p.cos;
  return m;
}

Vec3 euler321_from_dcm(const Mat3& dcm) {
  return euler_from_dcm(EulerSequence::zyx, dcm);
}

Quat quat_from_dcm(const Mat3& dcm) {
  // With R = C (Eigen's active matrix of q): 4w^2 = 1 + tr, 4x^2 = 1 + 2 R00 - tr, etc.
  const Mat3& r = dcm;
  const double tr = r.trace();
  const std::array<double, 4> four_sq{1.0 + tr, 1.0 + 2.0 * r(0, 0) - tr, 1.0 + 2.0 * r(1, 1) - tr,
                                      1.0 + 2.0 * r(2, 2) - tr};
  int big = 0;
  for (int n = 1; n < 4; ++n) {
    if (four_sq[static_cast<std::size_t>(n)] > four_sq[static_cast<std::size_t>(big)]) big = n;
  }
  // 4 w x = R21 - R12, 4 w y = R02 - R20, 4 w z = R10 - R01,
  // 4 x y = R01 + R10, 4 x z = R02 + R20, 4 y z = R12 + R21.
  const double wx = r(2, 1) - r(1, 2);
  const double wy = r(0, 2) - r(2, 0);
  const double wz = r(1, 0) - r(0, 1);
  const double xy = r(0, 1) + r(1, 0);
  const double xz = r(0, 2) + r(2, 0);
  const double yz = r(1, 2) + r(2, 1);
  const double twice = std::sqrt(four_sq[static_cast<std::size_t>(big)]);  // 2 |component|
  const double inv = 1.0 / (2.0 * twice);                                  // 1 / (4 |component|)
  Quat q;
  switch (big) {
    case 0:
      q = Quat(0.5 * twice, wx * inv, wy * inv, wz * inv);
      break;
    case 1:
      q = Quat(wx * inv, 0.5 * twice, xy * inv, xz * inv);
      break;
    case 2:
      q = Quat(wy * inv, xy * inv, 0.5 * twice, yz * inv);
      break;
    default:
      q = Quat(wz * inv, xz * inv, yz * inv, 0.5 * twice);
      break;
  }
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Mat3 dcm_from_quat(const Quat& q) {
  const double w = q.w();
  const double x = q.x();
  const double y = q.y();
  const double z = q.z();
  const double s = 2.0 / q.squaredNorm();
  Mat3 m;
  m << 1.0 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y),  //
      s * (x * y + w * z), 1.0 - s * (x * x + z * z), s * (y * z - w * x),   //
      s * (x * z - w * y), s * (y * z + w * x), 1.0 - s * (x * x + y * y);
  return m;
}

Mat3 body_rates_matrix(EulerSequence seq, const Vec3& angles_rad) {
  const SequenceAxes s = axes_of(seq);
  const Mat3 third = rot_axis(s.axis[2], angles_rad[2]);
  Mat3 b;
  b.col(0) = third * (rot_axis(s.axis[1], angles_rad[1]) * unit(s.axis[0]));
  b.col(1) = third * unit(s.axis[1]);
  b.col(2) = unit(s.axis[2]);
  return b;
}

Vec3 body_rates_from_euler_rates(EulerSequence seq, const Vec3& angles_rad,
                                 const Vec3& euler_rates_rad_s) {
  return body_rates_matrix(seq, angles_rad) * euler_rates_rad_s;
}

Vec3 euler_rates_from_body_rates(EulerSequence seq, const Vec3& angles_rad,
                                 const Vec3& omega_b_rad_s) {
  const Mat3 b = body_rates_matrix(seq, angles_rad);
  const double det = b.determinant();
  if (std::abs(det) < k_gimbal_lock) {
    throw NumericalError("Euler rates undefined at gimbal lock (sequence " +
                         std::string(to_string(seq)) + ", det = " + std::to_string(det) + ")");
  }
  return b.inverse() * omega_b_rad_s;
}

Vec3 euler321_rates_from_body_rates(const Vec3& yaw_pitch_roll_rad, const Vec3& omega_b_rad_s) {
  const double cos_pitch = std::cos(yaw_pitch_roll_rad[1]);
  if (std::abs(cos_pitch) < k_gimbal_lock) {
    throw NumericalError("3-2-1 Euler rates undefined at pitch = +-90 deg");
  }
  const double sr = std::sin(yaw_pitch_roll_rad[2]);
  const double cr = std::cos(yaw_pitch_roll_rad[2]);
  const double p = omega_b_rad_s[0];
  const double q = omega_b_rad_s[1];
  const double r = omega_b_rad_s[2];
  const double q_sr_r_cr = q * sr + r * cr;
  return {q_sr_r_cr / cos_pitch, q * cr - r * sr, p + q_sr_r_cr * std::tan(yaw_pitch_roll_rad[1])};
}

Vec3 body_rates_from_euler321_rates(const Vec3& yaw_pitch_roll_rad,
                                    const Vec3& euler321_rates_rad_s) {
  const double sp = std::sin(yaw_pitch_roll_rad[1]);
  const double cp = std::cos(yaw_pitch_roll_rad[1]);
  const double sr = std::sin(yaw_pitch_roll_rad[2]);
  const double cr = std::cos(yaw_pitch_roll_rad[2]);
  const double yaw_dot = euler321_rates_rad_s[0];
  const double pitch_dot = euler321_rates_rad_s[1];
  const double roll_dot = euler321_rates_rad_s[2];
  return {roll_dot - yaw_dot * sp, pitch_dot * cr + yaw_dot * cp * sr,
          -pitch_dot * sr + yaw_dot * cp * cr};
}

Quat quat_derivative(const Quat& q_b_from_a, const Vec3& omega_b_rad_s) {
  const Quat half_omega(0.0, -0.5 * omega_b_rad_s.x(), -0.5 * omega_b_rad_s.y(),
                        -0.5 * omega_b_rad_s.z());
  return half_omega * q_b_from_a;
}

}  // namespace simspace::math
