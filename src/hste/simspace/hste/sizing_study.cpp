#include "simspace/hste/sizing_study.hpp"

#include <cmath>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::hste {
namespace {

constexpr double k_g0 = constants::k_g0_m_s2;

/// A stage's thrust as the thrust-to-weight ratio of the sub-rocket of initial mass m0_kg.
double thrust_to_weight(const StudyThrust& t, double isp_vac_s, double m0_kg) {
  switch (t.kind) {
    case StudyThrust::Kind::thrust_to_weight:
      return t.value;
    case StudyThrust::Kind::thrust:
      return t.value / (k_g0 * m0_kg);
    case StudyThrust::Kind::mass_flow:
      return k_g0 * isp_vac_s * t.value / (k_g0 * m0_kg);
  }
  return t.value;
}

/// The circular speed at the target altitude, on the study's earth [m/s].
double circular_speed_m_s(const HsteEarth& earth, double altitude_m) {
  const double r_m = earth.radius_m + altitude_m;
  return earth.flat ? std::sqrt(earth.g0_m_s2 * r_m)
                    : std::sqrt(earth.g0_m_s2 * earth.radius_m * earth.radius_m / r_m);
}

void check(const SizingStudy& s) {
  if (s.level != 1 && s.level != 2) {
    throw InputError("level", "expected optimisation level 1 or 2, got " + std::to_string(s.level));
  }
  if (s.level == 2 && !s.trajectory) {
    throw InputError("trajectory", "level 2 (staging with losses) needs a 'trajectory' section");
  }
  if (s.trajectory && s.objective != StudyObjective::min_liftoff_mass) {
    throw InputError("objective",
                     "the trajectory sizing (level 1 with a trajectory, level 2) minimises the "
                     "lift-off mass: use objective min_liftoff_mass");
  }
}

}  // namespace

SizingProblem sizing_problem(const SizingStudy& study, const staging::StagingResult& analytic) {
  const StudyTrajectory& tr = study.trajectory.value();
  const std::vector<staging::StageSpec>& stages = study.staging.stages;
  if (tr.stages.size() != stages.size() || analytic.stages.size() != stages.size()) {
    throw InputError("trajectory.stages", "expected one entry per stage of staging.stages");
  }
  SizingProblem p;
  p.payload_kg = study.staging.payload_kg;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const StudyStage& s = tr.stages[i];
    SizingStage out;
    out.isp_vac_s = stages[i].exhaust_speed_m_s / k_g0;
    out.isp_sl_s = s.isp_sl_s.value_or(out.isp_vac_s);
    out.structural_ratio = stages[i].structural_ratio;
    out.thrust_to_weight =
        thrust_to_weight(s.thrust, out.isp_vac_s, analytic.stages[i].initial_mass_kg);
    out.reference_area_m2 = s.reference_area_m2;
    out.drag_coefficient = s.drag_coefficient;
    p.stages.push_back(out);
  }
  p.earth = tr.earth;
  p.profile = tr.profile;
  p.target.altitude_m = tr.altitude_m;
  p.target.speed_m_s = tr.speed_m_s.value_or(circular_speed_m_s(tr.earth, tr.altitude_m));
  p.target.flight_path_rad = tr.flight_path_rad;
  p.initial_ideal_velocity_m_s = study.staging.ideal_velocity_m_s;
  p.initial_step_m_s = tr.initial_step_m_s;
  p.min_step_m_s = tr.min_step_m_s;
  p.max_evaluations = tr.max_evaluations;
  return p;
}

SizingStudyResult run_sizing_study(const SizingStudy& study) {
  check(study);
  SizingStudyResult r;
  r.analytic = study.objective == StudyObjective::min_structure_mass
                   ? staging::min_structure_mass_staging(study.staging)
                   : staging::min_liftoff_mass_staging(study.staging);
  if (!study.trajectory || r.analytic.status != staging::StagingStatus::optimal) return r;
  const SizingProblem problem = sizing_problem(study, r.analytic);
  const env::Atmosphere* atmosphere = study.trajectory->atmosphere.get();
  if (study.level == 1) {
    r.discrete = size_by_discrete_descent(problem, atmosphere);
  } else {
    r.losses = size_with_losses(problem, atmosphere, study.trajectory->level2);
  }
  return r;
}

}  // namespace simspace::hste
