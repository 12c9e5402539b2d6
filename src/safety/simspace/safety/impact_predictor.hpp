#pragma once
/// The instantaneous impact point (IIP): where a body would land if its thrust stopped now,
/// flown thrust-free in the mission's own gravity (J2 where the mission has it) over the
/// rotating earth to the reference ellipsoid (ballistic_flight.hpp), in vacuum or with drag
/// (docs/range-safety.md, "Instantaneous impact point").
///
/// No impact: a state whose osculating two-body orbit (GM of the environment) escapes
/// (v^2/2 - mu/r >= 0), or whose perigee radius exceeds the equatorial radius by more than
/// k_orbit_margin_m, or that does not reach the ground within one orbital period (the flight
/// of a near orbit whose perigee dips inside the margin), and a state that is not finite (a row
/// of a run that failed numerically). Its ImpactPoint has exists = false and NaN fields.

#include <limits>

#include "simspace/math/geodetic.hpp"
#include "simspace/safety/ballistic_flight.hpp"

namespace simspace::safety {

/// A perigee this far above the equatorial radius [m] cannot come down within a revolution:
/// J2's short-period change of the radius of a low orbit is below 10 km (Vallado, Fundamentals
/// of Astrodynamics and Applications, 4th ed., §9.6), and a revolution in vacuum does not decay.
inline constexpr double k_orbit_margin_m = 50.0e3;

/// Where and how a ballistic flight meets the ellipsoid.
struct ImpactPoint {
  static constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
  bool exists = false;                   ///< false: no impact (in orbit, escaping)
  double latitude_rad = k_nan;           ///< geodetic latitude of the impact [rad]
  double longitude_rad = k_nan;          ///< longitude of the impact [rad], (-pi, pi]
  double impact_time_s = k_nan;          ///< mission time of the impact [s]
  double time_of_flight_s = k_nan;       ///< from the start state to the impact [s]
  double speed_m_s = k_nan;              ///< earth-relative speed at the impact [m/s]
  double flight_path_angle_rad = k_nan;  ///< earth-relative, above the local horizontal [rad]
  double range_m = k_nan;                ///< ground range from the launch site [m] (ground_range_m)
  Vec3 r_ecef_m = Vec3::Constant(k_nan);    ///< impact position, ECEF [m]
  Vec3 v_ecef_m_s = Vec3::Constant(k_nan);  ///< earth-relative velocity at impact, ECEF [m/s]
};

/// Great-circle distance [m] between two geodetic points on the sphere of the IUGG mean radius
/// R1 (constants::k_earth_mean_radius_m), by the haversine formula on the geodetic latitudes.
/// Against the geodesic on the WGS-84 ellipsoid it errs by at most about 0.5 % of the range (the
/// meridian radius of curvature varies from 6335 to 6400 km, R1 = 6371 km).
double ground_range_m(const math::Geodetic& from, const math::Geodetic& to);

/// Predicts impact points in one environment, ranges from one launch site.
class ImpactPredictor {
 public:
  /// `env.gravity` required (InputError otherwise).
  ImpactPredictor(BallisticEnvironment env, math::Geodetic launch_site,
                  BallisticOptions options = {});

  /// The vacuum IIP of `state` (inertial position and velocity at a mission time).
  /// `step_hint_s`, if given and > 0, is the first step tried, and receives the first step the
  /// flight accepted: a trace passes it from row to row, whose flights are alike, and saves
  /// the rejected steps of a cold start.
  ImpactPoint vacuum(const BallisticState& state, double* step_hint_s = nullptr) const;
  /// The IIP with drag C_D S from `drag` on a body of `mass_kg` > 0; `step_hint_s` as vacuum.
  ImpactPoint with_drag(const BallisticState& state, double mass_kg, const DragModel& drag,
                        double* step_hint_s = nullptr) const;
  /// The impact of a flight from `state` (null drag: vacuum); `track` as fly_to_ground,
  /// `step_hint_s` as vacuum.
  ImpactPoint fly(const BallisticState& state, double mass_kg, const DragModel* drag,
                  std::vector<BallisticState>* track = nullptr,
                  double* step_hint_s = nullptr) const;

  /// True when `state` cannot come down (header comment); `period_s` receives the osculating
  /// period [s] of a bound orbit (infinity otherwise).
  bool cannot_impact(const BallisticState& state, double& period_s) const;

  const BallisticEnvironment& environment() const noexcept { return env_; }  ///< its environment
  const BallisticOptions& options() const noexcept { return options_; }      ///< step control

 private:
  ImpactPoint impact_of(const BallisticState& start, const GroundCrossing& end) const;

  BallisticEnvironment env_;
  math::Geodetic site_;
  BallisticOptions options_;
};

}  // namespace simspace::safety
