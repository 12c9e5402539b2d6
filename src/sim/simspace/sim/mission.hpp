#pragma once
/// A mission as plain configuration: the environment, the vehicle, the initial state and the
/// sequence of phases, each with its bucket of data (paper §2.6, the MATS bucket concept).
/// Built by io from a mission file, or directly in code; run by sim::run_mission.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/env/wind.hpp"
#include "simspace/guidance/control.hpp"
#include "simspace/guidance/orbit_target.hpp"
#include "simspace/guidance/steering.hpp"
#include "simspace/math/geodetic.hpp"
#include "simspace/ode/integrate.hpp"
#include "simspace/ode/stepper.hpp"
#include "simspace/vehicle/aerodynamics.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::sim {

/// Degrees of freedom of the equations of motion.
enum class Dof {
  three,  ///< point mass; the attitude is the guidance command (fast runs, optimisation)
  six,    ///< rigid body: attitude quaternion and body rates integrated, control moments
};

/// Earth, gravity, atmosphere and wind of a run (paper §2.1, §2.4). All shared, immutable.
struct EnvironmentConfig {
  math::Ellipsoid shape = math::Ellipsoid::wgs84();  ///< figure of the earth
  double rotation_rate_rad_s = 7.292115e-5;          ///< omega_e; 0 for a non-rotating earth
  double rotation_angle_at_epoch_rad = 0.0;     ///< ECEF x from ECI x at t = 0 (0: frames agree)
  std::shared_ptr<const env::Gravity> gravity;  ///< required
  /// GM of the central term [m^3/s^2], used for the osculating elements of the outputs.
  double mu_m3_s2 = 3.986004418e14;
  std::shared_ptr<const env::Atmosphere> atmosphere;  ///< null: vacuum everywhere
  std::shared_ptr<const env::Wind> wind;              ///< null: still air
};

/// The launch site and the frames built on it (docs/conventions.md).
struct LaunchConfig {
  math::Geodetic site;              ///< launch point; the launch frames have their origin here
  double azimuth_rad = 0.0;         ///< launch azimuth, from north toward east
  math::Geodetic tracking_station;  ///< radar station rotating with the earth (eq. 35-36)
};

/// Where the vehicle starts, relative to the rotating earth.
struct InitialStateConfig {
  math::Geodetic position;                ///< geodetic position of the body reference point
  Vec3 velocity_ned_m_s = Vec3::Zero();   ///< earth-relative velocity, local NED
  Vec3 velocity_body_m_s = Vec3::Zero();  ///< earth-relative velocity, body axes (added)
  Vec3 euler_ned_rad = Vec3::Zero();      ///< 3-2-1 yaw, pitch, roll from local NED to body
  Vec3 omega_body_rad_s = Vec3::Zero();   ///< body rates, body axes
  bool omega_relative_to_earth = true;    ///< true: rates relative to ECEF; false: to ECI
};

/// How a phase is integrated: a method of the integration bank by name and its settings.
struct IntegratorConfig {
  std::string method = "rk4";   ///< a name from ode::stepper_names()
  ode::StepperOptions options;  ///< step (fixed, or initial), tolerances, step limits
};

/// What can end a phase (paper §2.6). The first condition met ends the phase; its crossing
/// is located on the integrator's dense output, not stepped over.
struct EndCondition {
  enum class Kind {
    mission_time,       ///< mission time reaches value [s]
    phase_time,         ///< time in phase reaches value [s]
    altitude,           ///< geometric altitude crosses value [m]
    inertial_speed,     ///< |v_eci| crosses value [m/s]
    relative_speed,     ///< earth-relative speed crosses value [m/s]
    mach,               ///< Mach number crosses value
    dynamic_pressure,   ///< qbar crosses value [Pa]
    flight_path_angle,  ///< earth-relative flight-path angle crosses value [rad]
    burnout,            ///< motor `motor` burns out (curve ended or propellant gone)
    apogee,             ///< radial velocity falls through zero
    variable,           ///< flight variable `variable` (scalar) crosses value
    // Osculating two-body elements of (r, v) with environment.mu (docs/mission-format.md):
    apogee_altitude,    ///< apogee radius minus the equatorial radius crosses value [m]
    perigee_altitude,   ///< perigee radius minus the equatorial radius crosses value [m]
    semi_major_axis,    ///< a crosses value [m] (a hyperbola's a < 0)
    specific_energy,    ///< v^2 / 2 - mu / r crosses value [J/kg]
    eccentricity,       ///< e crosses value
    inclination,        ///< i crosses value [rad]
    guidance_cutoff,    ///< the phase's explicit guidance cuts its engines off (target reached)
    heat_flux,          ///< free-molecular heat flux rho |v_air|^3 / 2 crosses value [W/m^2]
  };
  Kind kind = Kind::phase_time;
  double value = 0.0;
  ode::Direction direction = ode::Direction::either;  ///< for crossings; time kinds ignore it
  std::string motor;                                  ///< for burnout
  std::string variable;  ///< for Kind::variable: a scalar flight variable name
  std::string label;     ///< how reports name it, e.g. "end.altitude"
};

/// Something that happens inside a phase, once, when its condition is met (a fairing dropped
/// when the heat flux falls below a limit, an engine lit at an altitude), without ending the
/// phase. Its condition is any end condition but a guidance cut-off; its actions are those of
/// a phase start, applied in the same order (jettison, cut off, ignite).
struct PhaseEvent {
  EndCondition when;
  std::vector<std::string> jettison;
  std::vector<std::string> cut_off;
  std::vector<std::string> ignite;
};

/// One phase and its bucket: the data that only this phase needs.
struct PhaseConfig {
  std::string name;
  std::vector<std::string> ignite;    ///< motors ignited at phase start
  std::vector<std::string> cut_off;   ///< motors shut down at phase start
  std::vector<std::string> jettison;  ///< stages and items dropped at phase start
  /// Commanded attitude. Required in 3-DOF; in 6-DOF null means no command (free body).
  std::shared_ptr<const guidance::SteeringLaw> steering;
  /// Explicit closed-loop guidance (its steering is then a guidance::ExplicitSteering, which
  /// follows the program the guidance cycles compute; sim/guidance_cycle.hpp); null: none.
  std::shared_ptr<const guidance::ExplicitGuidanceConfig> explicit_guidance;
  /// Control law (6-DOF only); null: no control forces or moments.
  std::shared_ptr<const guidance::ControlLaw> control;
  /// Aerodynamic model of this phase; null: no aerodynamic forces.
  std::shared_ptr<const vehicle::AeroModel> aero;
  IntegratorConfig integrator;
  std::vector<EndCondition> end;  ///< at least one unless the phase is the last one
  std::vector<PhaseEvent> events;  ///< in-phase events (each fires at most once)
  bool jet_damping = true;        ///< 6-DOF: jet-damping force and moment (eq. 26)
};

/// The most integrator steps one phase may take, adaptive steps too (a run that reaches it
/// stops with "step limit reached", StopReason::numerical). The mission loader refuses a fixed
/// step that would need more than this over max_time. At a few microseconds a step (3-DOF) to
/// tens (6-DOF), the limit is reached in seconds to minutes, never hours.
inline constexpr long k_max_steps_per_phase = 10'000'000;

/// The most rows of the output grid (max_time / output interval) a mission may ask for; the
/// mission loader refuses more. A row holds every trajectory column: a million rows are about
/// 0.6 GB in memory and 0.9 GB of CSV.
inline constexpr double k_max_output_rows = 1'000'000.0;

/// Run-wide settings.
struct SimulationConfig {
  Dof dof = Dof::six;
  /// The step limit of each phase (k_max_steps_per_phase; tests lower it).
  long max_steps_per_phase = k_max_steps_per_phase;
  double max_time_s = 10000.0;     ///< the run stops here whatever the phase
  double output_interval_s = 1.0;  ///< CSV interval (plus every event instant); 0: events only
  double event_time_tol_s = 1e-6;  ///< event location tolerance
  bool stop_at_ground_impact = true;
  /// Time constant of the thrust-vector gimbal actuators [s] (6-DOF): a first-order lag
  /// toward the control law's command, within its angle and rate limits.
  double actuator_time_constant_s = 0.02;
  /// 6-DOF: whether the rotational equation carries the -dI/dt w term of a body of varying
  /// inertia (dynamics::angular_acceleration_body; the physics is in rigid_body.hpp). true is
  /// the complete variable-mass equation, which together with jet damping gives the net
  /// damping mdot (l_e^2 - k^2); false integrates I w' = M - w x (I w), as simulations that
  /// "integrate accelerations from forces and moments" do (the NESC check-case frameworks).
  bool inertia_rate_term = true;
};

/// Everything a run needs.
struct MissionConfig {
  std::string name;
  EnvironmentConfig environment;
  std::shared_ptr<const vehicle::Vehicle> vehicle;
  LaunchConfig launch;
  InitialStateConfig initial;
  SimulationConfig simulation;
  std::vector<PhaseConfig> phases;
  /// Where the keys that configure the flight's models were written (file, line), by key path:
  /// "environment.atmosphere", "phases[1].guidance", "vehicle.stages[0].motors[1]", and
  /// "vehicle.aerodynamics.<name>" for the aerodynamic model called <name>. Filled by the
  /// mission reader, for run-time reports (flight_diagnosis.hpp); empty for missions built in
  /// code. Keys left at their defaults have no entry.
  std::map<std::string, SourceLocation> input_locations;
};

/// Whether `phase` has an end condition of `kind`.
inline bool ends_on(const PhaseConfig& phase, EndCondition::Kind kind) {
  return std::any_of(phase.end.begin(), phase.end.end(),
                     [kind](const EndCondition& c) { return c.kind == kind; });
}

/// The index of the first phase called `name` after phase `phase` of `mission`; empty when
/// none is.
inline std::optional<std::size_t> later_phase(const MissionConfig& mission, std::size_t phase,
                                              const std::string& name) {
  for (std::size_t q = phase + 1; q < mission.phases.size(); ++q) {
    if (mission.phases[q].name == name) return q;
  }
  return std::nullopt;
}

}  // namespace simspace::sim
