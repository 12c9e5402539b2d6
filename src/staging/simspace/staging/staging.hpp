#pragma once
/// Analytic staging of a serial multi-stage vehicle in ideal (drag- and gravity-free) flight:
/// the low-level "thumb-rule" optimisations of the SIMSPACE II paper, §3.1, eq. 41-44.
///
/// Stages are numbered from the bottom: stage 1 burns first. For stage i:
///   m0_i     initial mass of the sub-rocket i (stage i + every stage above + payload) [kg]
///   ms_i     structure (inert) mass, mp_i propellant mass, stage mass = ms_i + mp_i [kg]
///   eps_i    structural ratio ms_i / (ms_i + mp_i), in (0, 1)
///   pi_i     payload fraction m0_{i+1} / m0_i (m0_{n+1} = payload): the paper's L_i
///   R_i      mass ratio m0_i / (m0_i - mp_i) = 1 / (eps_i + (1 - eps_i) pi_i)
///   dv_i     ideal velocity increment c_i ln R_i, c_i = g0 Isp_i the exhaust speed [m/s]
///   G        growth factor m0_1 / payload = prod 1/pi_i (paper's G, eq. 44)
///
/// Note on the paper's S_i: eq. 43 writes R_i = 1 / (S_i + L_i), which holds when S_i is the
/// structure mass over the sub-rocket mass m0_i; with that reading eq. 41-43 are correct as
/// printed. This code uses the more common eps_i = ms_i / (ms_i + mp_i) (Curtis, Wiesel),
/// which is constant for a stage technology; then S_i = eps_i (1 - pi_i) and the optimality
/// condition becomes c_i (1 - eps_i R_i) = p for all i (derivation in docs/optimization.md).
/// The print's sentence "maximisation of the growth factor G, or equivalently the
/// minimisation of prod L_i" has both senses reversed: minimum lift-off mass is minimum G,
/// i.e. maximum prod L_i.

#include <span>
#include <string>
#include <vector>

namespace simspace::staging {

/// One stage as the staging optimiser sees it.
struct StageSpec {
  double exhaust_speed_m_s = 0.0;  ///< c_i = g0 Isp_i [m/s], > 0
  double structural_ratio = 0.0;   ///< eps_i = ms_i / (ms_i + mp_i), in (0, 1)
};

/// A staging problem: carry `payload_kg` (> 0) to an ideal velocity `ideal_velocity_m_s`
/// (> 0) with the stages in `stages` (bottom first, at least one).
struct StagingProblem {
  double payload_kg = 0.0;
  double ideal_velocity_m_s = 0.0;
  std::vector<StageSpec> stages;
};

/// How a staging computation ended.
enum class StagingStatus {
  optimal,              ///< the stationary point was found and is a feasible vehicle
  infeasible_velocity,  ///< ideal velocity >= sum c_i ln(1/eps_i): no vehicle reaches it
  stage_not_useful,     ///< the stationary point needs a mass ratio <= 1 on some stage (it
                        ///< would carry negative propellant): drop that stage and retry
  not_converged,        ///< the iterative solver (minimum structure) ran out of iterations
};

/// The sizing of one stage.
struct StageSizing {
  double delta_v_m_s = 0.0;       ///< ideal velocity increment c_i ln R_i [m/s]
  double mass_ratio = 0.0;        ///< R_i = m0_i / (m0_i - mp_i)
  double payload_fraction = 0.0;  ///< pi_i = m0_{i+1} / m0_i (the paper's L_i)
  double payload_ratio = 0.0;     ///< lambda_i = m0_{i+1} / (ms_i + mp_i) (Curtis' lambda)
  double initial_mass_kg = 0.0;   ///< m0_i, sub-rocket mass at ignition [kg]
  double stage_mass_kg = 0.0;     ///< ms_i + mp_i [kg]
  double propellant_kg = 0.0;     ///< mp_i [kg]
  double structure_kg = 0.0;      ///< ms_i [kg]
};

/// Result of a staging computation. When status is infeasible_velocity or stage_not_useful,
/// `stages` is empty and the mass totals are zero (never NaN); `message` says why and names
/// the stage.
struct StagingResult {
  StagingStatus status = StagingStatus::optimal;
  std::string message;                  ///< empty when optimal
  std::vector<StageSizing> stages;      ///< bottom first
  double liftoff_mass_kg = 0.0;         ///< m0_1 [kg]
  double growth_factor = 0.0;           ///< G = m0_1 / payload
  double structure_mass_kg = 0.0;       ///< sum ms_i [kg]
  double propellant_mass_kg = 0.0;      ///< sum mp_i [kg]
  double max_ideal_velocity_m_s = 0.0;  ///< sum c_i ln(1/eps_i), the zero-payload limit [m/s]
  /// The Lagrange multiplier of the velocity constraint. Minimum lift-off mass: p [m/s] of
  /// c_i (1 - eps_i R_i) = p (Curtis' eta = 1/p). Minimum structure: d(sum ms)/dV [kg s/m].
  double multiplier = 0.0;
  int iterations = 0;  ///< solver iterations (Brent evaluations, or Newton steps)
};

/// Ideal velocity of a vehicle with zero payload and every stage at its largest mass ratio
/// 1/eps_i: sum c_i ln(1/eps_i) [m/s]. Staging problems must ask for less. Throws InputError
/// (key "stages[i].exhaust_speed_m_s" / "stages[i].structural_ratio") for a bad stage.
double max_ideal_velocity_m_s(std::span<const StageSpec> stages);

/// Sizes the vehicle for a given split of the ideal velocity: stage i gets delta_v_m_s[i]
/// (>= 0, same count as stages), payload `payload_kg` (> 0). Sizes from the top stage down:
/// R_i = exp(dv_i / c_i), pi_i = (1/R_i - eps_i) / (1 - eps_i). Status infeasible_velocity
/// (naming the stage) when some eps_i R_i >= 1. Used to evaluate any split, e.g. to check that
/// the optimum is a minimum. Throws InputError for bad stages, payload or a negative split.
StagingResult size_for_velocity_split(double payload_kg, std::span<const double> delta_v_m_s,
                                      std::span<const StageSpec> stages);

/// Minimum lift-off mass (paper eq. 41-43, with eps_i as above): minimise G subject to
/// sum c_i ln R_i = V. The stationarity condition of the Lagrangian gives, for each stage,
///   c_i (1 - eps_i R_i) = p,   i.e.  R_i = (c_i - p) / (eps_i c_i),
/// with one unknown p in (0, min c_i); sum c_i ln R_i(p) decreases monotonically from
/// V_max (p -> 0) to -infinity (p -> min c_i), so Brent's method (math/root_finding.hpp)
/// finds p on that bracket. The stationary point is the minimum (the objective is convex in
/// ln R_i). Throws InputError for bad input (key names the field and stage); a velocity
/// beyond reach or a useless stage is a status, not an exception.
StagingResult min_liftoff_mass_staging(const StagingProblem& problem);

/// Minimum total structure mass (paper eq. 44, "system structure factor"): minimise
/// sum ms_i subject to sum c_i ln R_i = V, started from the minimum-lift-off solution.
/// With x_i = ln R_i and a_i = 1/pi_i = R_i (1 - eps_i) / (1 - eps_i R_i), the structure mass
/// is  S = payload * sum_i eps_i (a_i - 1) prod_{j>i} a_j,  whose gradient is analytic
/// (d ln a_i / d x_i = 1 / (1 - eps_i R_i)). The constraint is eliminated through
/// x_n = (V - sum_{i<n} c_i x_i) / c_n; the reduced problem is solved by Newton's method
/// on the n-1 remaining x_i with a finite-difference Hessian of the analytic gradient and a
/// backtracking line search that keeps every stage feasible (1 <= R_i < 1/eps_i) and S
/// decreasing (so it converges to a minimum, not a saddle). Stationarity at the solution:
///   dS/dx_i = mu c_i for all i  (mu = the multiplier reported, the paper's lambda).
/// Status not_converged when the reduced gradient is not below tolerance after 100 Newton
/// steps, or the minimum lies on the boundary R_i = 1 (the result then holds the best point).
StagingResult min_structure_mass_staging(const StagingProblem& problem);

}  // namespace simspace::staging
