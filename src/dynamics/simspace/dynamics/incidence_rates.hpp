#pragma once
/// Rates of the incidence angles (paper §2.1, eq. 15) from the translational acceleration.
///
/// The air-relative velocity in ECI components is v_air = v - W x r - w, with W the earth's
/// rotation vector and w the wind (the air's velocity relative to the earth). Its rate seen
/// from inertial space is
///     d(v_air)/dt = a - W x v - C_eci_ned dw_ned/dt - omega_ned x w,
/// where a is the inertial acceleration (gravity plus the non-gravitational force over the
/// mass), dw_ned/dt the change of the wind along the path (its altitude gradient times the
/// climb rate, for the models of env::Wind) and omega_ned the angular velocity of the local
/// NED frame relative to inertial space (earth rotation plus transport rate): the wind is
/// fixed in NED, which turns. Seen from the body, which turns at omega_b,
///     d(v_air_body)/dt = C_body_eci d(v_air)/dt - omega_b x v_air_body.
/// For v_air_body = (u, v, w) the incidence rates follow from eq. 11-12:
///     alpha_p' = (w' u - u' w) / (u^2 + w^2),   alpha_y' = (v' u - u' v) / (u^2 + v^2),
///     beta'    = (v' V - v V') / (V sqrt(V^2 - v^2)),  V' = (u u' + v v' + w w') / V.
/// The paper writes alpha_p' = A(u_R3) cos^2 alpha_p with A(a) = (a' u_R1 - u_R1' a) / u_R1^2:
/// the same expression, since cos^2 alpha_p = u^2 / (u^2 + w^2).

#include "simspace/math/types.hpp"

namespace simspace::dynamics {

/// Angular velocity [rad/s] of the local NED frame relative to inertial space, in ECI
/// components: the earth's rotation (0, 0, earth_rate) plus the transport rate of a point moving
/// over the ellipsoid's surface at the earth-relative velocity v_ground_ned [m/s] (north, east,
/// down) at geocentric distance radius [m]:
///     transport_ned = (v_E, -v_N, -v_E tan(lat)) / r,
/// with tan(lat) taken from the NED down axis (a spherical-earth transport rate). Near a pole,
/// where tan(lat) is unbounded and the heading undefined, the vertical term is dropped.
Vec3 ned_frame_rate_eci(const Mat3& dcm_ned_from_eci, const Vec3& v_ground_ned_m_s,
                        double radius_m, double earth_rate_rad_s);

/// Inputs of incidence_rates: the kinematic state (all SI, frames in the names).
struct IncidenceRateInput {
  Mat3 dcm_body_from_eci = Mat3::Identity();
  Mat3 dcm_ned_from_eci = Mat3::Identity();
  Vec3 r_eci_m = Vec3::Zero();
  Vec3 v_eci_m_s = Vec3::Zero();
  Vec3 accel_eci_m_s2 = Vec3::Zero();   ///< inertial acceleration, gravity included
  Vec3 omega_body_rad_s = Vec3::Zero();  ///< body rate relative to inertial space
  Vec3 wind_ned_m_s = Vec3::Zero();      ///< air velocity relative to the earth
  Vec3 wind_rate_ned_m_s2 = Vec3::Zero();  ///< d(wind_ned)/dt along the path
  double earth_rate_rad_s = 0.0;
};

/// Time derivatives of the incidence angles [rad/s] of eq. 11-12.
struct IncidenceRates {
  double alpha_p_dot_rad_s = 0.0;  ///< d(atan2(w, u))/dt, also d(alpha)/dt
  double alpha_y_dot_rad_s = 0.0;  ///< d(atan2(v, u))/dt
  double beta_dot_rad_s = 0.0;     ///< d(asin(v / V))/dt
};

/// Rate of the air-relative velocity in body axes [m/s^2] (header comment).
Vec3 air_velocity_rate_body(const IncidenceRateInput& in);

/// Incidence rates (header comment); zero where the angle is undefined (a zero airspeed, or
/// an air-relative velocity along the axis the angle is measured about).
IncidenceRates incidence_rates(const IncidenceRateInput& in);

}  // namespace simspace::dynamics
