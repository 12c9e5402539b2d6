#include "simspace/sim/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "simspace/analysis/orbital_elements.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::sim {
namespace {

using constants::k_deg;

constexpr std::array k_columns = {
    ColumnInfo{"t", "s", "mission time"},
    ColumnInfo{"altitude", "m", "geometric altitude above the ellipsoid"},
    ColumnInfo{"latitude", "deg", "geodetic latitude"},
    ColumnInfo{"longitude", "deg", "longitude, east positive"},
    ColumnInfo{"downrange", "m", "great-circle distance from the launch site (sphere of radius a)"},
    ColumnInfo{"crossrange", "m", "launch topocentric y (left of the launch azimuth)"},
    ColumnInfo{"v_inertial", "m/s", "inertial speed"},
    ColumnInfo{"v_relative", "m/s", "earth-relative speed"},
    ColumnInfo{"gamma_inertial", "deg", "inertial flight-path angle above the local horizontal"},
    ColumnInfo{"gamma_relative", "deg", "earth-relative flight-path angle"},
    ColumnInfo{"heading", "deg", "azimuth of the earth-relative velocity"},
    ColumnInfo{"v_north", "m/s", "earth-relative velocity, north"},
    ColumnInfo{"v_east", "m/s", "earth-relative velocity, east"},
    ColumnInfo{"v_down", "m/s", "earth-relative velocity, down"},
    ColumnInfo{"mach", "1", "Mach number"},
    ColumnInfo{"qbar", "Pa", "dynamic pressure"},
    ColumnInfo{"alpha", "deg", "angle of attack"},
    ColumnInfo{"beta", "deg", "sideslip"},
    ColumnInfo{"alpha_p", "deg", "pitch incidence (eq. 11)"},
    ColumnInfo{"alpha_y", "deg", "yaw incidence (eq. 11)"},
    ColumnInfo{"alpha_total", "deg", "total incidence (eq. 12)"},
    ColumnInfo{"q_alpha", "Pa deg", "dynamic pressure times total incidence"},
    ColumnInfo{"axial_load_factor", "g0", "non-gravitational acceleration along body x / g0"},
    ColumnInfo{"load_factor", "g0", "magnitude of the non-gravitational acceleration / g0"},
    ColumnInfo{"thrust", "N", "total thrust"},
    ColumnInfo{"drag", "N", "aerodynamic force opposite to the air-relative velocity"},
    ColumnInfo{"mass", "kg", "vehicle mass"},
    ColumnInfo{"cg_x", "m", "centre of mass, body x from the reference point"},
    ColumnInfo{"yaw_ned", "deg", "3-2-1 yaw from local NED"},
    ColumnInfo{"pitch_ned", "deg", "3-2-1 pitch from local NED"},
    ColumnInfo{"roll_ned", "deg", "3-2-1 roll from local NED"},
    ColumnInfo{"yaw_launch", "deg", "3-2-1 yaw from the launch-site NED frame (earth-fixed)"},
    ColumnInfo{"pitch_launch", "deg", "3-2-1 pitch from the launch-site NED frame"},
    ColumnInfo{"roll_launch", "deg", "3-2-1 roll from the launch-site NED frame"},
    ColumnInfo{"p", "deg/s", "roll rate, body x, relative to ECI"},
    ColumnInfo{"q", "deg/s", "pitch rate, body y, relative to ECI"},
    ColumnInfo{"r", "deg/s", "yaw rate, body z, relative to ECI"},
    ColumnInfo{"u", "m/s", "earth-relative velocity, body x"},
    ColumnInfo{"v", "m/s", "earth-relative velocity, body y"},
    ColumnInfo{"w", "m/s", "earth-relative velocity, body z"},
    ColumnInfo{"topo_x", "m", "position in the launch topocentric frame, downrange axis"},
    ColumnInfo{"topo_y", "m", "position in the launch topocentric frame, left axis"},
    ColumnInfo{"topo_z", "m", "position in the launch topocentric frame, up axis"},
    ColumnInfo{"ecef_x", "m", "geocentric (ECEF) position x"},
    ColumnInfo{"ecef_y", "m", "geocentric (ECEF) position y"},
    ColumnInfo{"ecef_z", "m", "geocentric (ECEF) position z"},
    ColumnInfo{"eci_x", "m", "inertial position x"},
    ColumnInfo{"eci_y", "m", "inertial position y"},
    ColumnInfo{"eci_z", "m", "inertial position z"},
    ColumnInfo{"radar_range", "m", "range from the tracking station (eq. 35-36)"},
    ColumnInfo{"radar_azimuth", "deg", "azimuth from the tracking station"},
    ColumnInfo{"radar_elevation", "deg", "elevation from the tracking station"},
    ColumnInfo{"orbit_a", "m", "osculating semi-major axis"},
    ColumnInfo{"orbit_e", "1", "osculating eccentricity"},
    ColumnInfo{"orbit_i", "deg", "inclination"},
    ColumnInfo{"orbit_raan", "deg", "right ascension of the ascending node (ECI)"},
    ColumnInfo{"orbit_argp", "deg", "argument of perigee"},
    ColumnInfo{"orbit_nu", "deg", "true anomaly"},
    ColumnInfo{"perigee_altitude", "m", "perigee radius minus the equatorial radius"},
    ColumnInfo{"apogee_altitude", "m", "apogee radius minus the equatorial radius"},
    ColumnInfo{"temperature", "K", "ambient temperature"},
    ColumnInfo{"pressure", "Pa", "ambient pressure"},
    ColumnInfo{"density", "kg/m^3", "ambient density"},
    ColumnInfo{"speed_of_sound", "m/s", "speed of sound"},
    ColumnInfo{"gravity", "m/s^2", "magnitude of the gravitational acceleration"},
    ColumnInfo{"aero_fx", "N", "aerodynamic force, body x"},
    ColumnInfo{"aero_fy", "N", "aerodynamic force, body y"},
    ColumnInfo{"aero_fz", "N", "aerodynamic force, body z"},
    ColumnInfo{"aero_mx", "N m", "aerodynamic moment about the cg, body x"},
    ColumnInfo{"aero_my", "N m", "aerodynamic moment about the cg, body y"},
    ColumnInfo{"aero_mz", "N m", "aerodynamic moment about the cg, body z"},
    ColumnInfo{"propellant", "kg", "propellant left in all attached tanks"},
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

  Vec3 omega = Vec3::Zero();
  if (model.six_dof()) omega = v3(v.omega_body);
  const Vec3 f_nongrav =
      v3(v.thrust_force_body) + v3(v.aero_force_body) +
      (model.six_dof() ? Vec3(v3(v.control_force_body) + v3(v.jet_force_body)) : Vec3::Zero());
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
  o.push_back(s(v.latitude) / k_deg);
  o.push_back(s(v.longitude) / k_deg);
  o.push_back(arc * re);
  o.push_back(topo.y());
  o.push_back(v_in);
  o.push_back(v_rel);
  o.push_back(fpa(v_eci_ned) / k_deg);
  o.push_back(fpa(v_ned) / k_deg);
  o.push_back(std::atan2(v_ned.y(), v_ned.x()) / k_deg);
  o.push_back(v_ned.x());
  o.push_back(v_ned.y());
  o.push_back(v_ned.z());
  o.push_back(s(v.mach));
  o.push_back(s(v.qbar));
  o.push_back(s(v.alpha) / k_deg);
  o.push_back(s(v.beta) / k_deg);
  o.push_back(s(v.alpha_p) / k_deg);
  o.push_back(s(v.alpha_y) / k_deg);
  o.push_back(s(v.alpha_total) / k_deg);
  o.push_back(s(v.qbar) * s(v.alpha_total) / k_deg);
  o.push_back(f_nongrav.x() / (mass * g0));
  o.push_back(f_nongrav.norm() / (mass * g0));
  o.push_back(s(v.thrust));
  o.push_back(drag);
  o.push_back(mass);
  o.push_back(v3(v.cg_body).x());
  for (int i = 0; i < 3; ++i) o.push_back(euler_ned[i] / k_deg);
  for (int i = 0; i < 3; ++i) o.push_back(euler_launch[i] / k_deg);
  for (int i = 0; i < 3; ++i) o.push_back(omega[i] / k_deg);
  for (int i = 0; i < 3; ++i) o.push_back(v_body[i]);
  for (int i = 0; i < 3; ++i) o.push_back(topo[i]);
  for (int i = 0; i < 3; ++i) o.push_back(r_ecef[i]);
  for (int i = 0; i < 3; ++i) o.push_back(r_eci[i]);
  o.push_back(radar.range_m);
  o.push_back(radar.azimuth_rad / k_deg);
  o.push_back(radar.elevation_rad / k_deg);
  o.push_back(orbit_ok ? el.semi_major_axis_m : nan);
  o.push_back(orbit_ok ? el.eccentricity : nan);
  o.push_back(orbit_ok ? el.inclination_rad / k_deg : nan);
  o.push_back(orbit_ok ? el.raan_rad / k_deg : nan);
  o.push_back(orbit_ok ? el.arg_perigee_rad / k_deg : nan);
  o.push_back(orbit_ok ? el.true_anomaly_rad / k_deg : nan);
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

}  // namespace simspace::sim
