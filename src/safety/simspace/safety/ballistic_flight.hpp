#pragma once
/// Thrust-free flight of a point mass to the ground: the flight of the instantaneous impact
/// point and of every jettisoned part (docs/range-safety.md, "Ballistic flight").
///
/// Equations, in ECI (non-rotating, z along the earth's spin axis) [m, m/s, s]:
///   dr/dt = v,   dv/dt = g(r) - (D / m) v_air / |v_air|,   D = 0.5 rho |v_air|^2 C_D S,
///   v_air = v - omega_e x r - C_eci_ned w_ned(h, t),
/// with g the mission's gravitation (env::Gravity: point mass, zonal J2..J4), rho and the speed
/// of sound from its atmosphere at the geodetic altitude h, w_ned its wind, and C_D S from a
/// DragModel (none: vacuum). The ground is the reference ellipsoid, h = 0, crossed where
/// G(r) = (x^2 + y^2) / a^2 + z^2 / b^2 - 1 falls through zero: G is a function of the ECI
/// position alone (the ellipsoid is axisymmetric about z), so the earth's rotation enters only
/// the air-relative velocity and the impact's ECEF position (impact_point.hpp).
///
/// Integrator: the Dormand-Prince 5(4) pair (Dormand & Prince, J. Comp. Appl. Math. 6, 1980;
/// Hairer, Norsett & Wanner, Solving ODEs I, table II.5.2) with the standard step control
/// (ibid. II.4), on a fixed-size state; the crossing is bracketed by the accepted steps,
/// located on the step's continuous extension (the pair's fourth-order dense output, ibid.
/// II.6) by regula falsi, and refined by Newton steps on G along the local Taylor expansion
/// r + v dt + a dt^2 / 2 from there. Allocation-free unless a track is asked for.

#include <vector>

#include "simspace/env/atmosphere.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/env/wind.hpp"
#include "simspace/math/geodetic.hpp"
#include "simspace/math/types.hpp"

namespace simspace::safety {

/// The environment a ballistic body flies through (borrowed pointers; the mission owns them).
struct BallisticEnvironment {
  const env::Gravity* gravity = nullptr;        ///< required
  const env::Atmosphere* atmosphere = nullptr;  ///< null: vacuum
  const env::Wind* wind = nullptr;              ///< null: still air
  math::Ellipsoid shape = math::Ellipsoid::wgs84();
  double rotation_rate_rad_s = 0.0;          ///< omega_e
  double rotation_angle_at_epoch_rad = 0.0;  ///< ECEF x from ECI x at mission time 0
  /// GM of the central term [m^3/s^2], for the orbit test of the impact predictor.
  double mu_m3_s2 = 3.986004418e14;
};

/// The air a body flies through at one instant.
struct AirState {
  double mach = 0.0;          ///< |v_air| / a [-]
  double qbar_pa = 0.0;       ///< 0.5 rho |v_air|^2 [Pa]
  double airspeed_m_s = 0.0;  ///< |v_air| [m/s]
  double altitude_m = 0.0;    ///< geodetic altitude [m]
};

/// The drag of a body: C_D S [m^2] in the air `air`. Implementations are immutable.
class DragModel {
 public:
  virtual ~DragModel();
  /// C_D S [m^2], >= 0.
  virtual double drag_area_m2(const AirState& air) const = 0;
};

/// A point of a ballistic flight: mission time, ECI position and inertial velocity.
struct BallisticState {
  double t_s = 0.0;
  Vec3 r_eci_m = Vec3::Zero();
  Vec3 v_eci_m_s = Vec3::Zero();
};

/// Step control of a ballistic flight.
struct BallisticOptions {
  double rel_tol = 1e-8;          ///< relative error per step [-]
  double abs_tol_m = 1e-1;        ///< absolute error per step, position [m] (velocity: /100 s)
  double first_step_s = 100.0;    ///< first step tried [s]
  double max_step_s = 1000.0;     ///< largest step [s]
  double max_duration_s = 2.0e4;  ///< the flight gives up (no crossing) after this [s]
};

/// Where a ballistic flight ended.
struct GroundCrossing {
  bool reached = false;       ///< the ellipsoid was crossed within max_duration_s
  BallisticState state;       ///< at the crossing (or where the flight gave up)
  int steps = 0;              ///< accepted steps
  int evaluations = 0;        ///< acceleration evaluations
  double first_step_s = 0.0;  ///< size of the first accepted step [s] (a hint for a next flight)
};

/// The ellipsoid function G(r) = (x^2 + y^2) / a^2 + z^2 / b^2 - 1 of header comment: < 0
/// inside, 0 on, > 0 outside the ellipsoid.
double ellipsoid_function(const Vec3& r_m, const math::Ellipsoid& shape);

/// The air at (t, r, v) and the body's acceleration from gravity and drag [m/s^2, ECI];
/// `drag` null or `mass_kg` <= 0: gravity only.
Vec3 ballistic_acceleration(const BallisticEnvironment& env, const DragModel* drag, double mass_kg,
                            double t_s, const Vec3& r_eci_m, const Vec3& v_eci_m_s);

/// Flies `start` to the ground (header comment). `track`, if given, receives the state at
/// every accepted step and at the crossing.
GroundCrossing fly_to_ground(const BallisticEnvironment& env, const BallisticState& start,
                             double mass_kg, const DragModel* drag,
                             const BallisticOptions& options = {},
                             std::vector<BallisticState>* track = nullptr);

}  // namespace simspace::safety
