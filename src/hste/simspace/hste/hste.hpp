#pragma once
/// The high speed trajectory equations (HSTE, Bingham 1964) of the SIMSPACE II paper §3.1,
/// eq. 45-46: planar point-mass ascent over a spherical, non-rotating earth, with the earth's
/// rotation added as a velocity increment at first-stage burnout.
///
/// State x = [V, gamma, h, s, m]: speed V [m/s], flight-path angle gamma [rad] above the local
/// horizontal, altitude h [m], downrange arc s = R0 phi [m] on the surface (phi the downrange
/// angle), mass m [kg]. With r = R0 + h, g = g0 (R0 / r)^2, thrust T, drag D:
///   dV/dt     = (T cos alpha - D) / m - g sin gamma
///   dgamma/dt = T sin alpha / (m V) + (V / r - g / V) cos gamma
///   dh/dt     = V sin gamma,   ds/dt = V cos gamma R0 / r,   dm/dt = -mdot
/// alpha is the angle from the velocity to the thrust axis, POSITIVE TOWARD THE LOCAL VERTICAL
/// (thrust above the velocity raises gamma). Eq. 45 as printed has two slips: its dV/dt lacks
/// the 1/m on T cos alpha - D, and its dgamma/dt carries -T sin alpha / (m V), i.e. it
/// measures alpha the other way (or has a sign slip); we use the signs above.
///
/// Thrust: T = mdot g0 Isp, Isp = Ivac - (Ivac - Isl) p / p_sl (paper §3.1), p the ambient
/// pressure, p_sl = 101 325 Pa. Drag: D = 1/2 rho V^2 S CD, CD constant or a table over Mach.
/// Per stage the mass flow is constant, so burnout is the event m = m_burnout.
///
/// Profile: (1) vertical rise for t_v (gamma held at 90 deg), (2) pitch-over for t_p at a
/// constant angle of attack -alpha_p (thrust tilted downrange), (3) gravity turn (alpha = 0)
/// to first-stage burnout, where eq. 46 adds the earth's rotation:
///   V_x = V cos gamma + Omega R0 cos i,  V_y = V sin gamma,  V <- |V|,  gamma <- atan2(V_y, V_x)
/// and the first stage is dropped, (4) linear tangent steering tan psi = A - B tau from then on,
/// tau = time since first-stage burnout [s]. psi is the thrust attitude above the LAUNCH
/// HORIZONTAL: the local horizontal at the launch site, a fixed direction of the non-rotating
/// plane; the local horizontal at downrange angle phi is rotated by -phi from it, so
/// alpha = psi - (gamma - phi). Over a flat earth (option) phi = 0 and psi = gamma + alpha.
/// The last stage burns the fraction P_n of its propellant (P_n > 1 is allowed: a virtual
/// extension of the tank, which the sizing loop uses to measure a shortfall).
///
/// After the eq. 46 increment V is the inertial speed; drag still uses it (the upper stages
/// fly above most of the air, the paper's approximation).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/math/interp/table.hpp"

namespace simspace::hste {

/// One stage of the HSTE vehicle.
struct HsteStage {
  double propellant_kg = 0.0;      ///< loaded propellant mp [kg], > 0
  double structure_kg = 0.0;       ///< inert mass dropped at burnout [kg], >= 0
  double mass_flow_kg_s = 0.0;     ///< constant propellant flow [kg/s], > 0
  double isp_vac_s = 0.0;          ///< vacuum specific impulse [s], > 0
  double isp_sl_s = 0.0;           ///< sea-level specific impulse [s], in (0, isp_vac_s]
  double reference_area_m2 = 0.0;  ///< drag reference area S [m^2], >= 0
  double drag_coefficient = 0.0;   ///< constant CD (used when no table is given), >= 0
  /// CD over Mach number; overrides drag_coefficient. Its axis's extrapolation policy applies.
  /// Where the atmosphere defines no speed of sound (US76 above 86 km) the table's last
  /// breakpoint (its highest Mach) is used.
  std::optional<interp::Table<1>> drag_coefficient_vs_mach;
};

/// The vehicle: stages bottom first (at least two: the first flies the fixed profile, the
/// others the linear tangent law) and the payload.
struct HsteVehicle {
  std::vector<HsteStage> stages;
  double payload_kg = 0.0;  ///< > 0
};

/// The earth model of the HSTE.
struct HsteEarth {
  double radius_m = 6371.0e3;                            ///< R0 [m]
  double g0_m_s2 = constants::k_g0_m_s2;                 ///< gravity at the surface [m/s^2]
  double omega_rad_s = constants::wgs84::k_omega_rad_s;  ///< Omega_0 of eq. 46 [rad/s]
  bool flat = false;             ///< flat earth: no V/r term, s = x, phi = 0, g = g0
  bool uniform_gravity = false;  ///< g = g0 at every altitude (implied by flat)
};

/// The fixed part of the flight profile.
struct HsteProfile {
  double vertical_rise_s = 10.0;      ///< t_v [s], >= 0
  double pitch_over_s = 10.0;         ///< t_p [s], >= 0; t_v + t_p < first-stage burn time
  double pitch_over_alpha_rad = 0.0;  ///< kick angle [rad] in [0, pi/4); alpha = -this
  double inclination_rad = 0.0;       ///< orbit inclination i of eq. 46 [rad]
  bool add_earth_rotation = true;     ///< apply eq. 46 at first-stage burnout
};

/// The three Newton-Raphson variables of the paper (eq. 47-48): x = (P_n, A, B).
struct HsteControls {
  double last_stage_propellant_fraction = 1.0;  ///< P_n, > 0
  double tan_a = 0.0;                           ///< A of tan psi = A - B tau
  double b_per_s = 0.0;                         ///< B [1/s]
};

/// One point of an HSTE flight.
struct HsteState {
  double t_s = 0.0;              ///< time since lift-off [s]
  double speed_m_s = 0.0;        ///< V [m/s] (relative before, inertial after eq. 46)
  double flight_path_rad = 0.0;  ///< gamma above the local horizontal [rad]
  double altitude_m = 0.0;       ///< h [m]
  double downrange_m = 0.0;      ///< s = R0 phi [m]
  double mass_kg = 0.0;          ///< m [kg]
};

/// Integrator settings of the HSTE (integration bank, ode/stepper.hpp).
struct HsteIntegration {
  std::string method = "dopri5";    ///< any name of ode::stepper_names()
  double rel_tol = 1e-11;           ///< tight: the Newton Jacobian is a finite difference
  double abs_tol = 1e-9;            ///< in state units (m/s, rad, m, kg)
  double first_step_s = 0.05;       ///< first step (fixed step of a fixed-step method) [s]
  double event_time_tol_s = 1e-10;  ///< burnout location tolerance [s]
};

/// A flight: the state at first-stage burnout (after eq. 46 and the drop of stage 1), at
/// every later burnout (after the drop), and at the end (last-stage cutoff).
struct HsteFlight {
  HsteState steering_start;
  std::vector<HsteState> upper_burnouts;
  HsteState final;
};

/// One sample of a flown HSTE trajectory with the forces acting at that instant, for the loss
/// functions of staging with losses (staging_losses.hpp, paper eq. 49). The speed and angle
/// are as in HsteState (relative before, inertial after eq. 46).
struct HsteSample {
  double t_s = 0.0;                  ///< time since lift-off [s]
  int stage = 0;                     ///< the burning stage, 0-based (0 = first stage)
  double speed_m_s = 0.0;            ///< V [m/s]
  double flight_path_rad = 0.0;      ///< gamma above the local horizontal [rad]
  double altitude_m = 0.0;           ///< h [m]
  double downrange_m = 0.0;          ///< s = R0 phi [m]
  double mass_kg = 0.0;              ///< m [kg]
  double thrust_n = 0.0;             ///< T = mdot g0 Isp(p) [N]
  double drag_n = 0.0;               ///< D = q S CD [N]
  double drag_coefficient = 0.0;     ///< CD used for D
  double alpha_rad = 0.0;            ///< angle from the velocity to the thrust axis [rad]
  double gravity_m_s2 = 0.0;         ///< local g [m/s^2]
  double pressure_pa = 0.0;          ///< ambient pressure [Pa] (0 in vacuum)
  double dynamic_pressure_pa = 0.0;  ///< q = rho V^2 / 2 [Pa]
};

/// The HSTE for one vehicle: immutable, every method const and safe to call from many
/// threads (each call builds its own integrator and workspace).
class HsteModel {
 public:
  /// Checks and stores the inputs. `atmosphere` may be null (vacuum: p = 0, no drag); it must
  /// outlive the model. Throws InputError naming the bad field (e.g. "stages[1].isp_sl_s"),
  /// also when the lift-off thrust does not exceed the weight or the pitch-over does not end
  /// before first-stage burnout.
  HsteModel(HsteVehicle vehicle, HsteEarth earth, HsteProfile profile,
            const env::Atmosphere* atmosphere, HsteIntegration integration = {});

  /// Flies the fixed profile (vertical rise, pitch-over, gravity turn) to first-stage burnout
  /// and returns the state after eq. 46 and the drop of stage 1: the start of steering.
  /// Independent of the controls. Throws NumericalError if the flight fails (NaN, crash).
  HsteState fly_first_stage() const;

  /// Flies the upper stages from `start` (a state returned by fly_first_stage) with the
  /// linear tangent law and cutoff at P_n. `observer`, if set, is called with the state after
  /// each intermediate burnout (after the drop) and at cutoff. Throws NumericalError if the flight
  /// fails, InputError for P_n <= 0 or a P_n that would burn the whole vehicle.
  HsteFlight fly_upper_stages(const HsteState& start, const HsteControls& controls,
                              const std::function<void(const HsteState&)>& observer = {}) const;

  /// fly_first_stage() followed by fly_upper_stages().
  HsteFlight fly(const HsteControls& controls) const;

  /// Flies as fly() and returns the sampled history: every phase's first and last point, and
  /// the points of the grid k * sample_step_s (k = 1, 2, ... of mission time) in between, taken
  /// from the integrator's dense output. A burnout appears as two samples at one time: the
  /// burning stage's last point, then the next stage's first (after the drop and, at
  /// first-stage burnout, eq. 46). `sample_step_s` > 0. Throws as fly().
  std::vector<HsteSample> fly_sampled(const HsteControls& controls, double sample_step_s) const;

  const HsteVehicle& vehicle() const noexcept { return vehicle_; }  ///< the vehicle
  const HsteEarth& earth() const noexcept { return earth_; }        ///< the earth model
  const HsteProfile& profile() const noexcept { return profile_; }  ///< the fixed profile

 private:
  struct Sampler;  // the sampled history being filled by fly_sampled, if any
  HsteState fly_first_stage(Sampler* sampler) const;
  HsteFlight fly_upper_stages(const HsteState& start, const HsteControls& controls,
                              const std::function<void(const HsteState&)>& observer,
                              Sampler* sampler) const;

  HsteVehicle vehicle_;
  HsteEarth earth_;
  HsteProfile profile_;
  const env::Atmosphere* atmosphere_;
  HsteIntegration integration_;
};

// ---- Newton-Raphson on the end conditions (paper eq. 47-48) --------------------------------

/// End conditions f = (V, h, gamma) at last-stage cutoff.
struct HsteTarget {
  double speed_m_s = 0.0;        ///< V [m/s] (inertial if eq. 46 is applied)
  double altitude_m = 0.0;       ///< h [m]
  double flight_path_rad = 0.0;  ///< gamma [rad]
};

/// Settings of the Newton-Raphson iteration.
struct HsteNewtonOptions {
  int max_iterations = 30;            ///< Newton steps
  double speed_tol_m_s = 1e-3;        ///< |V - V*| at convergence [m/s]
  double altitude_tol_m = 0.1;        ///< |h - h*| [m]
  double flight_path_tol_rad = 1e-7;  ///< |gamma - gamma*| [rad]
  /// Residual scales of the merit norm |((V-V*)/sV, (h-h*)/sh, (gamma-gamma*)/sg)|: errors
  /// of comparable cost (1 m/s ~ 100 m ~ 1e-4 rad near orbit).
  double speed_scale_m_s = 1.0;
  double altitude_scale_m = 100.0;
  double flight_path_scale_rad = 1e-4;
  /// Relative central-difference step of the Jacobian; the absolute step of x_j is this times
  /// max(|x_j|, typical_j) with typical = (1, 1, 1 / burn time).
  double fd_relative_step = 1e-5;
  int max_halvings = 10;  ///< halvings of the weighting factor K per step (K >= 2^-10)
};

/// One Newton step in the history.
struct HsteNewtonIteration {
  HsteControls controls;               ///< x at the start of the step
  double speed_error_m_s = 0.0;        ///< V - V* at x
  double altitude_error_m = 0.0;       ///< h - h* at x
  double flight_path_error_rad = 0.0;  ///< gamma - gamma* at x
  double merit = 0.0;                  ///< scaled residual norm at x
  double k_factor = 0.0;               ///< K of eq. 48 taken from x (0 on the last entry)
};

/// Result of the Newton-Raphson iteration.
struct HsteNewtonResult {
  bool converged = false;
  std::string message;                       ///< why it stopped when not converged
  HsteControls controls;                     ///< the last (best) x
  HsteFlight flight;                         ///< the flight at that x
  std::vector<HsteNewtonIteration> history;  ///< one entry per x visited by a step, + final
  int iterations = 0;                        ///< Newton steps taken
  int trajectories = 0;                      ///< upper-stage flights integrated
};

/// Analytic first estimates of (P_n, A, B) from the state at the start of steering:
/// A = tan(gamma_s - phi_s) continues the gravity-turn attitude; P_n from the rocket equation
/// for the speed still missing after the intermediate stages' ideal increments; B makes psi
/// reach the local horizontal of the estimated injection point at cutoff:
/// B = (A - tan(-phi_f)) / t_go, phi_f = phi_s + (V_s + V*) t_go / (2 R0).
HsteControls initial_controls(const HsteModel& model, const HsteState& steering_start,
                              const HsteTarget& target);

/// Newton-Raphson on x = (P_n, A, B) to meet f = target (eq. 47), with the Jacobian by
/// central differences and delta x = -K J^-1 (f - f*) (eq. 48). K is the paper's weighting
/// factor, chosen per step: K = 1 (pure Newton, quadratic convergence near the solution),
/// halved while the step does not reduce the scaled residual norm by the Armijo fraction
/// 1e-4 K or the trial flight fails (far from the solution: damping against the end
/// conditions' sensitivity). The first stage is flown once: it does not depend on x.
HsteNewtonResult solve_end_conditions(const HsteModel& model, const HsteTarget& target,
                                      const HsteNewtonOptions& options = {});
/// As above from the first guess `x0`.
HsteNewtonResult solve_end_conditions(const HsteModel& model, const HsteTarget& target,
                                      const HsteControls& x0, const HsteNewtonOptions& options);

}  // namespace simspace::hste
