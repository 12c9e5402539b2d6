#include "simspace/safety/impact_predictor.hpp"

#include <algorithm>
#include <cmath>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/safety/geo_polygon.hpp"

namespace simspace::safety {

double ground_range_m(const math::Geodetic& from, const math::Geodetic& to) {
  return great_circle_distance_m({from.lat_rad, from.lon_rad}, {to.lat_rad, to.lon_rad});
}

ImpactPredictor::ImpactPredictor(BallisticEnvironment env, math::Geodetic launch_site,
                                 BallisticOptions options)
    : env_(env), site_(launch_site), options_(options) {
  if (env_.gravity == nullptr) throw InputError("gravity", "the impact predictor needs a gravity");
}

bool ImpactPredictor::cannot_impact(const BallisticState& s, double& period_s) const {
  const double mu = env_.mu_m3_s2;
  const double r = s.r_eci_m.norm();
  const double energy = 0.5 * s.v_eci_m_s.squaredNorm() - mu / r;
  period_s = std::numeric_limits<double>::infinity();
  if (energy >= 0.0) return true;
  const double a = -mu / (2.0 * energy);
  const double h2 = s.r_eci_m.cross(s.v_eci_m_s).squaredNorm();
  const double e = std::sqrt(std::max(0.0, 1.0 - h2 / (mu * a)));
  period_s = constants::k_two_pi * std::sqrt(a * a * a / mu);
  return a * (1.0 - e) > env_.shape.a_m + k_orbit_margin_m;
}

ImpactPoint ImpactPredictor::vacuum(const BallisticState& state, double* step_hint_s) const {
  return fly(state, 0.0, nullptr, nullptr, step_hint_s);
}

ImpactPoint ImpactPredictor::with_drag(const BallisticState& state, double mass_kg,
                                       const DragModel& drag, double* step_hint_s) const {
  return fly(state, mass_kg, &drag, nullptr, step_hint_s);
}

ImpactPoint ImpactPredictor::fly(const BallisticState& state, double mass_kg, const DragModel* drag,
                                 std::vector<BallisticState>* track, double* step_hint_s) const {
  // A row of a run that failed numerically may hold NaN: no impact, rather than an exception.
  if (!state.r_eci_m.allFinite() || !state.v_eci_m_s.allFinite()) return {};
  double period_s = 0.0;
  if (cannot_impact(state, period_s)) return {};
  BallisticOptions o = options_;
  o.max_duration_s = std::min(o.max_duration_s, period_s);
  if (step_hint_s != nullptr && *step_hint_s > 0) o.first_step_s = *step_hint_s;
  const GroundCrossing end = fly_to_ground(env_, state, mass_kg, drag, o, track);
  if (step_hint_s != nullptr && end.steps > 0) *step_hint_s = end.first_step_s;
  return end.reached ? impact_of(state, end) : ImpactPoint{};
}

ImpactPoint ImpactPredictor::impact_of(const BallisticState& start,
                                       const GroundCrossing& end) const {
  const BallisticState& s = end.state;
  const double era = math::earth_rotation_angle_rad(s.t_s, env_.rotation_rate_rad_s,
                                                    env_.rotation_angle_at_epoch_rad);
  const math::PosVel ecef =
      math::ecef_from_eci({s.r_eci_m, s.v_eci_m_s}, era, env_.rotation_rate_rad_s);
  const math::Geodetic g = math::geodetic_from_ecef(ecef.r_m, env_.shape);
  const Vec3 v_ned = math::dcm_ned_from_ecef(g.lat_rad, g.lon_rad) * ecef.v_m_s;
  ImpactPoint p;
  p.exists = true;
  p.latitude_rad = g.lat_rad;
  p.longitude_rad = g.lon_rad;
  p.impact_time_s = s.t_s;
  p.time_of_flight_s = s.t_s - start.t_s;
  p.speed_m_s = v_ned.norm();
  p.flight_path_angle_rad =
      p.speed_m_s > 0 ? std::asin(std::clamp(-v_ned.z() / p.speed_m_s, -1.0, 1.0)) : 0.0;
  p.range_m = ground_range_m(site_, {g.lat_rad, g.lon_rad, 0.0});
  p.r_ecef_m = ecef.r_m;
  p.v_ecef_m_s = ecef.v_m_s;
  return p;
}

}  // namespace simspace::safety
