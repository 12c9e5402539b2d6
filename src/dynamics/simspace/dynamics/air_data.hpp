#pragma once
/// Motion relative to the air (paper §2.1, eq. 3-12): earth-relative velocity, relative wind,
/// Mach number, dynamic pressure and the incidence angles.

#include <cmath>

#include "simspace/math/types.hpp"

namespace simspace::dynamics {

// Each equation is a template on the scalar type T (double, or an automatic-differentiation
// scalar for exact derivatives), with a double overload for the flight's blocks.

/// Earth-relative velocity in ECI components [m/s] from the inertial state: v - w_e x r
/// (the paper's eq. 4-6, the earth's circumferential velocity removed).
template <typename T>
Vec3T<T> earth_relative_velocity_eci(const Vec3T<T>& r_eci_m, const Vec3T<T>& v_eci_m_s,
                                     double earth_rate_rad_s) {
  return v_eci_m_s - Vec3T<T>(T(0.0), T(0.0), T(earth_rate_rad_s)).cross(r_eci_m);
}
inline Vec3 earth_relative_velocity_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s,
                                        double earth_rate_rad_s) {
  return earth_relative_velocity_eci<double>(r_eci_m, v_eci_m_s, earth_rate_rad_s);
}

/// Flow quantities of the air-relative motion.
template <typename T>
struct AirDataT {
  Vec3T<T> v_air_ned_m_s;  ///< vehicle velocity relative to the air, local NED (eq. 9)
  T airspeed_m_s;          ///< |v_air| (eq. 10)
  T mach;                  ///< airspeed / speed of sound (NaN where the model gives no a)
  T qbar_pa;               ///< dynamic pressure rho V^2 / 2
};
using AirData = AirDataT<double>;

/// Air data from the earth-relative velocity and the wind (the air's velocity relative to the
/// earth), both in NED [m/s], and the local density [kg/m^3] and speed of sound [m/s].
/// Where the speed of sound is not defined (above 86 km in US76) the Mach number is computed
/// with the speed of sound sqrt(gamma R T / M) passed in by the caller, or is NaN.
template <typename T>
AirDataT<T> air_data(const Vec3T<T>& v_earth_ned_m_s, const Vec3T<T>& wind_ned_m_s,
                     const T& density_kg_m3, const T& speed_of_sound_m_s) {
  AirDataT<T> out;
  out.v_air_ned_m_s = v_earth_ned_m_s - wind_ned_m_s;
  out.airspeed_m_s = out.v_air_ned_m_s.norm();
  out.mach = out.airspeed_m_s / speed_of_sound_m_s;
  out.qbar_pa = 0.5 * density_kg_m3 * out.airspeed_m_s * out.airspeed_m_s;
  return out;
}
AirData air_data(const Vec3& v_earth_ned_m_s, const Vec3& wind_ned_m_s, double density_kg_m3,
                 double speed_of_sound_m_s);

/// Incidence of the air-relative velocity in body axes (u, v, w) (paper eq. 11-12).
template <typename T>
struct IncidenceT {
  T alpha_rad;        ///< angle of attack atan2(w, u) (= the paper's alpha_p)
  T beta_rad;         ///< sideslip asin(v / V)
  T alpha_p_rad;      ///< pitch incidence atan2(w, u) (eq. 11)
  T alpha_y_rad;      ///< yaw incidence atan2(v, u) (eq. 11)
  T alpha_total_rad;  ///< total incidence atan2(sqrt(v^2 + w^2), u) (eq. 12), in [0, pi]
};
using Incidence = IncidenceT<double>;

/// sqrt(a^2 + b^2): std::hypot for double (no overflow or underflow), the plain formula for
/// other scalar types (an automatic-differentiation scalar has no hypot).
inline double hypot2(double a, double b) { return std::hypot(a, b); }
template <typename T>
T hypot2(const T& a, const T& b) {
  using std::sqrt;
  return sqrt(a * a + b * b);
}

/// Incidence angles of v_air_body [m/s]; all zero for a zero velocity.
template <typename T>
IncidenceT<T> incidence(const Vec3T<T>& v) {
  using std::asin;
  using std::atan2;
  IncidenceT<T> out{T(0.0), T(0.0), T(0.0), T(0.0), T(0.0)};
  const T speed = v.norm();
  if (!(speed > 0.0)) {
    return out;
  }
  out.alpha_rad = atan2(v.z(), v.x());
  const T sin_beta = v.y() / speed;
  out.beta_rad = sin_beta >= 1.0 ? T(asin(1.0)) : sin_beta <= -1.0 ? T(asin(-1.0)) : asin(sin_beta);
  out.alpha_p_rad = out.alpha_rad;
  out.alpha_y_rad = atan2(v.y(), v.x());
  out.alpha_total_rad = atan2(hypot2(v.y(), v.z()), v.x());
  return out;
}
Incidence incidence(const Vec3& v_air_body_m_s);

}  // namespace simspace::dynamics
