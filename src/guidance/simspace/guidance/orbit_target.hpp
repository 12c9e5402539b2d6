#pragma once
/// Targets of the explicit guidance as a mission states them (docs/guidance.md, "Explicit
/// guidance"): an insertion state, or an orbit by its perigee and apogee altitudes, with the
/// orbit plane by inclination and, optionally, right ascension of the ascending node; and the
/// conversions to the InsertionTarget the solver meets.

#include <optional>
#include <string>
#include <utility>

#include "simspace/env/gravity.hpp"
#include "simspace/guidance/explicit_guidance.hpp"
#include "simspace/math/types.hpp"

namespace simspace::guidance {

/// What an explicitly guided burn must reach. Altitudes are above the equatorial radius (as
/// the final orbit's perigee and apogee altitudes are written); angles in ECI.
struct GuidanceTarget {
  enum class Kind {
    insertion,  ///< altitude, speed and flight-path angle at cut-off
    orbit,      ///< perigee and apogee; the insertion point free, or at insertion_altitude
  };
  Kind kind = Kind::orbit;
  double altitude_m = 0.0;         ///< insertion: altitude at cut-off [m]
  double speed_m_s = 0.0;          ///< insertion: inertial speed at cut-off [m/s]
  double flight_path_rad = 0.0;    ///< insertion: inertial flight-path angle at cut-off [rad]
  double perigee_altitude_m = 0.0;  ///< orbit [m]
  double apogee_altitude_m = 0.0;   ///< orbit [m], >= perigee
  /// orbit: where the burn ends, in [perigee, apogee] (ascending branch); empty: where the
  /// guidance finds best (orbit_target).
  std::optional<double> insertion_altitude_m;
  /// orbit: the perigee and apogee are those the vehicle flies through after cut-off in the
  /// mission's gravity (a J2 field moves the osculating apsides of a coast by kilometres),
  /// not the osculating ones at cut-off.
  bool flown_apsides = false;
  double inclination_rad = 0.0;    ///< of the target plane, [0, pi]
  std::optional<double> raan_rad;  ///< of the target plane; empty: through the vehicle
};

/// The explicit guidance of one phase.
struct ExplicitGuidanceConfig {
  GuidanceTarget target;
  double cycle_s = 1.0;   ///< guidance cycle: the solution is recomputed this often [s], > 0
  /// Below this time to go the last solution is kept to cut-off (the solution's sensitivity
  /// grows without bound as t_go -> 0) [s], >= 0.
  double freeze_s = 5.0;
  double roll_rad = 0.0;  ///< roll of the commanded attitude about the thrust direction
  /// Multi-stage guidance: the name of a later phase, ending on the guidance's cut-off, to
  /// which the guided flight goes on. The prediction then flies this phase's engines to their
  /// end and each phase up to that one (coasts, jettisons, later stages' burns) before the
  /// free burn. Empty: this phase's burn is the one the guidance cuts off.
  std::string through_phase;
  ExplicitGuidanceOptions options;
};

/// Speed and flight-path angle at radius r on the orbit of perigee radius rp and apogee
/// radius ra (vis-viva v^2 = mu (2/r - 1/a), cos(gamma) = h / (r v), h^2 = mu a (1 - e^2)),
/// the ascending branch (gamma >= 0). InputError ("target") when r is outside [rp, ra].
InsertionTarget insertion_on_orbit(double rp_m, double ra_m, double r_m, double mu_m3_s2);

/// The solver's target of an orbit of perigee radius rp and apogee radius ra: the energy
/// -mu / (rp + ra) at a free insertion point, with the angular momentum
/// sqrt(2 mu rp ra / (rp + ra)) (Kind::orbit) or, for a circular orbit (rp = ra), at an apsis
/// (Kind::apsis: the nearest orbit of that energy the burn can end on, circular when it ends
/// at r = rp). The plane normal is left for the caller.
InsertionTarget orbit_target(double rp_m, double ra_m, double mu_m3_s2);

/// The smallest and largest radius [m] of the ballistic flight from (r, v) over one two-body
/// period in `gravity` (Runge-Kutta-Nystrom at `step_s`, each extreme refined by the cubic
/// Hermite interpolant of |r| over its step): the apsides a coast after cut-off flies through.
std::pair<double, double> flown_apsides(const Vec3& r_m, const Vec3& v_m_s,
                                        const env::Gravity& gravity, double mu_m3_s2,
                                        double step_s = 5.0);

/// Unit normal (along r x v) of the plane of inclination i and RAAN Omega:
/// (sin i sin Omega, -sin i cos Omega, cos i).
Vec3 plane_normal(double inclination_rad, double raan_rad);

/// The plane of inclination i through the position r: of the two (ascending and descending
/// passes), the one whose normal is nearest the current r x v. Empty when no such plane
/// exists (|latitude| of r above i, or i = 0 off the equator).
std::optional<Vec3> plane_through(const Vec3& r_m, const Vec3& v_m_s, double inclination_rad);

}  // namespace simspace::guidance
