#pragma once
/// Stage sizing by discrete-step steepest descent on top of the HSTE Newton-Raphson loop
/// (SIMSPACE II paper §3.1, item (i) of §3: "using the Newton-Raphson method, stage sizing is
/// carried out by a discrete step steepest descent").
///
/// The design variable is the ideal velocity V_id handed to the minimum-lift-off-mass staging
/// (staging.hpp): each V_id gives a vehicle (stage masses from eq. 41-43, mass flows from the
/// stages' thrust-to-weight ratios), for which Newton-Raphson meets the end conditions and
/// returns the last-stage propellant fraction P_n. The vehicle is feasible when Newton
/// converges with P_n <= 1. Lift-off mass grows monotonically with V_id, so the lightest
/// feasible vehicle is the smallest feasible V_id: the search steps V_id down while feasible
/// and up while not, halving the step at every reversal, until the step is below min_step.
/// (In one variable the steepest-descent direction is just the sign of the step.)

#include <string>
#include <vector>

#include "simspace/env/atmosphere.hpp"
#include "simspace/hste/hste.hpp"
#include "simspace/staging/staging.hpp"

namespace simspace::hste {

/// One stage of the sizing problem.
struct SizingStage {
  double isp_vac_s = 0.0;         ///< vacuum Isp [s]; the staging uses c = g0 isp_vac_s
  double isp_sl_s = 0.0;          ///< sea-level Isp [s], in (0, isp_vac_s]
  double structural_ratio = 0.0;  ///< eps = ms / (ms + mp), in (0, 1)
  /// Vacuum thrust over the weight (g0) of the sub-rocket at ignition, > 0: fixes the mass flow
  /// mdot = T / (g0 Isp_vac). Stage 1 must also lift off at sea-level thrust.
  double thrust_to_weight = 0.0;
  double reference_area_m2 = 0.0;  ///< drag reference area [m^2]
  double drag_coefficient = 0.0;   ///< constant CD
};

/// A sizing problem: the payload, the stages (bottom first, at least two), the earth, the
/// fixed profile, the end conditions and the search settings.
struct SizingProblem {
  double payload_kg = 0.0;  ///< > 0
  std::vector<SizingStage> stages;
  HsteEarth earth;
  HsteProfile profile;
  HsteTarget target;
  double initial_ideal_velocity_m_s = 9500.0;  ///< first V_id [m/s]
  double initial_step_m_s = 256.0;             ///< first step of V_id [m/s], > 0
  double min_step_m_s = 1.0;                   ///< stop when the step falls below [m/s], > 0
  int max_evaluations = 60;                    ///< vehicles sized and flown, >= 1
};

/// One vehicle of the search.
struct SizingIteration {
  double ideal_velocity_m_s = 0.0;   ///< V_id
  double liftoff_mass_kg = 0.0;      ///< from the staging (0 if infeasible)
  bool newton_converged = false;     ///< end conditions met
  double propellant_fraction = 0.0;  ///< P_n of the converged trajectory (0 if none)
  bool feasible = false;             ///< converged with P_n <= 1
};

/// Result: the lightest feasible vehicle found, its staging and its trajectory.
struct SizingResult {
  bool converged = false;  ///< a feasible vehicle was found and the step fell below min_step
  std::string message;     ///< why not, when not converged
  SizingIteration best;
  staging::StagingResult staging;
  HsteVehicle vehicle;
  HsteNewtonResult trajectory;
  std::vector<SizingIteration> history;
};

/// The HSTE vehicle of a staging result (stage masses from `staging`, flows from the
/// thrust-to-weight ratios). Throws InputError if the sizes of the two inputs differ.
HsteVehicle make_hste_vehicle(const SizingProblem& problem, const staging::StagingResult& staging);

/// Runs the discrete-step search (header). `atmosphere` may be null (vacuum). Newton is
/// warm-started from the previous feasible vehicle's controls. Throws InputError for bad
/// problem fields.
SizingResult size_by_discrete_descent(const SizingProblem& problem,
                                      const env::Atmosphere* atmosphere,
                                      const HsteNewtonOptions& newton = {},
                                      const HsteIntegration& integration = {});

}  // namespace simspace::hste
