#include "simspace/dynamics/incidence_rates.hpp"

#include <cmath>

#include "simspace/dynamics/air_data.hpp"

namespace simspace::dynamics {

Vec3 ned_frame_rate_eci(const Mat3& dcm_ned_from_eci, const Vec3& v_ground_ned_m_s,
                        double radius_m, double earth_rate_rad_s) {
  const Vec3 omega_earth(0.0, 0.0, earth_rate_rad_s);
  if (!(radius_m > 0.0)) return omega_earth;
  const Vec3 up = -dcm_ned_from_eci.row(2).transpose();
  const double cos_lat = std::hypot(up.x(), up.y());
  constexpr double k_min_cos_lat = 1e-6;
  const double tan_lat = cos_lat > k_min_cos_lat ? up.z() / cos_lat : 0.0;
  const Vec3& v = v_ground_ned_m_s;
  const Vec3 transport_ned = Vec3(v.y(), -v.x(), -v.y() * tan_lat) / radius_m;
  return omega_earth + dcm_ned_from_eci.transpose() * transport_ned;
}

namespace {

/// The air-relative velocity in body axes and its rate (incidence_rates.hpp).
struct AirVelocityBody {
  Vec3 v_m_s;
  Vec3 rate_m_s2;
};

AirVelocityBody air_velocity_body(const IncidenceRateInput& in) {
  const Mat3& c_ned_eci = in.dcm_ned_from_eci;
  const Vec3 omega_earth(0.0, 0.0, in.earth_rate_rad_s);
  const Vec3 v_ground = earth_relative_velocity_eci(in.r_eci_m, in.v_eci_m_s, in.earth_rate_rad_s);
  const Vec3 omega_ned =
      ned_frame_rate_eci(c_ned_eci, c_ned_eci * v_ground, in.r_eci_m.norm(), in.earth_rate_rad_s);
  const Vec3 wind = c_ned_eci.transpose() * in.wind_ned_m_s;
  const Vec3 d_v_air = in.accel_eci_m_s2 - omega_earth.cross(in.v_eci_m_s) -
                       c_ned_eci.transpose() * in.wind_rate_ned_m_s2 - omega_ned.cross(wind);
  AirVelocityBody out;
  out.v_m_s = in.dcm_body_from_eci * (v_ground - wind);
  out.rate_m_s2 = in.dcm_body_from_eci * d_v_air - in.omega_body_rad_s.cross(out.v_m_s);
  return out;
}

}  // namespace

Vec3 air_velocity_rate_body(const IncidenceRateInput& in) {
  return air_velocity_body(in).rate_m_s2;
}

IncidenceRates incidence_rates(const IncidenceRateInput& in) {
  const AirVelocityBody air = air_velocity_body(in);
  const Vec3& vb = air.v_m_s;
  const Vec3& db = air.rate_m_s2;
  const double u = vb.x(), v = vb.y(), w = vb.z();
  const double du = db.x(), dv = db.y(), dw = db.z();
  IncidenceRates out;
  const double uw2 = u * u + w * w;
  const double uv2 = u * u + v * v;
  if (uw2 > 0.0) out.alpha_p_dot_rad_s = (dw * u - du * w) / uw2;
  if (uv2 > 0.0) out.alpha_y_dot_rad_s = (dv * u - du * v) / uv2;
  const double speed = vb.norm();
  const double lateral = std::sqrt(uw2);  // V cos(beta)
  if (speed > 0.0 && lateral > 0.0) {
    const double d_speed = vb.dot(db) / speed;
    out.beta_dot_rad_s = (dv * speed - v * d_speed) / (speed * lateral);
  }
  return out;
}

}  // namespace simspace::dynamics
