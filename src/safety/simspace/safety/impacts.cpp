#include "simspace/safety/impacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "simspace/math/frames.hpp"
#include "simspace/safety/drag_models.hpp"

namespace simspace::safety {
namespace {

/// The drag scale factors and cross-track velocity changes [m/s] of the footprint's flights.
struct Dispersion {
  double drag_scale;
  double cross_track_m_s;
};
constexpr std::array<Dispersion, 4> k_dispersions = {Dispersion{0.8, 0.0}, Dispersion{1.2, 0.0},
                                                     Dispersion{1.0, -1.0}, Dispersion{1.0, 1.0}};

/// Unit vector of r x v_rel in ECI: horizontal, normal to the earth-relative velocity.
Vec3 cross_track_eci(const BallisticState& s, double rotation_rate_rad_s) {
  const Vec3 v_rel = s.v_eci_m_s - Vec3(0, 0, rotation_rate_rad_s).cross(s.r_eci_m);
  const Vec3 c = s.r_eci_m.cross(v_rel);
  return c.norm() > 0 ? Vec3(c.normalized()) : Vec3::Zero();
}

/// Along-range and cross-range (up x along) unit vectors at the impact, ECEF: along is the
/// horizontal direction from the separation point (`r_sep_ecef_m`) to the impact, else that of
/// the impact velocity, else north (a part dropped at rest).
std::pair<Vec3, Vec3> impact_axes(const ImpactPoint& p, const Vec3& r_sep_ecef_m) {
  const Mat3 c_ned = math::dcm_ned_from_ecef(p.latitude_rad, p.longitude_rad);
  const Vec3 north = c_ned.row(0).transpose(), up = -c_ned.row(2).transpose();
  auto horizontal = [&](const Vec3& w) { return Vec3(w - up * up.dot(w)); };
  Vec3 along = horizontal(p.r_ecef_m - r_sep_ecef_m);
  if (along.norm() < 1.0) along = horizontal(p.v_ecef_m_s);
  along = along.norm() > 1e-3 ? Vec3(along.normalized()) : north;
  return {along, up.cross(along)};
}

}  // namespace

Footprint part_footprint(const ImpactPredictor& predictor, const PartImpact& part) {
  Footprint f;
  if (!part.impact.exists) return f;
  const BallisticEnvironment& env = predictor.environment();
  const double era_sep = math::earth_rotation_angle_rad(
      part.separation.t_s, env.rotation_rate_rad_s, env.rotation_angle_at_epoch_rad);
  const auto [along, cross] =
      impact_axes(part.impact, math::dcm_ecef_from_eci(era_sep) * part.separation.r_eci_m);
  const Vec3 c_eci = cross_track_eci(part.separation, env.rotation_rate_rad_s);
  const Mat3 c_ned = math::dcm_ned_from_ecef(part.impact.latitude_rad, part.impact.longitude_rad);
  f.along_bearing_rad = std::atan2(c_ned.row(1).dot(along), c_ned.row(0).dot(along));
  f.along_range_half_width_m = 0.0;
  f.cross_range_half_width_m = 0.0;
  for (const Dispersion& d : k_dispersions) {
    const DebrisDrag drag(part.debris, part.reference_area_m2, d.drag_scale);
    BallisticState start = part.separation;
    start.v_eci_m_s += d.cross_track_m_s * c_eci;
    const ImpactPoint p = predictor.fly(start, part.mass_kg, &drag);
    if (!p.exists) continue;
    const Vec3 offset = p.r_ecef_m - part.impact.r_ecef_m;
    f.along_range_half_width_m = std::max(f.along_range_half_width_m, std::abs(offset.dot(along)));
    f.cross_range_half_width_m = std::max(f.cross_range_half_width_m, std::abs(offset.dot(cross)));
  }
  f.computed = true;
  return f;
}

}  // namespace simspace::safety
