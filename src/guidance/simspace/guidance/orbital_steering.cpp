#include "simspace/guidance/orbital_steering.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "simspace/core/error.hpp"

namespace simspace::guidance {
namespace {

void require_finite(double value, const char* key) {
  if (!std::isfinite(value)) throw InputError(key, "expected a finite number");
}

AttitudeCommand hold_current(const GuidanceInput& in) {
  AttitudeCommand c;
  c.dcm_body_from_eci = in.dcm_body_from_eci;
  return c;
}

}  // namespace

AttitudeCommand direction_command(const GuidanceInput& in, const Vec3& u_eci,
                                  const Vec3& u_rate_eci_per_s, double roll_rad) {
  const Vec3 u_ned = in.dcm_ned_from_eci * u_eci;
  const double yaw = std::atan2(u_ned.y(), u_ned.x());
  const double pitch = std::asin(std::clamp(-u_ned.z(), -1.0, 1.0));
  AttitudeCommand c;
  c.dcm_body_from_eci = math::dcm_from_euler321(yaw, pitch, roll_rad) * in.dcm_ned_from_eci;
  c.omega_body_rad_s = c.dcm_body_from_eci * u_eci.cross(u_rate_eci_per_s);
  return c;
}

ExplicitSteering::ExplicitSteering(double roll_rad) : roll_rad_(roll_rad) {
  require_finite(roll_rad, "explicit.roll");
}

AttitudeCommand ExplicitSteering::do_command(const GuidanceInput& in) const {
  const flow::SteeringProgram& p = in.steering_program;
  if (!p.valid) return hold_current(in);
  return direction_command(in, p.direction(in.t_s), p.direction_rate_per_s(in.t_s), roll_rad_);
}

Prograde::Prograde(double roll_rad, double min_speed_m_s)
    : roll_rad_(roll_rad), min_speed_m_s_(min_speed_m_s) {
  require_finite(roll_rad, "prograde.roll");
  if (!(min_speed_m_s > 0.0) || !std::isfinite(min_speed_m_s)) {
    throw InputError("prograde.min_speed", "expected a finite speed > 0");
  }
}

AttitudeCommand Prograde::do_command(const GuidanceInput& in) const {
  const double speed = in.v_eci_m_s.norm();
  if (!(speed >= min_speed_m_s_)) return hold_current(in);
  const Vec3 u = in.v_eci_m_s / speed;
  // du/dt = (I - u u^T) g / |v| under gravity alone.
  const Vec3 u_rate = (in.gravity_eci_m_s2 - u * u.dot(in.gravity_eci_m_s2)) / speed;
  return direction_command(in, u, u_rate, roll_rad_);
}

Mat3 dcm_lvlh_from_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s) {
  const Vec3 z = -r_eci_m.normalized();
  const Vec3 y = -r_eci_m.cross(v_eci_m_s).normalized();
  const Vec3 x = y.cross(z);
  Mat3 c;
  c.row(0) = x.transpose();
  c.row(1) = y.transpose();
  c.row(2) = z.transpose();
  return c;
}

LvlhAttitude::LvlhAttitude(double yaw_rad, double pitch_rad, double roll_rad) {
  require_finite(yaw_rad, "lvlh.yaw");
  require_finite(pitch_rad, "lvlh.pitch");
  require_finite(roll_rad, "lvlh.roll");
  dcm_body_from_lvlh_ = math::dcm_from_euler321(yaw_rad, pitch_rad, roll_rad);
}

AttitudeCommand LvlhAttitude::do_command(const GuidanceInput& in) const {
  AttitudeCommand c;
  c.dcm_body_from_eci = dcm_body_from_lvlh_ * dcm_lvlh_from_eci(in.r_eci_m, in.v_eci_m_s);
  const double r2 = in.r_eci_m.squaredNorm();
  c.omega_body_rad_s = c.dcm_body_from_eci * (in.r_eci_m.cross(in.v_eci_m_s) / r2);
  return c;
}

}  // namespace simspace::guidance
