#include "simspace/sim/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "simspace/analysis/orbital_elements.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::sim {
namespace {

using constants::k_deg;

/// A column stored and written in the same SI unit.
constexpr ColumnInfo si(std::string_view name, std::string_view unit, std::string_view what) {
  return {name, unit, unit, 1.0, what};
}
/// An angle: stored in rad, written in deg.
constexpr ColumnInfo angle(std::string_view name, std::string_view what) {
  return {name, "rad", "deg", k_deg, what};
}
/// An angular rate: stored in rad/s, written in deg/s.
constexpr ColumnInfo angular_rate(std::string_view name, std::string_view what) {
  return {name, "rad/s", "deg/s", k_deg, what};
}
/// A load factor: a ratio (non-gravitational acceleration / g0), written as multiples of g0.
constexpr ColumnInfo load_factor(std::string_view name, std::string_view what) {
  return {name, "1", "g0", 1.0, what};
}

constexpr std::array k_columns = {
    si("t", "s", "mission time"),
    si("altitude", "m", "geometric altitude above the ellipsoid"),
    angle("latitude", "geodetic latitude"),
    angle("longitude", "longitude, east positive"),
    si("downrange", "m", "great-circle distance from the launch site (sphere of radius a)"),
    si("crossrange", "m", "launch topocentric y (left of the launch azimuth)"),
    si("v_inertial", "m/s", "inertial speed"),
    si("v_relative", "m/s", "earth-relative speed"),
    angle("gamma_inertial", "inertial flight-path angle above the local horizontal"),
    angle("gamma_relative", "earth-relative flight-path angle"),
    angle("heading", "azimuth of the earth-relative velocity"),
    si("v_north", "m/s", "earth-relative velocity, north"),
    si("v_east", "m/s", "earth-relative velocity, east"),
    si("v_down", "m/s", "earth-relative velocity, down"),
    si("mach", "1", "Mach number"),
    si("qbar", "Pa", "dynamic pressure"),
    angle("alpha", "angle of attack"),
    angle("beta", "sideslip"),
    angle("alpha_p", "pitch incidence (eq. 11)"),
    angle("alpha_y", "yaw incidence (eq. 11)"),
    angle("alpha_total", "total incidence (eq. 12)"),
    ColumnInfo{"q_alpha", "Pa rad", "Pa deg", k_deg, "dynamic pressure times total incidence"},
    load_factor("axial_load_factor", "non-gravitational acceleration along body x / g0"),
    load_factor("load_factor", "magnitude of the non-gravitational acceleration / g0"),
    si("thrust", "N", "total thrust"),
    si("drag", "N", "aerodynamic force opposite to the air-relative velocity"),
    si("mass", "kg", "vehicle mass"),
    si("cg_x", "m", "centre of mass, body x from the reference point"),
    angle("yaw_ned", "3-2-1 yaw from local NED"),
    angle("pitch_ned", "3-2-1 pitch from local NED"),
    angle("roll_ned", "3-2-1 roll from local NED"),
    angle("yaw_launch", "3-2-1 yaw from the launch-site NED frame (earth-fixed)"),
    angle("pitch_launch", "3-2-1 pitch from the launch-site NED frame"),
    angle("roll_launch", "3-2-1 roll from the launch-site NED frame"),
    angle("yaw_launch_i", "3-2-1 yaw from the launch-inertial frame (launch-site NED at t = 0)"),
    angle("pitch_launch_i", "3-2-1 pitch from the launch-inertial frame"),
    angle("roll_launch_i", "3-2-1 roll from the launch-inertial frame"),
    angular_rate("p", "roll rate, body x, relative to ECI"),
    angular_rate("q", "pitch rate, body y, relative to ECI"),
    angular_rate("r", "yaw rate, body z, relative to ECI"),
    si("u", "m/s", "earth-relative velocity, body x"),
    si("v", "m/s", "earth-relative velocity, body y"),
    si("w", "m/s", "earth-relative velocity, body z"),
    si("topo_x", "m", "position in the launch topocentric frame, downrange axis"),
    si("topo_y", "m", "position in the launch topocentric frame, left axis"),
    si("topo_z", "m", "position in the launch topocentric frame, up axis"),
    si("ecef_x", "m", "geocentric (ECEF) position x"),
    si("ecef_y", "m", "geocentric (ECEF) position y"),
    si("ecef_z", "m", "geocentric (ECEF) position z"),
    si("eci_x", "m", "inertial position x"),
    si("eci_y", "m", "inertial position y"),
    si("eci_z", "m", "inertial position z"),
    si("eci_vx", "m/s", "inertial velocity x (ECI)"),
    si("eci_vy", "m/s", "inertial velocity y (ECI)"),
    si("eci_vz", "m/s", "inertial velocity z (ECI)"),
    si("radar_range", "m", "range from the tracking station (eq. 35-36)"),
    angle("radar_azimuth", "azimuth from the tracking station"),
    angle("radar_elevation", "elevation from the tracking station"),
    si("orbit_a", "m", "osculating semi-major axis"),
    si("orbit_e", "1", "osculating eccentricity"),
    angle("orbit_i", "inclination"),
    angle("orbit_raan", "right ascension of the ascending node (ECI)"),
    angle("orbit_argp", "argument of perigee"),
    angle("orbit_nu", "true anomaly"),
    si("perigee_altitude", "m", "perigee radius minus the equatorial radius"),
    si("apogee_altitude", "m", "apogee radius minus the equatorial radius"),
    si("temperature", "K", "ambient temperature"),
    si("pressure", "Pa", "ambient pressure"),
    si("density", "kg/m^3", "ambient density"),
    si("speed_of_sound", "m/s", "speed of sound"),
    si("gravity", "m/s^2", "magnitude of the gravitational acceleration"),
    si("aero_fx", "N", "aerodynamic force, body x"),
    si("aero_fy", "N", "aerodynamic force, body y"),
    si("aero_fz", "N", "aerodynamic force, body z"),
    si("aero_mx", "N m", "aerodynamic moment about the cg, body x"),
    si("aero_my", "N m", "aerodynamic moment about the cg, body y"),
    si("aero_mz", "N m", "aerodynamic moment about the cg, body z"),
    si("propellant", "kg", "propellant left in all attached tanks"),
};

}  // namespace

std::span<const ColumnInfo> trajectory_columns() {
  return k_columns;
}

std::size_t column_index(std::string_view name) {
  for (std::size_t i = 0; i < k_columns.size(); ++i) {
    if (k_columns[i].name == name) return i;
  }
  std::string names;
  for (const auto& c : k_columns) names += (names.empty() ? "" : ", ") + std::string(c.name);
  throw InputError(std::string(name), "unknown output column (columns: " + names + ")");
}

std::vector<double> Trajectory::column(std::string_view name) const {
  const std::size_t k = column_index(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r[k]);
  return out;
}

std::vector<double> sample_trajectory(FlightSystem& system, const DiscreteState& discrete, double t,
                                      const VecX& x) {
  system.evaluate(t, x);
  system.check_finite(t);
  const FlightModel& model = system.model();
  const MissionConfig& m = model.mission();
  const FlightVariables& v = model.vars();
  const Workspace& ws = system.workspace();
  auto s = [&](VarId id) { return ws.scalar(id); };
  auto v3 = [&](VarId id) { return Vec3(Eigen::Map<const Vec3>(ws.view(id).data())); };
  auto m3 = [&](VarId id) { return Mat3(Eigen::Map<const Mat3>(ws.view(id).data())); };

  const Vec3 r_eci = v3(v.r_eci);
  const Vec3 v_eci = v3(v.v_eci);
  const Vec3 r_ecef = v3(v.r_ecef);
  const Vec3 v_ned = v3(v.v_ned);
  const Mat3 c_ned_eci = m3(v.dcm_ned_from_eci);
  const Mat3 c_body_eci = m3(v.dcm_body_from_eci);
  const Mat3 c_ecef_eci = math::dcm_ecef_from_eci(model.rotation_angle_rad(t));
  const double mass = s(v.mass);
  const double g0 = constants::k_g0_m_s2;

  const auto& site = m.launch.site;
  const Vec3 r_site = math::ecef_from_geodetic(site, m.environment.shape);
  const Mat3 c_ned_ecef_site = math::dcm_ned_from_ecef(site.lat_rad, site.lon_rad);
  const Mat3 c_topo_ecef =
      math::dcm_topo_from_ecef(site.lat_rad, site.lon_rad, m.launch.azimuth_rad);
  const Vec3 topo = c_topo_ecef * (r_ecef - r_site);
  const double arc = std::acos(std::clamp(r_ecef.normalized().dot(r_site.normalized()), -1.0, 1.0));

  const Vec3 v_eci_ned = c_ned_eci * v_eci;
  const double v_in = v_eci.norm();
  const double v_rel = v_ned.norm();
  auto fpa = [](const Vec3& ned) {
    const double n = ned.norm();
    return n > 0 ? std::asin(std::clamp(-ned.z() / n, -1.0, 1.0)) : 0.0;
  };

  const Vec3 omega = model.motion().body_rate_rad_s(ws, v);
  Vec3 f_nongrav = Vec3::Zero();  // the forces the translational equation sums, in its order
  for (const VarId force : model.motion().forces(v)) f_nongrav += v3(force);
  const Vec3 v_air_body = v3(v.v_air_body);
  const Vec3 aero_f = v3(v.aero_force_body);
  const double drag = v_air_body.norm() > 0 ? -aero_f.dot(v_air_body.normalized()) : 0.0;

  const Vec3 euler_ned = math::euler321_from_dcm(c_body_eci * c_ned_eci.transpose());
  const Vec3 euler_launch =
      math::euler321_from_dcm(c_body_eci * c_ecef_eci.transpose() * c_ned_ecef_site.transpose());
  const Vec3 v_body = c_body_eci * c_ned_eci.transpose() * v_ned;

  const math::AzElRange radar =
      math::az_el_range(r_ecef, m.launch.tracking_station, m.environment.shape);

  const double mu = m.environment.mu_m3_s2;
  analysis::OrbitalElements el;
  const bool orbit_ok = mu > 0 && r_eci.cross(v_eci).norm() > 0;
  if (orbit_ok) el = analysis::orbital_elements(r_eci, v_eci, mu);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double re = m.environment.shape.a_m;

  double propellant = 0;
  {
    const auto prop = ws.view(v.propellant);
    for (std::size_t i = 0; i < m.vehicle->tank_count(); ++i) {
      if (discrete.attached().stage(i)) propellant += prop[i];
    }
  }

  std::vector<double> o;
  o.reserve(k_columns.size());
  o.push_back(t);
  o.push_back(s(v.altitude));
  o.push_back(s(v.latitude));
  o.push_back(s(v.longitude));
  o.push_back(arc * re);
  o.push_back(topo.y());
  o.push_back(v_in);
  o.push_back(v_rel);
  o.push_back(fpa(v_eci_ned));
  o.push_back(fpa(v_ned));
  o.push_back(std::atan2(v_ned.y(), v_ned.x()));
  o.push_back(v_ned.x());
  o.push_back(v_ned.y());
  o.push_back(v_ned.z());
  o.push_back(s(v.mach));
  o.push_back(s(v.qbar));
  o.push_back(s(v.alpha));
  o.push_back(s(v.beta));
  o.push_back(s(v.alpha_p));
  o.push_back(s(v.alpha_y));
  o.push_back(s(v.alpha_total));
  o.push_back(s(v.qbar) * s(v.alpha_total));
  o.push_back(f_nongrav.x() / (mass * g0));
  o.push_back(f_nongrav.norm() / (mass * g0));
  o.push_back(s(v.thrust));
  o.push_back(drag);
  o.push_back(mass);
  o.push_back(v3(v.cg_body).x());
  for (int i = 0; i < 3; ++i) o.push_back(euler_ned[i]);
  for (int i = 0; i < 3; ++i) o.push_back(euler_launch[i]);
  const Vec3 euler_launch_i =
      math::euler321_from_dcm(c_body_eci * model.dcm_launch_i_from_eci().transpose());
  for (int i = 0; i < 3; ++i) o.push_back(euler_launch_i[i]);
  for (int i = 0; i < 3; ++i) o.push_back(omega[i]);
  for (int i = 0; i < 3; ++i) o.push_back(v_body[i]);
  for (int i = 0; i < 3; ++i) o.push_back(topo[i]);
  for (int i = 0; i < 3; ++i) o.push_back(r_ecef[i]);
  for (int i = 0; i < 3; ++i) o.push_back(r_eci[i]);
  for (int i = 0; i < 3; ++i) o.push_back(v_eci[i]);
  o.push_back(radar.range_m);
  o.push_back(radar.azimuth_rad);
  o.push_back(radar.elevation_rad);
  o.push_back(orbit_ok ? el.semi_major_axis_m : nan);
  o.push_back(orbit_ok ? el.eccentricity : nan);
  o.push_back(orbit_ok ? el.inclination_rad : nan);
  o.push_back(orbit_ok ? el.raan_rad : nan);
  o.push_back(orbit_ok ? el.arg_perigee_rad : nan);
  o.push_back(orbit_ok ? el.true_anomaly_rad : nan);
  o.push_back(orbit_ok ? el.perigee_radius_m - re : nan);
  o.push_back(orbit_ok ? el.apogee_radius_m - re : nan);
  o.push_back(s(v.temperature));
  o.push_back(s(v.pressure));
  o.push_back(s(v.density));
  o.push_back(s(v.speed_of_sound));
  o.push_back(v3(v.gravity_eci).norm());
  for (int i = 0; i < 3; ++i) o.push_back(aero_f[i]);
  const Vec3 aero_m = v3(v.aero_moment_body);
  for (int i = 0; i < 3; ++i) o.push_back(aero_m[i]);
  o.push_back(propellant);
  if (o.size() != k_columns.size()) {
    throw std::logic_error("sample_trajectory: column count differs from the column table");
  }
  return o;
}

namespace {

/// The most columns sample_columns computes by a subset of the blocks.
constexpr std::size_t k_max_direct_columns = 16;

/// The flight variable a column is, for the columns that are one (an invalid VarId otherwise).
VarId direct_variable(const FlightVariables& v, std::string_view column) {
  const std::pair<std::string_view, VarId> direct[] = {
      {"altitude", v.altitude}, {"latitude", v.latitude},   {"longitude", v.longitude},
      {"mach", v.mach},         {"qbar", v.qbar},           {"alpha", v.alpha},
      {"beta", v.beta},         {"alpha_p", v.alpha_p},     {"alpha_y", v.alpha_y},
      {"alpha_total", v.alpha_total}, {"thrust", v.thrust}, {"mass", v.mass},
      {"temperature", v.temperature}, {"pressure", v.pressure}, {"density", v.density},
      {"speed_of_sound", v.speed_of_sound}};
  for (const auto& [name, id] : direct) {
    if (name == column) return id;
  }
  return VarId{};
}

}  // namespace

std::vector<double> sample_columns(FlightSystem& system, const DiscreteState& discrete,
                                   double t, const VecX& x, std::span<const std::size_t> columns) {
  const FlightVariables& v = system.model().vars();
  std::vector<double> row(k_columns.size(), std::numeric_limits<double>::quiet_NaN());
  row[0] = t;
  // Each column's variable (qbar for q_alpha, whose second factor is alpha_total) and the
  // variables to compute, looked up once.
  std::array<std::pair<std::size_t, VarId>, k_max_direct_columns> wanted;
  std::array<VarId, 2 * k_max_direct_columns> ids;
  std::size_t n_columns = 0, n = 0;
  for (const std::size_t c : columns) {
    const std::string_view name = k_columns.at(c).name;
    if (name == "t") continue;
    const bool q_alpha = name == "q_alpha";  // qbar times alpha_total, both flight variables
    const VarId id = q_alpha ? v.qbar : direct_variable(v, name);
    if (id == VarId{} || n_columns == wanted.size()) {
      return sample_trajectory(system, discrete, t, x);
    }
    wanted[n_columns++] = {c, id};
    ids[n++] = id;
    if (q_alpha) ids[n++] = v.alpha_total;
  }
  if (n == 0) return row;
  system.evaluate_outputs(t, x, std::span<const VarId>(ids.data(), n));
  const Workspace& ws = system.workspace();
  for (std::size_t k = 0; k < n_columns; ++k) {
    const auto [c, id] = wanted[k];
    row[c] = k_columns[c].name == "q_alpha" ? ws.scalar(v.qbar) * ws.scalar(v.alpha_total)
                                            : ws.scalar(id);
  }
  return row;
}

}  // namespace simspace::sim
