#pragma once
/// Explicit closed-loop guidance of an exo-atmospheric burn (docs/guidance.md, "Explicit
/// guidance"): at every guidance cycle the thrust-direction program and the time to go are
/// computed anew from the current state, so that the burn ends on its insertion conditions.
///
/// The law is the linear primer vector, u = (lambda + lambda_dot tau) / |...|: the optimal
/// thrust direction in a uniform gravity field (Lawden 1963; over a flat earth its in-plane
/// form is the linear tangent law, Bryson & Ho 1975 §2.7), and the steering family of the
/// Shuttle's powered explicit guidance (Jaggers 1977, "An explicit solution to the
/// exoatmospheric powered flight guidance and trajectory optimization problem for rocket
/// propelled vehicles", AIAA 77-1051). Where PEG predicts the burn with thrust integrals and
/// a linearised gravity model, this solver predicts it by integrating the vacuum equations of
/// motion in the mission's own gravity field (fixed-step RK4), and solves, for
/// z = (lambda, lambda_dot, t_go), the seven equations
///   psi(r_f, v_f) = 0                      the target manifold (InsertionTarget::Kind):
///     state: h(r_f) = h*, |v_f| = v*, gamma_f = gamma*, r_f . n = 0, v_f . n = 0
///     orbit: E_f = E*, |r_f x v_f| = H*, r_f . n = 0, v_f . n = 0
///     apsis: E_f = E*, r_f . v_f = 0, r_f . n = 0, v_f . n = 0
///   lambda_dot . dr - p_f . dv = 0         for each direction (dr, dv) tangent to the manifold
///   |lambda| = 1
/// by Newton's method (damped, finite-difference Jacobian over a predictor whose step count is
/// fixed within a solve, so that it is smooth in z). The middle line is the transversality
/// condition of the free end (Bryson & Ho 1975 §2.4 and §2.7): the position and velocity
/// costates at cut-off, lambda_r = dp/dt = lambda_dot and lambda_v = -p_f with p_f = lambda +
/// lambda_dot t_go the primer at cut-off, are normal to the manifold. Its tangent directions:
///     state, flat reference: the downrange translation (d_f, 0), d_f = n x up;
///     state, radial: the rotation about n, (n x r_f, n x v_f);
///     orbit: that rotation and the two-body flow along the orbit, (v_f, g_f), g_f = -mu r/r^3;
///     apsis: that rotation and the change of apsis radius at constant energy,
///            (r_f/|r_f|, -mu / (|r_f|^2 |v_f|) v_f/|v_f|).
/// n is the target plane's unit normal. Over a flat earth in uniform gravity the prediction is
/// exact and the solution is the optimal linear tangent steering itself (the costates of a
/// uniform field are exactly linear in time); in a central field the linear primer is PEG's
/// approximation, corrected by the next cycle's solution.

#include <memory>
#include <string>
#include <vector>

#include "simspace/env/gravity.hpp"
#include "simspace/flow/steering_program.hpp"
#include "simspace/math/types.hpp"

namespace simspace::guidance {

/// How altitude and flight-path angle of the target are measured.
struct VerticalReference {
  enum class Kind {
    radial,  ///< altitude |r| - radius_m, up = r / |r| (a spherical reference)
    flat,    ///< altitude (r - origin) . up above a plane, up fixed (flat-earth problems)
  };
  Kind kind = Kind::radial;
  double radius_m = 0.0;         ///< radial: the reference radius (the equatorial radius) [m]
  Vec3 origin_m = Vec3::Zero();  ///< flat: a point of the reference plane [m]
  Vec3 up = Vec3::UnitZ();       ///< flat: its unit normal

  Vec3 up_at(const Vec3& r_m) const;      ///< unit local vertical at r
  double altitude_m(const Vec3& r_m) const;  ///< height above the reference at r [m]
};

/// What the burn must end on: a manifold of cut-off states, with the target plane.
struct InsertionTarget {
  enum class Kind {
    state,  ///< altitude, speed and flight-path angle at cut-off
    orbit,  ///< an orbit by its energy and angular momentum; the insertion point is free
    apsis,  ///< the energy, at an apsis (r . v = 0) at any radius: a circular target
  };
  Kind kind = Kind::state;
  double altitude_m = 0.0;       ///< state: above the vertical reference [m]
  double speed_m_s = 0.0;        ///< state: inertial speed [m/s], > 0
  double flight_path_rad = 0.0;  ///< state: inertial flight-path angle [rad]
  double energy_j_kg = 0.0;      ///< orbit, apsis: v^2 / 2 - mu / r [J/kg], < 0
  double angular_momentum_m2_s = 0.0;  ///< orbit: |r x v| [m^2/s], > 0
  double mu_m3_s2 = 0.0;               ///< orbit, apsis: GM of the energy [m^3/s^2]
  Vec3 plane_normal = Vec3::UnitZ();   ///< unit normal of the target plane, along r x v
};
/// A burn of a later stage, which the guidance looks across to (multi-stage guidance,
/// docs/guidance.md): after the burn before it has run its fixed duration, the vehicle coasts
/// `coast_s`, drops `dropped_kg` (the spent stage) and burns on with these engines.
struct LaterBurn {
  double coast_s = 0.0;         ///< unpowered time before its ignition [s], >= 0
  double dropped_kg = 0.0;      ///< mass jettisoned before its ignition [kg], >= 0
  double thrust_N = 0.0;        ///< > 0
  double mass_flow_kg_s = 0.0;  ///< > 0
  /// Its duration [s] when another burn follows; the longest it may burn when it is the last.
  double max_burn_s = 0.0;
};

/// What the burn's engines deliver, as the predictor flies it: constant vacuum thrust along
/// the commanded direction and constant mass flow (liquid engines at full throttle). Without
/// later burns the current burn is the free one, cut off at t_go; with them the current burn
/// and every later burn but the last run their max_burn_s, and the last burn is cut off at
/// t_go (counted from now, across the burns and coasts before it).
struct BurnModel {
  double thrust_N = 0.0;        ///< > 0
  double mass_flow_kg_s = 0.0;  ///< > 0
  double max_burn_s = 0.0;      ///< the burn the propellant left allows [s], > 0
  std::vector<LaterBurn> later;  ///< the later stages' burns, in order

  /// The time from now to the free burn's ignition [s]: 0 without later burns.
  double fixed_s() const;
  /// The longest time to go the propellant allows [s]: fixed_s() + the free burn's maximum.
  double longest_s() const;
  /// The mass at the free burn's ignition [kg], from `mass_kg` now.
  double free_burn_mass_kg(double mass_kg) const;
};

/// The vehicle at a guidance cycle.
struct PoweredState {
  double t_s = 0.0;
  Vec3 r_m = Vec3::Zero();      ///< position, the gravity model's frame (ECI)
  Vec3 v_m_s = Vec3::Zero();    ///< inertial velocity
  double mass_kg = 0.0;         ///< > 0
};

/// Settings of the solver.
struct ExplicitGuidanceOptions {
  double predictor_step_s = 2.0;  ///< largest RK4 step of the burn prediction [s], > 0
  int max_iterations = 30;        ///< Newton iterations per solve
  /// Convergence: every residual below tolerance times its unit (1 m of altitude, 1 mm/s of
  /// speed, 1 microradian of flight-path angle, plane and transversality).
  double tolerance = 1e-3;
};

/// A solution of the insertion problem.
struct ExplicitSolution {
  flow::SteeringProgram program;  ///< t_ref = the state's time
  double t_go_s = 0.0;            ///< burn time left [s]
  bool converged = false;
  int iterations = 0;      ///< Newton iterations
  int predictions = 0;     ///< burns predicted (Jacobian columns included)
  double residual = 0.0;   ///< the largest scaled residual at the solution
  std::string message;     ///< why it did not converge
};

/// The solver: immutable; solve() is safe to call from many threads.
class ExplicitGuidance {
 public:
  /// InputError ("explicit.<field>") for a non-positive speed, a non-unit plane normal, a
  /// null gravity or options out of range.
  ExplicitGuidance(InsertionTarget target, VerticalReference reference,
                   std::shared_ptr<const env::Gravity> gravity, ExplicitGuidanceOptions options);

  /// Solves from `now`, starting from `previous` when given (its program moved to now's time),
  /// otherwise from the direction of the velocity to be gained and the rocket equation's time.
  /// Never throws for a target it cannot reach: the result then says !converged and why.
  ExplicitSolution solve(const PoweredState& now, const BurnModel& burn,
                         const ExplicitSolution* previous = nullptr) const;

  /// The state at the end of a burn of `t_go_s` from `now` under `program`, predicted with
  /// `steps` RK4 steps over the free burn (the solver's predictor, exposed for tests). Across
  /// later burns the steps of each burn and coast end on its boundaries.
  PoweredState predict(const PoweredState& now, const BurnModel& burn,
                       const flow::SteeringProgram& program, double t_go_s, int steps) const;

  /// The predictor's step count for the free burn of a solution with time to go `t_go_s`
  /// (the burns before it take one step per predictor_step of their fixed durations).
  int free_burn_steps(const BurnModel& burn, double t_go_s) const;

  const InsertionTarget& target() const noexcept { return target_; }

 private:
  struct Problem;
  /// Newton from the unknowns z0 = (lambda, lambda_dot tau, t_go / tau), tau = 100 s.
  ExplicitSolution solve_from(const PoweredState& now, const BurnModel& burn,
                              const Eigen::Matrix<double, 7, 1>& z0) const;
  InsertionTarget target_;
  VerticalReference reference_;
  std::shared_ptr<const env::Gravity> gravity_;
  ExplicitGuidanceOptions options_;
};

}  // namespace simspace::guidance
