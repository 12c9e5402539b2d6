#include "simspace/env/wind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "simspace/core/error.hpp"

namespace simspace::env {

namespace {
void require_speed(double speed_m_s, const std::string& key) {
  if (!(speed_m_s >= 0.0) || !std::isfinite(speed_m_s)) {
    throw InputError(key, fmt::format("expected a finite wind speed >= 0 m/s, got {}", speed_m_s));
  }
}
void require_direction(double dir_rad, const std::string& key) {
  if (!std::isfinite(dir_rad)) {
    throw InputError(key, fmt::format("expected a finite direction in rad, got {}", dir_rad));
  }
}

/// One component (0 north, 1 east) of each row, as a clamped table over altitude.
interp::Table1D component_table(const std::vector<double>& altitudes_m,
                                const std::vector<double>& speeds_m_s,
                                const std::vector<double>& from_directions_rad, int component,
                                interp::Method method) {
  std::vector<double> values(altitudes_m.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = wind_from_direction(speeds_m_s[i], from_directions_rad[i])[component];
  }
  interp::Axis axis{"altitude", "m", altitudes_m, interp::Extrapolation::clamp};
  return interp::Table1D(component == 0 ? "wind.north" : "wind.east", {axis}, std::move(values),
                         method, "m/s");
}

const std::vector<double>& checked_rows(const std::vector<double>& altitudes_m,
                                        const std::vector<double>& speeds_m_s,
                                        const std::vector<double>& from_directions_rad) {
  if (speeds_m_s.size() != altitudes_m.size() || from_directions_rad.size() != altitudes_m.size()) {
    throw InputError("wind.table", fmt::format("expected columns of equal length, got {} "
                                               "altitudes, {} speeds, {} directions",
                                               altitudes_m.size(), speeds_m_s.size(),
                                               from_directions_rad.size()));
  }
  for (std::size_t i = 0; i < altitudes_m.size(); ++i) {
    require_speed(speeds_m_s[i], fmt::format("wind.table.speed[{}]", i));
    require_direction(from_directions_rad[i], fmt::format("wind.table.direction[{}]", i));
  }
  return altitudes_m;
}
}  // namespace

Vec3 wind_from_direction(double speed_m_s, double from_direction_rad) {
  return {-speed_m_s * std::cos(from_direction_rad), -speed_m_s * std::sin(from_direction_rad),
          0.0};
}

Wind::~Wind() = default;

Vec3 Wind::rate_ned_m_s2(double alt_geometric_m, double climb_rate_m_s, double t_s) const {
  const double dt = k_rate_interval_s;
  const double dh = climb_rate_m_s * dt;
  return (velocity_ned_m_s(alt_geometric_m + dh, t_s + dt) -
          velocity_ned_m_s(alt_geometric_m - dh, t_s - dt)) /
         (2.0 * dt);
}

Vec3 NoWind::rate_ned_m_s2(double /*alt_geometric_m*/, double /*climb_rate_m_s*/,
                           double /*t_s*/) const {
  return Vec3::Zero();
}

Vec3 ConstantWind::rate_ned_m_s2(double /*alt_geometric_m*/, double /*climb_rate_m_s*/,
                                 double /*t_s*/) const {
  return Vec3::Zero();
}

Vec3 NoWind::velocity_ned_m_s(double /*alt_geometric_m*/, double /*t_s*/) const {
  return Vec3::Zero();
}

ConstantWind::ConstantWind(double speed_m_s, double from_direction_rad) {
  require_speed(speed_m_s, "wind.speed");
  require_direction(from_direction_rad, "wind.direction");
  v_ned_m_s_ = wind_from_direction(speed_m_s, from_direction_rad);
}

Vec3 ConstantWind::velocity_ned_m_s(double /*alt_geometric_m*/, double /*t_s*/) const {
  return v_ned_m_s_;
}

LinearShearWind::LinearShearWind(double alt1_m, double speed1_m_s, double from_dir1_rad,
                                 double alt2_m, double speed2_m_s, double from_dir2_rad)
    : alt1_m_(alt1_m), alt2_m_(alt2_m) {
  if (!(alt1_m < alt2_m) || !std::isfinite(alt1_m) || !std::isfinite(alt2_m)) {
    throw InputError("wind.altitude",
                     fmt::format("expected finite alt1 < alt2, got {} and {} m", alt1_m, alt2_m));
  }
  require_speed(speed1_m_s, "wind.speed1");
  require_speed(speed2_m_s, "wind.speed2");
  require_direction(from_dir1_rad, "wind.direction1");
  require_direction(from_dir2_rad, "wind.direction2");
  v1_ned_m_s_ = wind_from_direction(speed1_m_s, from_dir1_rad);
  v2_ned_m_s_ = wind_from_direction(speed2_m_s, from_dir2_rad);
}

Vec3 LinearShearWind::velocity_ned_m_s(double alt_geometric_m, double /*t_s*/) const {
  const double w = std::clamp((alt_geometric_m - alt1_m_) / (alt2_m_ - alt1_m_), 0.0, 1.0);
  return v1_ned_m_s_ + w * (v2_ned_m_s_ - v1_ned_m_s_);
}

TableWind::TableWind(const std::vector<double>& altitudes_m, const std::vector<double>& speeds_m_s,
                     const std::vector<double>& from_directions_rad, interp::Method method)
    : north_m_s_(component_table(checked_rows(altitudes_m, speeds_m_s, from_directions_rad),
                                 speeds_m_s, from_directions_rad, 0, method)),
      east_m_s_(component_table(altitudes_m, speeds_m_s, from_directions_rad, 1, method)) {}

Vec3 TableWind::velocity_ned_m_s(double alt_geometric_m, double /*t_s*/) const {
  return {north_m_s_(alt_geometric_m), east_m_s_(alt_geometric_m), 0.0};
}

}  // namespace simspace::env
