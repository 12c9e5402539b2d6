#include "simspace/hste/hste_sizing.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::hste {
namespace {

void check_problem(const SizingProblem& p) {
  if (p.stages.size() < 2) throw InputError("stages", "expected at least two stages");
  for (std::size_t i = 0; i < p.stages.size(); ++i) {
    if (!(p.stages[i].thrust_to_weight > 0.0) || !std::isfinite(p.stages[i].thrust_to_weight)) {
      throw InputError("stages[" + std::to_string(i) + "].thrust_to_weight",
                       "expected a finite thrust-to-weight ratio > 0");
    }
  }
  if (!(p.initial_step_m_s > 0.0) || !(p.min_step_m_s > 0.0)) {
    throw InputError("initial_step_m_s", "expected initial and minimum steps > 0 m/s");
  }
  if (!(p.initial_ideal_velocity_m_s > 0.0)) {
    throw InputError("initial_ideal_velocity_m_s", "expected an ideal velocity > 0 m/s");
  }
  if (p.max_evaluations < 1) throw InputError("max_evaluations", "expected >= 1");
}

staging::StagingProblem staging_problem(const SizingProblem& p, double v_id_m_s) {
  staging::StagingProblem s{p.payload_kg, v_id_m_s, {}};
  for (const SizingStage& st : p.stages) {
    s.stages.push_back({constants::k_g0_m_s2 * st.isp_vac_s, st.structural_ratio});
  }
  return s;
}

/// Everything one evaluation of the search produces.
struct Evaluation {
  SizingIteration summary;
  staging::StagingResult staging;
  HsteVehicle vehicle;
  HsteNewtonResult trajectory;
};

}  // namespace

HsteVehicle make_hste_vehicle(const SizingProblem& problem, const staging::StagingResult& staging) {
  if (staging.stages.size() != problem.stages.size()) {
    throw InputError("staging", "expected one sized stage per sizing stage");
  }
  HsteVehicle v;
  v.payload_kg = problem.payload_kg;
  for (std::size_t i = 0; i < problem.stages.size(); ++i) {
    const SizingStage& spec = problem.stages[i];
    const staging::StageSizing& size = staging.stages[i];
    HsteStage s;
    s.propellant_kg = size.propellant_kg;
    s.structure_kg = size.structure_kg;
    const double thrust_n = spec.thrust_to_weight * size.initial_mass_kg * constants::k_g0_m_s2;
    s.mass_flow_kg_s = thrust_n / (constants::k_g0_m_s2 * spec.isp_vac_s);
    s.isp_vac_s = spec.isp_vac_s;
    s.isp_sl_s = spec.isp_sl_s;
    s.reference_area_m2 = spec.reference_area_m2;
    s.drag_coefficient = spec.drag_coefficient;
    v.stages.push_back(std::move(s));
  }
  return v;
}

SizingResult size_by_discrete_descent(const SizingProblem& problem,
                                      const env::Atmosphere* atmosphere,
                                      const HsteNewtonOptions& newton,
                                      const HsteIntegration& integration) {
  check_problem(problem);
  std::optional<HsteControls> warm;
  const auto evaluate = [&](double v_id) {
    Evaluation e;
    e.summary.ideal_velocity_m_s = v_id;
    e.staging = staging::min_liftoff_mass_staging(staging_problem(problem, v_id));
    if (e.staging.status != staging::StagingStatus::optimal) return e;
    e.summary.liftoff_mass_kg = e.staging.liftoff_mass_kg;
    e.vehicle = make_hste_vehicle(problem, e.staging);
    const HsteModel model(e.vehicle, problem.earth, problem.profile, atmosphere, integration);
    e.trajectory = warm ? solve_end_conditions(model, problem.target, *warm, newton)
                        : solve_end_conditions(model, problem.target, newton);
    e.summary.newton_converged = e.trajectory.converged;
    if (e.trajectory.converged) {
      e.summary.propellant_fraction = e.trajectory.controls.last_stage_propellant_fraction;
      e.summary.feasible = e.summary.propellant_fraction <= 1.0;
      warm = e.trajectory.controls;
    }
    return e;
  };

  SizingResult result;
  std::optional<Evaluation> best;
  double v_id = problem.initial_ideal_velocity_m_s;
  double step = problem.initial_step_m_s;
  int direction = 0;
  for (int n = 0; n < problem.max_evaluations; ++n) {
    Evaluation e = evaluate(v_id);
    result.history.push_back(e.summary);
    if (e.staging.status == staging::StagingStatus::infeasible_velocity && direction >= 0) {
      result.message = "the stages cannot give the ideal velocity " + std::to_string(v_id) +
                       " m/s: " + e.staging.message;
      break;
    }
    const int next = e.summary.feasible ? -1 : +1;
    if (e.summary.feasible && (!best || v_id < best->summary.ideal_velocity_m_s)) {
      best = std::move(e);
    }
    if (direction != 0 && next != direction) step *= 0.5;
    direction = next;
    if (step < problem.min_step_m_s) {
      result.converged = best.has_value();
      break;
    }
    v_id += direction * step;
  }
  if (best) {
    result.best = best->summary;
    result.staging = std::move(best->staging);
    result.vehicle = std::move(best->vehicle);
    result.trajectory = std::move(best->trajectory);
  }
  if (!result.converged && result.message.empty()) {
    result.message = best ? "the step did not fall below min_step_m_s within max_evaluations"
                          : "no feasible vehicle found";
  }
  return result;
}

}  // namespace simspace::hste
