#include "simspace/math/frames.hpp"

#include <cmath>

#include "simspace/core/constants.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::math {

double earth_rotation_angle_rad(double t_s, double omega_rad_s, double era_at_epoch_rad) {
  double era = std::fmod(era_at_epoch_rad + omega_rad_s * t_s, constants::k_two_pi);
  if (era < 0.0) era += constants::k_two_pi;
  // fmod of a tiny negative number plus 2 pi can round to 2 pi itself.
  return (era >= constants::k_two_pi) ? 0.0 : era;
}

Mat3 dcm_ecef_from_eci(double era_rad) {
  return rot_z(era_rad);
}

PosVel ecef_from_eci(const PosVel& eci, double era_rad, double omega_rad_s) {
  const Mat3 c = dcm_ecef_from_eci(era_rad);
  const Vec3 omega_eci(0.0, 0.0, omega_rad_s);
  return {c * eci.r_m, c * (eci.v_m_s - omega_eci.cross(eci.r_m))};
}

PosVel eci_from_ecef(const PosVel& ecef, double era_rad, double omega_rad_s) {
  const Mat3 c_t = dcm_ecef_from_eci(era_rad).transpose();
  const Vec3 omega_eci(0.0, 0.0, omega_rad_s);
  const Vec3 r_eci = c_t * ecef.r_m;
  return {r_eci, c_t * ecef.v_m_s + omega_eci.cross(r_eci)};
}

Mat3 dcm_ned_from_ecef(double geodetic_lat_rad, double lon_rad) {
  return dcm_ned_from_ecef(std::sin(geodetic_lat_rad), std::cos(geodetic_lat_rad),
                           std::sin(lon_rad), std::cos(lon_rad));
}

Mat3 dcm_ned_from_ecef(double sl, double cl, double so, double co) {
  Mat3 m;
  m << -sl * co, -sl * so, cl,  //
      -so, co, 0.0,             //
      -cl * co, -cl * so, -sl;
  return m;
}

Mat3 dcm_enu_from_ecef(double geodetic_lat_rad, double lon_rad) {
  const Mat3 ned = dcm_ned_from_ecef(geodetic_lat_rad, lon_rad);
  Mat3 m;
  m.row(0) = ned.row(1);
  m.row(1) = ned.row(0);
  m.row(2) = -ned.row(2);
  return m;
}

Mat3 dcm_topo_from_ned(double azimuth_rad) {
  const double ca = std::cos(azimuth_rad);
  const double sa = std::sin(azimuth_rad);
  Mat3 m;
  m << ca, sa, 0.0,  //
      sa, -ca, 0.0,  //
      0.0, 0.0, -1.0;
  return m;
}

Mat3 dcm_topo_from_ecef(double geodetic_lat_rad, double lon_rad, double azimuth_rad) {
  return dcm_topo_from_ned(azimuth_rad) * dcm_ned_from_ecef(geodetic_lat_rad, lon_rad);
}

AzElRange az_el_range(const Vec3& r_target_ecef_m, const Geodetic& station, const Ellipsoid& ell) {
  return az_el_range(r_target_ecef_m, ecef_from_geodetic(station, ell),
                     dcm_ned_from_ecef(station.lat_rad, station.lon_rad));
}

AzElRange az_el_range(const Vec3& r_target_ecef_m, const Vec3& r_station_ecef_m,
                      const Mat3& dcm_ned_from_ecef_station) {
  const Vec3 rel_ned = dcm_ned_from_ecef_station * (r_target_ecef_m - r_station_ecef_m);
  const double horizontal = std::hypot(rel_ned.x(), rel_ned.y());
  double az = std::atan2(rel_ned.y(), rel_ned.x());
  if (az < 0.0) az += constants::k_two_pi;
  if (az >= constants::k_two_pi) az = 0.0;
  return {az, std::atan2(-rel_ned.z(), horizontal), rel_ned.norm()};
}

}  // namespace simspace::math
