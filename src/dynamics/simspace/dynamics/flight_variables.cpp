#include "simspace/dynamics/flight_variables.hpp"

#include <algorithm>

namespace simspace::dynamics {
namespace {

VarId scalar(flow::VariableRegistry& reg, const char* name, const char* unit, const char* doc) {
  return reg.add(name, 1, unit, doc);
}
VarId vec3(flow::VariableRegistry& reg, const char* name, const char* unit, const char* doc) {
  return reg.add(name, 3, unit, doc);
}
VarId mat3(flow::VariableRegistry& reg, const char* name, const char* unit, const char* doc) {
  return reg.add(name, 9, unit, doc);
}

void declare_air(flow::VariableRegistry& reg, FlightVariables& v) {
  v.temperature = scalar(reg, "temperature_k", "K", "ambient temperature");
  v.pressure = scalar(reg, "pressure_pa", "Pa", "ambient pressure");
  v.density = scalar(reg, "density_kg_m3", "kg/m^3", "ambient density");
  v.speed_of_sound = scalar(reg, "speed_of_sound_m_s", "m/s", "speed of sound");
  v.wind_ned = vec3(reg, "wind_ned_m_s", "m/s", "air velocity relative to the earth, local NED");
  v.v_air_ned = vec3(reg, "v_air_ned_m_s", "m/s", "velocity relative to the air, local NED (eq. 9)");
  v.airspeed = scalar(reg, "airspeed_m_s", "m/s", "speed relative to the air (eq. 10)");
  v.mach = scalar(reg, "mach", "1", "Mach number");
  v.qbar = scalar(reg, "qbar_pa", "Pa", "dynamic pressure");
  v.dcm_body_from_eci = mat3(reg, "dcm_body_from_eci", "1", "ECI -> body rotation (attitude)");
  v.v_air_body = vec3(reg, "v_air_body_m_s", "m/s", "velocity relative to the air, body axes");
  v.alpha = scalar(reg, "alpha_rad", "rad", "angle of attack atan2(w, u)");
  v.beta = scalar(reg, "beta_rad", "rad", "sideslip asin(v / V)");
  v.alpha_p = scalar(reg, "alpha_p_rad", "rad", "pitch incidence (eq. 11)");
  v.alpha_y = scalar(reg, "alpha_y_rad", "rad", "yaw incidence (eq. 11)");
  v.alpha_total = scalar(reg, "alpha_total_rad", "rad", "total incidence (eq. 12)");
  v.omega_air_body =
      vec3(reg, "omega_air_body_rad_s", "rad/s", "body rate relative to the air (eq. 3)");
  // Undefined in vacuum (no medium): NaN there, skipped by the run's finiteness checks.
  reg.allow_undefined(v.temperature);
  reg.allow_undefined(v.speed_of_sound);
  reg.allow_undefined(v.mach);
}

void declare_mass_and_propulsion(flow::VariableRegistry& reg, FlightVariables& v, int tanks) {
  v.mass = scalar(reg, "mass_kg", "kg", "vehicle mass");
  v.cg_body = vec3(reg, "cg_body_m", "m", "centre of mass, body axes from the reference point");
  v.inertia_body = mat3(reg, "inertia_body_kg_m2", "kg m^2", "inertia about the cg, body axes");
  v.inertia_rate_body = mat3(reg, "inertia_rate_body_kg_m2_s", "kg m^2/s", "d(inertia)/dt");
  v.thrust_force_body = vec3(reg, "thrust_force_body_n", "N", "total thrust force, body axes");
  v.thrust_moment_body = vec3(reg, "thrust_moment_body_nm", "N m", "thrust moment about the cg");
  v.thrust = scalar(reg, "thrust_n", "N", "total thrust magnitude");
  v.mass_flow = scalar(reg, "mass_flow_kg_s", "kg/s", "total propellant flow");
  v.jet_exit_body = vec3(reg, "jet_exit_body_m", "m", "flow-weighted thrust point, body axes");
  v.propellant_rate =
      reg.add("propellant_rate_kg_s", tanks, "kg/s", "flow out of each tank");
}

void declare_forces(flow::VariableRegistry& reg, FlightVariables& v) {
  v.aero_force_body = vec3(reg, "aero_force_body_n", "N", "aerodynamic force, body axes");
  v.aero_moment_body = vec3(reg, "aero_moment_body_nm", "N m", "aerodynamic moment about the cg");
  v.aero_moment_rate_free_body = vec3(reg, "aero_moment_rate_free_body_nm", "N m",
                                      "aerodynamic moment without its incidence-rate terms");
  v.aero_moment_per_rate = reg.add("aero_moment_per_incidence_rate_nm_s", 9, "N m s",
                                   "d(aero moment)/d(alpha_dot, alpha_y_dot, beta_dot), columns");
  v.wind_rate_ned = vec3(reg, "wind_rate_ned_m_s2", "m/s^2", "rate of the wind along the path, NED");
  v.incidence_rates = vec3(reg, "incidence_rates_rad_s", "rad/s",
                           "d/dt of (alpha_p, alpha_y, beta) (eq. 15)");
  v.gravity_eci = vec3(reg, "gravity_eci_m_s2", "m/s^2", "gravitational acceleration, ECI");
  v.cmd_dcm_body_from_eci = mat3(reg, "cmd_dcm_body_from_eci", "1", "commanded attitude");
  v.cmd_omega_body = vec3(reg, "cmd_omega_body_rad_s", "rad/s", "commanded body rate");
  v.control_force_body = vec3(reg, "control_force_body_n", "N", "control force, body axes");
  v.control_moment_body =
      vec3(reg, "control_moment_body_nm", "N m", "control moment about the cg");
  v.jet_force_body = vec3(reg, "jet_force_body_n", "N", "jet-damping force (eq. 26)");
  v.jet_moment_body = vec3(reg, "jet_moment_body_nm", "N m", "jet-damping moment (eq. 26)");
}

}  // namespace

FlightVariables declare_flight_variables(flow::VariableRegistry& reg, int tanks) {
  FlightVariables v;
  const int n = std::max(tanks, 1);
  v.t_phase = scalar(reg, "t_phase_s", "s", "time since the start of the current phase");
  v.r_eci = vec3(reg, "r_eci_m", "m", "position of the body reference point, ECI");
  v.v_eci = vec3(reg, "v_eci_m_s", "m/s", "inertial velocity, ECI");
  v.propellant = reg.add("propellant_kg", n, "kg", "propellant left, one per stage tank");
  v.r_ecef = vec3(reg, "r_ecef_m", "m", "position, ECEF");
  v.v_ecef = vec3(reg, "v_ecef_m_s", "m/s", "earth-relative velocity, ECEF");
  v.latitude = scalar(reg, "latitude_rad", "rad", "geodetic latitude");
  v.longitude = scalar(reg, "longitude_rad", "rad", "longitude, east positive");
  v.altitude = scalar(reg, "altitude_m", "m", "geometric altitude above the ellipsoid");
  v.dcm_ned_from_eci = mat3(reg, "dcm_ned_from_eci", "1", "ECI -> local NED rotation");
  v.v_ned = vec3(reg, "v_ned_m_s", "m/s", "earth-relative velocity, local NED");
  declare_air(reg, v);
  declare_mass_and_propulsion(reg, v, n);
  declare_forces(reg, v);
  return v;
}

void declare_rotational_state(flow::VariableRegistry& reg, FlightVariables& v) {
  v.q_body_from_eci = reg.add("q_body_from_eci", 4, "1", "attitude quaternion (w, x, y, z)");
  v.omega_body = vec3(reg, "omega_body_rad_s", "rad/s", "body rate relative to ECI, body axes");
  v.gimbal = reg.add("gimbal_rad", 2, "rad", "thrust-vector gimbal angles (pitch, yaw)");
}

void declare_derivatives(flow::VariableRegistry& reg, FlightVariables& v) {
  v.d_r = vec3(reg, "d_r_eci_m_s", "m/s", "derivative of r_eci");
  v.d_v = vec3(reg, "d_v_eci_m_s2", "m/s^2", "derivative of v_eci");
  v.d_propellant = reg.add("d_propellant_kg_s", static_cast<int>(reg.size(v.propellant)), "kg/s",
                           "derivative of propellant_kg");
}

void declare_rotational_derivatives(flow::VariableRegistry& reg, FlightVariables& v) {
  v.d_q = reg.add("d_q_body_from_eci", 4, "1/s", "derivative of the attitude quaternion");
  v.d_omega = vec3(reg, "d_omega_body_rad_s2", "rad/s^2", "derivative of omega_body");
  v.d_gimbal = reg.add("d_gimbal_rad_s", 2, "rad/s", "gimbal actuator rates");
}

}  // namespace simspace::dynamics
