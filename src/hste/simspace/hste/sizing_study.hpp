#pragma once
/// The vehicle-sizing study of docs/optimization.md ("Problem files: staging"), as plain data
/// and the function that runs it: level 1 of the SIMSPACE II paper (§3.1: analytic staging, and
/// with a trajectory the HSTE trajectory and the discrete-step sizing) or level 2 (§3.2, eq.
/// 49-56: staging with losses iterated with the HSTE trajectory). io/sizing_study.hpp reads a
/// problem file's `staging:` section into a SizingStudy and writes a SizingStudyResult; tests
/// and other callers build the study in C++.

#include <memory>
#include <optional>
#include <vector>

#include "simspace/env/atmosphere.hpp"
#include "simspace/hste/hste.hpp"
#include "simspace/hste/hste_sizing.hpp"
#include "simspace/hste/staging_losses.hpp"
#include "simspace/staging/staging.hpp"

namespace simspace::hste {

/// What the analytic staging minimises (staging.hpp).
enum class StudyObjective {
  min_liftoff_mass,    ///< min_liftoff_mass_staging (the only one with a trajectory)
  min_structure_mass,  ///< min_structure_mass_staging
};

/// How a trajectory stage gives its thrust. Converted to the thrust-to-weight ratio of the
/// sizing (SizingStage) on the analytic vehicle: thrust / (g0 m0_i); a mass flow gives the
/// vacuum thrust g0 Isp_vac mdot.
struct StudyThrust {
  enum class Kind { thrust_to_weight, thrust, mass_flow };
  Kind kind = Kind::thrust_to_weight;
  /// Thrust-to-weight [-] at ignition, vacuum thrust at ignition [N] or mass flow [kg/s], > 0.
  double value = 0.0;
};

/// The trajectory data of one stage (its exhaust speed and structural ratio are the staging's).
struct StudyStage {
  std::optional<double> isp_sl_s;  ///< sea-level Isp [s] <= the vacuum one; default: vacuum
  StudyThrust thrust;
  double reference_area_m2 = 0.0;  ///< drag reference area [m^2], >= 0
  double drag_coefficient = 0.0;   ///< constant CD, >= 0
};

/// The HSTE trajectory of a study and the settings of its sizing.
struct StudyTrajectory {
  std::vector<StudyStage> stages;  ///< one per staging stage, bottom first (at least two)
  std::shared_ptr<const env::Atmosphere> atmosphere;  ///< nullptr: vacuum
  HsteEarth earth;
  HsteProfile profile;
  double altitude_m = 0.0;          ///< end condition h [m]
  std::optional<double> speed_m_s;  ///< end condition V [m/s]; default: circular at h
  double flight_path_rad = 0.0;     ///< end condition gamma [rad]
  double initial_step_m_s = 256.0;  ///< discrete search (SizingProblem)
  double min_step_m_s = 1.0;
  int max_evaluations = 60;
  LossIterationOptions level2;  ///< the level-2 iteration
};

/// A sizing study: analytic staging of `staging` (payload, ideal velocity, stages bottom
/// first), then, with a trajectory, the level-1 discrete sizing or the level-2 iteration.
struct SizingStudy {
  int level = 1;  ///< 1 or 2 (2 needs a trajectory)
  StudyObjective objective = StudyObjective::min_liftoff_mass;
  staging::StagingProblem staging;
  std::optional<StudyTrajectory> trajectory;
};

/// What a study computed. The trajectory parts are set only when the study has a trajectory
/// and the analytic staging is optimal.
struct SizingStudyResult {
  staging::StagingResult analytic;
  std::optional<SizingResult> discrete;       ///< level 1: the discrete-step sizing
  std::optional<LossIterationResult> losses;  ///< level 2: staging with losses
};

/// The sizing problem of a study's trajectory on the analytic vehicle `analytic`: vacuum Isp
/// c / g0 of each staging stage, thrusts as thrust-to-weight on its initial masses, the
/// circular speed at the target altitude when no speed is given (flat earth: sqrt(g0 r), else
/// sqrt(g0 R0^2 / r)). Throws InputError (key "trajectory.stages") if the stage counts differ.
SizingProblem sizing_problem(const SizingStudy& study, const staging::StagingResult& analytic);

/// Runs the study. Throws InputError for a level other than 1 or 2 (key "level"), level 2
/// without a trajectory (key "trajectory"), a trajectory with the min_structure_mass objective
/// (key "objective"), and what the solvers reject.
SizingStudyResult run_sizing_study(const SizingStudy& study);

}  // namespace simspace::hste
