#pragma once
/// Reference frames of an ascent: inertial (ECI), earth-fixed (ECEF), local north-east-down
/// (NED) and east-north-up (ENU), the launch-site topocentric frame, and station look angles.
///
/// - ECI: earth-centred, non-rotating; z along the earth's rotation axis; x the direction the
///   ECEF x axis had at the epoch of the earth rotation angle (ERA = 0). Precession, nutation
///   and polar motion are neglected (ascent durations of minutes to hours), so ECEF is ECI
///   turned about z by ERA(t) = ERA0 + omega t.
/// - NED / ENU at a geodetic latitude and longitude: down along minus the ellipsoid normal.
/// - Topocentric (launch site): origin at the site, x horizontal along the launch azimuth
///   (azimuth measured from north toward east), z up along the ellipsoid normal, y = z cross x,
///   i.e. horizontal and to the left when looking downrange. Right-handed.
/// DCM naming and conventions are those of rotations.hpp (v_b = C_b_from_a v_a).

#include "simspace/math/geodetic.hpp"
#include "simspace/math/types.hpp"

namespace simspace::math {

/// Earth rotation angle [rad] at t_s seconds after the epoch: era_at_epoch_rad + omega t,
/// reduced to [0, 2 pi). omega_rad_s is the rotation rate (WGS-84: 7.292115e-5 rad/s).
double earth_rotation_angle_rad(double t_s, double omega_rad_s, double era_at_epoch_rad);

/// C_ecef_from_eci = rot_z(era_rad): ECEF is ECI turned by +era about z.
Mat3 dcm_ecef_from_eci(double era_rad);

/// A position [m] and velocity [m/s], both in the frame named by the variable.
struct PosVel {
  Vec3 r_m = Vec3::Zero();    ///< position [m]
  Vec3 v_m_s = Vec3::Zero();  ///< velocity [m/s], time derivative taken in the same frame
};

/// ECEF position and earth-relative velocity from ECI position and inertial velocity:
/// r_ecef = C r_eci, v_ecef = C (v_eci - omega x r_eci), omega = (0, 0, omega_rad_s).
PosVel ecef_from_eci(const PosVel& eci, double era_rad, double omega_rad_s);
/// Inverse of ecef_from_eci: r_eci = C^T r_ecef, v_eci = C^T v_ecef + omega x r_eci.
PosVel eci_from_ecef(const PosVel& ecef, double era_rad, double omega_rad_s);

/// C_ned_from_ecef at geodetic latitude and longitude [rad]. Rows are the north, east and down
/// unit vectors in ECEF: north = (-sin lat cos lon, -sin lat sin lon, cos lat),
/// east = (-sin lon, cos lon, 0), down = (-cos lat cos lon, -cos lat sin lon, -sin lat).
Mat3 dcm_ned_from_ecef(double geodetic_lat_rad, double lon_rad);
/// The same from the sines and cosines of latitude and longitude.
Mat3 dcm_ned_from_ecef(double sin_lat, double cos_lat, double sin_lon, double cos_lon);
/// C_enu_from_ecef at geodetic latitude and longitude [rad]: rows east, north, up.
Mat3 dcm_enu_from_ecef(double geodetic_lat_rad, double lon_rad);

/// C_topo_from_ned for a launch azimuth [rad] from north toward east. Rows in NED components:
/// x = (cos az, sin az, 0) downrange, y = (sin az, -cos az, 0) left, z = (0, 0, -1) up.
Mat3 dcm_topo_from_ned(double azimuth_rad);
/// C_topo_from_ecef = dcm_topo_from_ned(azimuth) * dcm_ned_from_ecef(lat, lon).
Mat3 dcm_topo_from_ecef(double geodetic_lat_rad, double lon_rad, double azimuth_rad);

/// Look angles of a target from a station.
struct AzElRange {
  double azimuth_rad = 0.0;    ///< from north toward east [rad], [0, 2 pi); 0 straight overhead
  double elevation_rad = 0.0;  ///< above the station's horizontal plane [rad], [-pi/2, pi/2]
  double range_m = 0.0;        ///< straight-line distance [m]
};

/// Azimuth, elevation and range of a target from a station on the ellipsoid, both in ECEF.
/// The range is the radar range of SIMSPACE II eq. 36. Eq. 35 (the station position, as
/// printed garbled) means R_e (cos lat0 cos(lon0 + Omega t), cos lat0 sin(lon0 + Omega t),
/// sin lat0) in the inertial geocentric frame, i.e. a fixed point of ECEF, which is how it is
/// used here (the range is the same in either frame at one instant).
AzElRange az_el_range(const Vec3& r_target_ecef_m, const Geodetic& station, const Ellipsoid& ell);
/// As above with the station's ECEF position [m] and C_ned_from_ecef precomputed (no station
/// set-up per call, for use every step).
AzElRange az_el_range(const Vec3& r_target_ecef_m, const Vec3& r_station_ecef_m,
                      const Mat3& dcm_ned_from_ecef_station);

}  // namespace simspace::math
