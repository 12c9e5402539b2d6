#include "simspace/safety/zones.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "simspace/core/constants.hpp"

namespace simspace::safety {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

/// An angle wrapped into (-pi, pi].
double wrapped(double a_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  double w = std::fmod(a_rad + std::numbers::pi, two_pi);
  if (w <= 0.0) w += two_pi;
  return w - std::numbers::pi;
}

/// Signed distance [rad] from the ray at bearing 0 (d measured toward the inside) of a point at
/// angular range s and relative bearing d: the cross-track angle, or the range beyond 90 deg.
double from_ray_rad(double s_rad, double d_rad) {
  if (std::abs(d_rad) <= 0.5 * std::numbers::pi) {
    return std::asin(std::sin(s_rad) * std::sin(d_rad));
  }
  return d_rad > 0.0 ? s_rad : -s_rad;
}

/// Accumulates margins of one zone over time and records the stretches below zero.
class MarginTrack {
 public:
  MarginTrack(const std::string& zone, const std::string& kind, const std::string& what,
              ZoneReport& report)
      : zone_(zone), kind_(kind), what_(what), report_(report) {}
  void add(double t_s, double margin_m) {
    least_ = std::isnan(least_) ? margin_m : std::min(least_, margin_m);
    if (margin_m < 0.0) {
      if (!open_) report_.violations.push_back({zone_, kind_, what_, t_s, t_s, margin_m});
      open_ = true;
      ZoneViolation& v = report_.violations.back();
      v.t_end_s = t_s;
      v.worst_m = std::min(v.worst_m, margin_m);
    } else {
      open_ = false;
    }
  }
  void gap() { open_ = false; }  ///< a sample the zone does not apply to ends a stretch
  double least() const { return least_; }

 private:
  std::string zone_, kind_, what_;
  ZoneReport& report_;
  bool open_ = false;
  double least_ = k_nan;
};

double combine(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return std::min(a, b);
}

void check_corridor(const Corridor& c, std::span<const TraceSample> trace, ZoneReport& r) {
  MarginTrack track(c.name, "corridor", "iip", r);
  for (const TraceSample& s : trace) {
    if (s.exists && c.applies_to(s.iip)) {
      track.add(s.t_s, c.margin_m(s.iip));
    } else {
      track.gap();
    }
  }
  r.margins.push_back({c.name, "corridor", track.least()});
}

void check_keep_out(const KeepOutZone& z, std::span<const TraceSample> trace,
                    std::span<const ImpactSite> impacts, ZoneReport& r) {
  MarginTrack track(z.name, "keep_out", "iip", r);
  for (const TraceSample& s : trace) {
    if (s.exists) {
      track.add(s.t_s, -z.polygon.signed_distance_m(s.iip));
    } else {
      track.gap();
    }
  }
  double least = track.least();
  for (const ImpactSite& i : impacts) {
    MarginTrack one(z.name, "keep_out", i.part, r);
    one.add(i.t_s, -z.polygon.signed_distance_m(i.point));
    least = combine(least, one.least());
  }
  r.margins.push_back({z.name, "keep_out", least});
}

void check_drop_zone(const DropZone& z, std::span<const ImpactSite> impacts, ZoneReport& r) {
  const auto it = std::find_if(impacts.begin(), impacts.end(),
                               [&](const ImpactSite& i) { return i.part == z.part; });
  if (it == impacts.end()) {
    r.violations.push_back({z.name, "drop_zone", z.part, k_nan, k_nan, k_nan});
    r.margins.push_back({z.name, "drop_zone", k_nan});
    return;
  }
  MarginTrack track(z.name, "drop_zone", z.part, r);
  track.add(it->t_s, z.polygon.signed_distance_m(it->point));
  r.margins.push_back({z.name, "drop_zone", track.least()});
}

}  // namespace

double Corridor::margin_m(const GeoPoint& p) const {
  if (polygon) return polygon->signed_distance_m(p);
  const double s_rad = great_circle_distance_m(site, p) / constants::k_earth_mean_radius_m;
  const double bearing = initial_bearing_rad(site, p);
  const double from_min = from_ray_rad(s_rad, wrapped(bearing - azimuth_min_rad));
  const double from_max = from_ray_rad(s_rad, wrapped(azimuth_max_rad - bearing));
  return std::min(from_min, from_max) * constants::k_earth_mean_radius_m;
}

bool Corridor::applies_to(const GeoPoint& p) const {
  const double range_m = great_circle_distance_m(site, p);
  return range_m >= from_range_m && range_m <= until_range_m;
}

ZoneReport check_zones(const Zones& zones, std::span<const TraceSample> trace,
                       std::span<const ImpactSite> impacts) {
  ZoneReport report;
  for (const Corridor& c : zones.corridors) check_corridor(c, trace, report);
  for (const KeepOutZone& z : zones.keep_out) check_keep_out(z, trace, impacts, report);
  for (const DropZone& z : zones.drop_zones) check_drop_zone(z, impacts, report);
  return report;
}

}  // namespace simspace::safety
