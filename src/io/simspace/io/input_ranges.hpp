#pragma once
/// The accepted range of every quantity a mission or vehicle file gives (docs/mission-format.md
/// and docs/vehicle.md list them key by key). Each is checked on the SI value, after the unit
/// conversion and after the finiteness and magnitude check every quantity passes
/// (quantity.hpp, checked_si); the loaders name the range beside the key they read.
///
/// The bounds are physical where physics gives one (a latitude, a throttle fraction, a positive
/// mass or area) and otherwise far beyond what any launch vehicle or planet has, so that they
/// refuse only mistakes: a wrong unit, a stray exponent, a sign slip.

#include <limits>
#include <string_view>

#include "simspace/core/constants.hpp"
#include "simspace/io/quantity.hpp"

namespace simspace::io {

/// An interval of accepted SI values of a quantity of dimension `dim`; either end may be
/// excluded or infinite.
struct Range {
  std::string_view what;  ///< the quantity, for messages: "a latitude"
  Dimension dim;          ///< its dimension
  double min_si = -std::numeric_limits<double>::infinity();  ///< lower end [SI]
  double max_si = std::numeric_limits<double>::infinity();   ///< upper end [SI]
  bool min_open = false;                                     ///< the lower end is excluded (> min)
  bool max_open = false;                                     ///< the upper end is excluded (< max)

  /// Whether `value_si` is inside (NaN never is).
  constexpr bool contains(double value_si) const {
    const bool above = min_open ? value_si > min_si : value_si >= min_si;
    const bool below = max_open ? value_si < max_si : value_si <= max_si;
    return above && below;
  }
};

namespace ranges {

inline constexpr double k_inf = std::numeric_limits<double>::infinity();
inline constexpr double k_deg = constants::k_deg;
inline constexpr Dimension k_gain_dim = Dim::moment / Dim::angle;                      // N m / rad
inline constexpr Dimension k_damping_gain_dim = Dim::moment * Dim::time / Dim::angle;  // N m s/rad

/// [lo, hi] of dimension `dim`.
constexpr Range closed(std::string_view what, const Dimension& dim, double lo, double hi) {
  return Range{what, dim, lo, hi, false, false};
}
/// (0, hi]: a strictly positive quantity.
constexpr Range positive(std::string_view what, const Dimension& dim, double hi = k_inf) {
  return Range{what, dim, 0.0, hi, true, false};
}
/// [0, hi]: a quantity that may be zero.
constexpr Range non_negative(std::string_view what, const Dimension& dim, double hi = k_inf) {
  return Range{what, dim, 0.0, hi, false, false};
}
/// [-m, m]: a quantity of either sign up to magnitude `m`.
constexpr Range magnitude(std::string_view what, const Dimension& dim, double m) {
  return Range{what, dim, -m, m, false, false};
}

// ---- Positions on the earth and the initial state -------------------------------------------
inline constexpr Range k_latitude = magnitude("a geodetic latitude", Dim::angle, 90.0 * k_deg);
/// Taken as written, not normalised: -80 deg and 280 deg are the same meridian.
inline constexpr Range k_longitude = magnitude("a longitude", Dim::angle, 360.0 * k_deg);
/// A launch site or tracking station: from below the Dead Sea to the edge of space.
inline constexpr Range k_site_altitude = closed("a site altitude", Dim::length, -1.0e3, 100.0e3);
/// Altitudes of flight: initial positions, end conditions, profile tables (to the Moon's
/// distance and beyond, 1e6 km).
inline constexpr Range k_altitude = closed("an altitude", Dim::length, -10.0e3, 1.0e9);
inline constexpr Range k_azimuth = magnitude("an azimuth", Dim::angle, 360.0 * k_deg);
/// One Euler angle of an attitude (yaw, pitch, roll), an angle of a steering law.
inline constexpr Range k_attitude_angle = magnitude("an attitude angle", Dim::angle, 360.0 * k_deg);
/// An angle of an Euler-angle table, which may run past a full turn to avoid a jump.
inline constexpr Range k_table_angle =
    magnitude("an attitude table angle", Dim::angle, 720.0 * k_deg);
/// A velocity component (escape speed is 1.1e4 m/s).
inline constexpr Range k_velocity = magnitude("a velocity component", Dim::speed, 1.0e5);
/// A body rate (p, q, r) or a spin: 27.8 rev/s.
inline constexpr Range k_body_rate = magnitude("a body rate", Dim::angular_rate, 1.0e4 * k_deg);

// ---- Environment ----------------------------------------------------------------------------
inline constexpr Range k_planet_radius = positive("a planet radius", Dim::length, 1.0e9);
inline constexpr Range k_flattening =
    Range{"a flattening", Dim::dimensionless, 0.0, 1.0, false, true};
inline constexpr Range k_inverse_flattening =
    Range{"an inverse flattening", Dim::dimensionless, 1.0, k_inf, true, false};
/// The earth turns at 7.29e-5 rad/s; 1e-2 rad/s is a day of ten minutes.
inline constexpr Range k_rotation_rate =
    magnitude("a planet rotation rate", Dim::angular_rate, 1.0e-2);
inline constexpr Range k_rotation_angle = magnitude("a rotation angle", Dim::angle, 360.0 * k_deg);
inline constexpr Range k_mu = positive("a gravitational parameter", Dim::gravitational_parameter);
inline constexpr Range k_gravity = positive("a surface gravity", Dim::acceleration, 1.0e3);
inline constexpr Range k_constant_gravity =
    non_negative("a constant gravity", Dim::acceleration, 1.0e3);
/// Zonal harmonics: the earth's J2 is 1.08e-3.
inline constexpr Range k_zonal = magnitude("a zonal coefficient", Dim::dimensionless, 1.0);
inline constexpr Range k_air_density = non_negative("an air density", Dim::density, 1.0e3);
inline constexpr Range k_surface_density = positive("a surface air density", Dim::density, 1.0e3);
inline constexpr Range k_scale_height = positive("a scale height", Dim::length, 1.0e7);
inline constexpr Range k_air_temperature = positive("an air temperature", Dim::temperature, 1.0e4);
inline constexpr Range k_air_pressure = non_negative("an air pressure", Dim::pressure, 1.0e7);
/// Jet streams reach 1e2 m/s.
inline constexpr Range k_wind_speed = non_negative("a wind speed", Dim::speed, 1.0e3);
inline constexpr Range k_wind_direction = magnitude("a wind direction", Dim::angle, 360.0 * k_deg);

// ---- Vehicle --------------------------------------------------------------------------------
inline constexpr Range k_part_mass = non_negative("a mass", Dim::mass);
/// A body-axis station or offset (cg, thrust point, moment reference): within 10 km.
inline constexpr Range k_body_station = magnitude("a body station", Dim::length, 1.0e4);
inline constexpr Range k_moment_of_inertia = non_negative("a moment of inertia", Dim::inertia);
inline constexpr Range k_misalignment_xi =
    magnitude("a misalignment angle xi", Dim::angle, 90.0 * k_deg);
inline constexpr Range k_misalignment_eta =
    magnitude("a misalignment angle eta", Dim::angle, 360.0 * k_deg);
/// Time since ignition in thrust curves and throttle schedules (11.6 days).
inline constexpr Range k_time_since_ignition =
    non_negative("a time since ignition", Dim::time, 1.0e6);
inline constexpr Range k_thrust = non_negative("a thrust", Dim::force);
inline constexpr Range k_positive_thrust = positive("a thrust", Dim::force);
/// Electric thrusters reach 1e4 s.
inline constexpr Range k_thrust_scale = closed("a thrust scale", Dim::dimensionless, 0.01, 10.0);
inline constexpr Range k_thrust_shape = non_negative("a thrust shape value", Dim::dimensionless, 1.0e9);
inline constexpr Range k_burn_time = closed("a burn time", Dim::time, 1.0e-3, 1.0e6);
inline constexpr Range k_density_scale = closed("a density scale", Dim::dimensionless, 0.0, 10.0);
inline constexpr Range k_aero_scale = closed("an aerodynamic scale", Dim::dimensionless, 0.0, 10.0);
inline constexpr Range k_isp = positive("a specific impulse", Dim::time, 1.0e5);
inline constexpr Range k_design_pressure = non_negative("a design pressure", Dim::pressure, 1.0e7);
inline constexpr Range k_reference_pressure =
    positive("a reference pressure", Dim::pressure, 1.0e7);
inline constexpr Range k_nozzle_exit_area = non_negative("a nozzle exit area", Dim::area, 1.0e3);
inline constexpr Range k_propellant_mass = positive("a propellant mass", Dim::mass);
inline constexpr Range k_throttle = closed("a throttle setting", Dim::dimensionless, 0.0, 1.0);
inline constexpr Range k_isp_gravity = positive("a gravity for Isp", Dim::acceleration, 100.0);
inline constexpr Range k_consumed = non_negative("a propellant consumed", Dim::mass);
inline constexpr Range k_reference_area = positive("a reference area", Dim::area, 1.0e4);
inline constexpr Range k_reference_length = positive("a reference length", Dim::length, 1.0e4);
/// A jettisoned part's drag (`debris:`, docs/vehicle.md): its reference area and drag
/// coefficient (a tumbling body is near 1; 100 refuses only a slip).
inline constexpr Range k_debris_area = positive("a debris reference area", Dim::area, 1.0e4);
inline constexpr Range k_casualty_area = positive("a casualty area", Dim::area, 1.0e6);
// range_safety: zones, population, failure (docs/range-safety.md).
inline constexpr Range k_zone_range = non_negative("a ground range", Dim::length, 2.1e7);
inline constexpr Range k_population_density =
    non_negative("a population density", Dim::dimensionless / Dim::area, 1.0);
inline constexpr Range k_probability = closed("a probability", Dim::dimensionless, 0.0, 1.0);
inline constexpr Range k_dispersion_sigma =
    non_negative("a standard deviation of an impact point", Dim::length, 1.0e7);
inline constexpr Range k_footprint_sigmas =
    positive("a number of standard deviations", Dim::dimensionless, 10.0);
inline constexpr Range k_drag_coefficient =
    non_negative("a drag coefficient", Dim::dimensionless, 100.0);

// ---- Simulation -----------------------------------------------------------------------------
inline constexpr Range k_step = positive("an integration step", Dim::time, 1.0e4);
inline constexpr Range k_max_step = positive("a largest step", Dim::time, 1.0e8);
inline constexpr Range k_tolerance = positive("a tolerance", Dim::dimensionless, 1.0);
inline constexpr Range k_output_interval = non_negative("an output interval", Dim::time, 1.0e8);
/// 3.2 years.
inline constexpr Range k_max_time = positive("a maximum time", Dim::time, 1.0e8);
inline constexpr Range k_event_tolerance = positive("an event tolerance", Dim::time, 10.0);
inline constexpr Range k_actuator_time_constant =
    positive("an actuator time constant", Dim::time, 100.0);

// ---- Phases ---------------------------------------------------------------------------------
inline constexpr Range k_end_time = non_negative("an end time", Dim::time, 1.0e8);
inline constexpr Range k_end_speed = non_negative("a speed", Dim::speed, 1.0e5);
inline constexpr Range k_mach = non_negative("a Mach number", Dim::dimensionless, 1.0e3);
inline constexpr Range k_dynamic_pressure =
    non_negative("a dynamic pressure", Dim::pressure, 1.0e8);
inline constexpr Range k_flight_path_angle =
    magnitude("a flight-path angle", Dim::angle, 90.0 * k_deg);

// ---- Guidance and control -------------------------------------------------------------------
// Explicit guidance and orbital end conditions (guidance: {explicit: ...}, end: {...})
inline constexpr Range k_orbit_altitude = closed("an orbit altitude", Dim::length, -1.0e6, 1.0e9);
inline constexpr Range k_insertion_speed = positive("an insertion speed", Dim::speed, 1.0e5);
inline constexpr Range k_inclination = closed("an inclination", Dim::angle, 0.0, 180.0 * k_deg);
inline constexpr Range k_raan =
    magnitude("a right ascension of the ascending node", Dim::angle, 360.0 * k_deg);
inline constexpr Range k_guidance_cycle = closed("a guidance cycle", Dim::time, 1.0e-3, 1.0e3);
inline constexpr Range k_freeze_time = non_negative("a freeze time", Dim::time, 1.0e4);
inline constexpr Range k_predictor_step = closed("a predictor step", Dim::time, 1.0e-3, 1.0e3);
inline constexpr Range k_guidance_tolerance =
    closed("a guidance tolerance", Dim::dimensionless, 1.0e-8, 1.0e3);
inline constexpr Range k_semi_major_axis = magnitude("a semi-major axis", Dim::length, 1.0e12);
inline constexpr Range k_specific_energy =
    magnitude("a specific energy", Dim::speed.pow(2), 1.0e12);
inline constexpr Range k_heat_flux =
    non_negative("a heat flux", Dim::power / Dim::area, 1.0e9);
inline constexpr Range k_eccentricity = closed("an eccentricity", Dim::dimensionless, 0.0, 1.0e3);
inline constexpr Range k_min_speed = positive("a least speed", Dim::speed, 1.0e3);
/// A commanded pitch or Euler rate: one turn a second is far beyond any launcher.
inline constexpr Range k_steering_rate =
    magnitude("a steering rate", Dim::angular_rate, 360.0 * k_deg);
inline constexpr Range k_kick_angle = magnitude("a pitch-kick angle", Dim::angle, 180.0 * k_deg);
/// tan(pitch) = a - b t: |a| = 1e6 is a pitch within 6e-5 deg of vertical.
inline constexpr Range k_tangent_a = magnitude("a tangent coefficient", Dim::dimensionless, 1.0e6);
inline constexpr Range k_tangent_b = magnitude("a tangent rate", Dim::frequency, 1.0e3);
inline constexpr Range k_table_time = magnitude("a table time", Dim::time, 1.0e8);
/// 0 leaves an axis without control (a spinning stage's roll axis).
inline constexpr Range k_natural_frequency =
    non_negative("a natural frequency", Dim::angular_rate, 1.0e3);
inline constexpr Range k_damping_ratio = non_negative("a damping ratio", Dim::dimensionless, 100.0);
inline constexpr Range k_gain = non_negative("a gain", k_gain_dim);
inline constexpr Range k_damping_gain = non_negative("a damping gain", k_damping_gain_dim);
inline constexpr Range k_max_moment = non_negative("a largest moment", Dim::moment);
inline constexpr Range k_attitude_deadband =
    non_negative("an attitude deadband", Dim::angle, 180.0 * k_deg);
inline constexpr Range k_rate_deadband =
    non_negative("a rate deadband", Dim::angular_rate, 1.0e4 * k_deg);
inline constexpr Range k_gimbal_max = positive("a gimbal limit", Dim::angle, 90.0 * k_deg);
inline constexpr Range k_gimbal_rate_max =
    positive("a gimbal rate limit", Dim::angular_rate, 1.0e4 * k_deg);
inline constexpr Range k_jet_moment = positive("a roll-jet moment", Dim::moment);
inline constexpr Range k_rate_gain = non_negative("a rate gain", Dim::time, 1.0e3);

}  // namespace ranges
}  // namespace simspace::io
