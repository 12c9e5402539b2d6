#pragma once
/// Staging with trajectory losses: the middle-level approximation of the SIMSPACE II paper,
/// §3.2, eq. 49-56, and its iteration with the HSTE trajectory (§3.2, "the optimal trajectory
/// values so obtained are in turn fed back to the above staging optimisation procedure").
///
/// Mass form of eq. 49. The paper writes the equation of motion along the velocity with the
/// weight W and F = -dW/dt I. Dividing by g0 (W = m g0, c = g0 I the exhaust speed) gives
///   dm/dt + G m = -J S,   G = (F cos a - CD q S) / (m c cos a),   J = CD q / (c cos a),
/// with G [1/s], J [kg/(m^2 s)], S the reference area [m^2], a the angle from the velocity to
/// the thrust. This is only F = -c dm/dt rewritten, but G and J are functions of the
/// trajectory alone: (F cos a - D) / m = dV/dt + g sin(gamma) is kinematic. The trajectory
/// (flown once) therefore fixes G(t) and J(t), and the stage masses follow from eq. 50:
///   m_jb = m_ji exp(-N_j) - Q_j S_j,  N_j = int G dt,  Q_j = exp(-N_j) int exp(N(t)) J dt.
/// c_j(t) = g0 Isp_j(p(t)) with the Isp law of §3.1, so G and J depend on which stage burns.
///
/// Eq. 52 as printed, "W_jb = P_j = (W_ji - P_j)(1 - lambda_j)", is a misprint: the burnout
/// mass is payload plus structure, W_jb - P_j = (W_ji - P_j)(1 - lambda_j), lambda_j the
/// propellant mass fraction (= 1 - eps_j). With it, eq. 50 and 52 give eq. 53 exactly as
/// printed: mu_j = P_j / W_ji = mu_bar_j / (1 + Q_j S_j / (lambda_j P_j)),
/// mu_bar_j = exp(-N_j) / lambda_j - 1 / R_j, R_j = lambda_j / (1 - lambda_j) (the paper's R_j
/// is propellant over structure, not the mass ratio). Eq. 54: P_n / W_1i = prod mu_j.
/// Eq. 56 (burn time) follows from eq. 51 and 55 as printed (derivation in
/// docs/optimization.md); the code evaluates its term (J_j/Q_j)(mu_bar_j - mu_j) as
/// J_j S_j / (lambda_j W_ji), the same value, which stays finite when Q_j = 0 (no drag).
///
/// The velocity split. The trajectory fixes the speed history, so a split of the total
/// velocity V_T = sum v_j is a choice of the staging instants t_1b < ... < t_(n-1)b along it,
/// v_j = int_{t_ji}^{t_jb} dV/dt dt (the speed gained by stage j, the eq. 46 rotation
/// increment excluded). Each v_j carries the gravity, drag and steering losses of the part of
/// the trajectory it flies: c_j ln R_j ~ v_j + losses_j. The Lagrange conditions of
/// max ln(P_n/W_1i) subject to sum v_j = V_T are d ln(P_n/W_1i)/dv_j = -Lambda for all j;
/// since the staging instants are the partial sums of the v_j, they are equivalent to
/// d ln(P_n/W_1i)/d t_kb = 0 at each interior staging instant, and Lambda is the marginal
/// cost of velocity d ln(W_1i/P_n)/dV_T. Each condition is solved by a one-dimensional
/// maximisation (golden section) over its staging instant, cycling until they all hold.
/// With no drag, no gravity and thrust along the velocity this is exactly the level-1
/// problem (staging.hpp), and Lambda is 1/p of min_liftoff_mass_staging.

#include <span>
#include <string>
#include <vector>

#include "simspace/env/atmosphere.hpp"
#include "simspace/hste/hste.hpp"
#include "simspace/hste/hste_sizing.hpp"
#include "simspace/staging/staging.hpp"

namespace simspace::hste {

/// The trajectory functions of eq. 49 at one instant; none depends on the vehicle's mass.
struct LossSample {
  double t_s = 0.0;  ///< time since lift-off [s]
  /// (F cos a - D) / (m cos a) = (dV/dt + g sin gamma) / cos a [m/s^2]: G = this / c.
  double accel_m_s2 = 0.0;
  double q_over_cos_alpha_pa = 0.0;  ///< q / cos a [Pa]: J = CD q / (c cos a) = CD * this / c
  double cos_alpha = 1.0;            ///< cos a, in (0, 1]
  double pressure_ratio = 0.0;       ///< p / p_sl of the Isp law (0 in vacuum)
  double gravity_along_m_s2 = 0.0;   ///< g sin gamma [m/s^2], the gravity loss rate
};

/// The loss samples of an HSTE history (HsteModel::fly_sampled), same times and order.
/// Throws InputError (key "trajectory") if it has fewer than two samples, is not ordered in
/// time, or has a sample with cos a <= 0 (thrust not forward: 1/(I cos a) undefined, §3.2).
std::vector<LossSample> loss_samples(std::span<const HsteSample> history);

/// One stage of the staging with losses.
struct LossStage {
  double isp_vac_s = 0.0;          ///< vacuum Isp [s], > 0
  double isp_sl_s = 0.0;           ///< sea-level Isp [s], in (0, isp_vac_s]
  double structural_ratio = 0.0;   ///< eps = ms / (ms + mp) = 1 - lambda, in (0, 1)
  double reference_area_m2 = 0.0;  ///< S_j [m^2], >= 0
  double drag_coefficient = 0.0;   ///< constant CD, >= 0
  /// eta_j of eq. 55: burnout propellant flow over the mean flow; 1 for a constant flow.
  double flow_shape = 1.0;
};

/// The stages of a sizing problem (hste_sizing.hpp) as staging-with-losses stages (eta = 1:
/// the HSTE burns at constant flow).
std::vector<LossStage> loss_stages(const SizingProblem& problem);

/// A staging-with-losses problem: carry `payload_kg` along `trajectory` (ignition of stage 1
/// at its first sample, cutoff of the last stage at its last) with `stages` (bottom first).
struct LossStagingProblem {
  double payload_kg = 0.0;  ///< P_n [kg], > 0
  std::vector<LossStage> stages;
  std::vector<LossSample> trajectory;
};

/// The sizing of one stage with losses.
struct LossStageSizing {
  /// As level 1: delta_v_m_s is the ideal velocity int F/m dt of the stage (c ln R for a
  /// constant c), mass_ratio = m_ji / m_jb, payload_fraction = mu_j (eq. 53).
  staging::StageSizing sizing;
  double ignition_s = 0.0;              ///< t_ji [s]
  double burnout_s = 0.0;               ///< t_jb [s]
  double burn_time_eq56_s = 0.0;        ///< t_j of eq. 56 with eta_j [s]
  double velocity_gain_m_s = 0.0;       ///< v_j: speed gained along the trajectory [m/s]
  double gravity_loss_m_s = 0.0;        ///< int g sin gamma dt [m/s]
  double drag_loss_m_s = 0.0;           ///< int D/m dt [m/s]
  double steering_loss_m_s = 0.0;       ///< int F/m (1 - cos a) dt [m/s]
  double n_loss = 0.0;                  ///< N_j of eq. 50 [-]
  double q_loss_kg_m2 = 0.0;            ///< Q_j of eq. 50 [kg/m^2]
  double mu_bar = 0.0;                  ///< mu_bar_j of eq. 53 [-]
  double g_burnout_per_s = 0.0;         ///< G_j at burnout [1/s]
  double j_burnout_kg_m2_s = 0.0;       ///< J_j at burnout [kg/(m^2 s)]
  double burnout_mass_flow_kg_s = 0.0;  ///< -dm/dt at burnout, eq. 51 [kg/s]
};

/// Result of a staging with losses. When status is not optimal, `stages` may be empty and the
/// totals zero (never NaN); `message` says why.
struct LossStagingResult {
  staging::StagingStatus status = staging::StagingStatus::optimal;
  std::string message;
  std::vector<LossStageSizing> stages;  ///< bottom first
  double liftoff_mass_kg = 0.0;         ///< W_1i [kg]
  double growth_factor = 0.0;           ///< W_1i / P_n
  double payload_ratio = 0.0;           ///< P_n / W_1i = prod mu_j (eq. 54)
  double structure_mass_kg = 0.0;       ///< sum of structure [kg]
  double propellant_mass_kg = 0.0;      ///< sum of propellant [kg]
  double total_velocity_m_s = 0.0;      ///< V_T = sum v_j [m/s]
  double multiplier_s_m = 0.0;          ///< Lambda = d ln(W_1i/P_n) / dV_T [s/m] (optimum only)
  int iterations = 0;                   ///< cycles over the staging instants
  int evaluations = 0;                  ///< stagings evaluated
};

/// Settings of the staging optimiser.
struct LossStagingOptions {
  /// Staging instants are located to this fraction of the trajectory's duration.
  double relative_time_tol = 1e-8;
  int max_cycles = 200;  ///< cycles over the staging instants, >= 1
};

/// Sizes the vehicle for given interior staging instants `burnout_s` (n-1 values, strictly
/// inside the trajectory and increasing): eq. 50-56 from the top stage down. Status
/// infeasible_velocity (naming the stage) when a stage cannot give its part (mu_bar_j <= 0,
/// i.e. N_j >= ln(1/eps_j)). Throws InputError for bad stages, payload, trajectory or instants.
LossStagingResult size_for_staging_times(const LossStagingProblem& problem,
                                         std::span<const double> burnout_s);

/// Optimal velocity split with losses (file comment), started from the instants
/// `initial_burnout_s` (n-1 values; empty: split the trajectory's int a dt in proportion to
/// each stage's c ln(1/eps)). Status infeasible_velocity when no split found is feasible,
/// stage_not_useful when the optimum gives a stage no burn time, not_converged when the cycles
/// run out. Throws InputError for bad input.
LossStagingResult optimize_staging_with_losses(const LossStagingProblem& problem,
                                               std::span<const double> initial_burnout_s = {},
                                               const LossStagingOptions& options = {});

// ---- The iteration of §3.2 with the HSTE --------------------------------------------------
//
// Model of the split inside the iteration. Moving a staging instant along a FIXED time
// history (optimize_staging_with_losses) hands one stage the accelerations another stage
// flew; across the flown staging instant that is a kink, and the outer iteration then cycles
// (observed: a period-3 cycle of ~9 kg on the two-stage test vehicle). The iteration therefore
// takes from each flown stage its loss-inclusive exhaust speed
//   c'_j = v_j / ln R_j,   i.e.  v_j = c_j ln R_j - loss_j  with  loss_j / v_j  held fixed,
// where v_j is the speed the stage gained and R_j the mass ratio eq. 50-53 need for it (so
// c'_j carries gravity, drag, steering and the Isp-vs-pressure loss of that stage), and
// solves the Lagrange conditions of max P_n/W_1i s.t. sum v_j = V_T in closed form: level 1's
// c'_j (1 - eps_j R_j) = p (staging.hpp). Vertical flight at constant G gives c' = c a/(a+g),
// the exact answer. The loop is smooth in the vehicle and converges linearly.

/// Settings of the staging/trajectory iteration.
struct LossIterationOptions {
  double sample_step_s = 0.25;  ///< HSTE sample spacing for G and J [s], > 0
  double mass_tol_kg = 0.1;     ///< converged when every stage mass changes less [kg], > 0
  /// ... and the controls change less than this: |dP_n|, |dA| and |dB| * last burn time.
  double control_tol = 1e-6;
  int max_iterations = 30;  ///< outer iterations, >= 1
  /// Under-relaxation w in (0, 1] of the mass update: the next vehicle has m + w (m* - m), m*
  /// the optimal split. 1 (none) converges on the test vehicles; lower it if a vehicle
  /// oscillates.
  double relaxation = 1.0;
  HsteNewtonOptions newton;
  HsteIntegration integration;
  LossStagingOptions staging;
};

/// One outer iteration: staging with losses on the last trajectory, then the re-sized vehicle
/// re-flown.
struct LossIteration {
  int iteration = 0;                  ///< 1, 2, ...
  std::vector<double> stage_mass_kg;  ///< ms + mp of each stage of the staging optimum [kg]
  double liftoff_mass_kg = 0.0;       ///< W_1i [kg]
  double payload_ratio = 0.0;         ///< P_n / W_1i
  HsteControls controls;              ///< of the re-flown trajectory
  bool newton_converged = false;      ///< end conditions met by the re-sized vehicle
  /// max |m*_j - m_j| over the stages: the staging optimum minus the vehicle just flown [kg]
  double mass_change_kg = 0.0;
  double control_change = 0.0;  ///< max control change (LossIterationOptions)
};

/// Result of the iteration.
struct LossIterationResult {
  bool converged = false;
  std::string message;  ///< why not, when not converged
  SizingResult level1;  ///< the level-1 start (discrete-step sizing)
  /// Eq. 49-56 on the last flown trajectory at its flown staging instants (the final vehicle's
  /// when converged): N, Q, mu, eq. 56 burn times, losses per stage.
  LossStagingResult staging;
  staging::StagingResult split;  ///< the last optimal split with losses (c'_j stages, above)
  HsteVehicle vehicle;           ///< the last re-sized vehicle
  HsteNewtonResult trajectory;   ///< its trajectory
  std::vector<LossIteration> history;
};

/// The HSTE vehicle of a staging with losses: masses from `staging`, constant mass flows from
/// the stages' thrust-to-weight ratios at ignition (as hste_sizing.hpp's make_hste_vehicle),
/// Isp, area and CD from `problem`. (Mass flows mp_j / t_j from the eq. 56 burn times were
/// tried: when the optimum moves a staging instant into the next stage's low-acceleration
/// part of the old trajectory, eq. 51 asks for that low flow and the first stage can no longer
/// lift off; the designer's T/W keeps the iteration well posed. At the fixed point the eq. 56
/// burn times, with eta = 1, equal the flown ones.) Throws InputError if the sizes differ.
HsteVehicle make_hste_vehicle(const SizingProblem& problem, const LossStagingResult& staging);

/// The staging problem of the split with losses (above) from an evaluation `flown` of eq.
/// 49-56 at the flown staging instants: V = V_T, stage j with c'_j = v_j / ln R_j and eps_j.
/// Throws InputError if a stage gains no speed.
staging::StagingProblem loss_split_problem(const SizingProblem& problem,
                                           const LossStagingResult& flown);

/// The §3.2 iteration: level-1 sizing (size_by_discrete_descent) as the start, then
/// [fly and sample the HSTE -> G, J, eq. 50-56 at the flown instants -> optimal split with
/// losses -> re-sized vehicle (relaxed) -> Newton-Raphson on the end conditions, warm
/// started] until the stage masses and the controls settle. A failed step
/// (infeasible staging, a vehicle that cannot lift off, Newton not converged) ends the
/// iteration with converged = false and the reason. `atmosphere` may be null (vacuum).
LossIterationResult size_with_losses(const SizingProblem& problem,
                                     const env::Atmosphere* atmosphere,
                                     const LossIterationOptions& options = {});

}  // namespace simspace::hste
