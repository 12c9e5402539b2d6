#include "simspace/sim/burn_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/sim/phase_runner.hpp"

namespace simspace::sim {
namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();

/// The liquid engines burning in one discrete state: vacuum thrust along the body axis
/// (misalignment's cosine), full mass flow, and the flow out of each tank.
struct Engines {
  double thrust_N = 0.0;
  double mass_flow_kg_s = 0.0;
  std::vector<double> flow_of_tank_kg_s;
};

std::optional<Engines> engines_of(const vehicle::Vehicle& veh, const DiscreteState& ds,
                                  std::string& why) {
  Engines e;
  e.flow_of_tank_kg_s.assign(veh.stage_count(), 0.0);
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (!ds.burning(veh, i)) continue;
    const vehicle::LiquidMotor* liquid = veh.motor(i).liquid();
    if (liquid == nullptr) {
      why = fmt::format("motor '{}' is solid: explicit guidance cuts its engines off and "
                        "predicts constant thrust, so the motors of its burns must be liquid",
                        veh.motor(i).name());
      return std::nullopt;
    }
    const double xi = liquid->config().misalignment_xi_rad;
    e.thrust_N += liquid->config().vacuum_thrust_N * std::cos(xi);
    e.mass_flow_kg_s += liquid->full_mass_flow_kg_s();
    e.flow_of_tank_kg_s[veh.motor_tank(i)] += liquid->full_mass_flow_kg_s();
  }
  return e;
}

/// The time until the first tank the engines draw on runs dry [s] (infinite for none).
double time_to_depletion_s(const Engines& e, const std::vector<double>& propellant_kg) {
  double t = k_inf;
  for (std::size_t k = 0; k < e.flow_of_tank_kg_s.size(); ++k) {
    if (e.flow_of_tank_kg_s[k] > 0.0) t = std::min(t, propellant_kg[k] / e.flow_of_tank_kg_s[k]);
  }
  return t;
}

/// The phase's time-in-phase end [s], infinite without one.
double time_in_phase_end_s(const PhaseConfig& phase) {
  double t = k_inf;
  for (const EndCondition& c : phase.end) {
    if (c.kind == EndCondition::Kind::phase_time) t = std::min(t, c.value);
  }
  return t;
}

void burn_for(const Engines& e, double duration_s, std::vector<double>& propellant_kg) {
  for (std::size_t k = 0; k < propellant_kg.size(); ++k) {
    propellant_kg[k] = std::max(0.0, propellant_kg[k] - e.flow_of_tank_kg_s[k] * duration_s);
  }
}

/// Phase q after the burns before it: its transitions on `ds`, the mass they drop, and its
/// coast or burn. Appends to burn.later (a coast is carried into the next burn's coast_s).
bool plan_later_phase(const FlightModel& model, std::size_t q, bool free, DiscreteState& ds,
                      std::vector<double>& propellant_kg, double& pending_coast_s,
                      double& pending_drop_kg, guidance::BurnModel& burn, std::string& why) {
  const vehicle::Vehicle& veh = *model.mission().vehicle;
  const PhaseConfig& phase = model.mission().phases[q];
  const double before_kg = veh.mass_properties(propellant_kg, ds.attached()).mass_kg;
  apply_transitions(veh, phase, 0.0, ds);
  pending_drop_kg += before_kg - veh.mass_properties(propellant_kg, ds.attached()).mass_kg;
  const std::optional<Engines> e = engines_of(veh, ds, why);
  if (!e) return false;
  const double t_end_s = time_in_phase_end_s(phase);
  if (!(e->thrust_N > 0.0)) {
    if (free || !std::isfinite(t_end_s)) {
      why = fmt::format("phase '{}' burns no engine{}", phase.name,
                        free ? ", so the guidance has no burn to cut off"
                             : " and does not end on a time in phase: its coast cannot be "
                               "predicted");
      return false;
    }
    pending_coast_s += t_end_s;
    return true;
  }
  const double depletion_s = time_to_depletion_s(*e, propellant_kg);
  const double duration_s = free ? depletion_s : std::min(t_end_s, depletion_s);
  if (!free && !std::isfinite(t_end_s) && !ends_on(phase, EndCondition::Kind::burnout)) {
    why = fmt::format("phase '{}' ends neither on a time in phase nor on a burnout: its burn "
                      "cannot be predicted",
                      phase.name);
    return false;
  }
  burn.later.push_back({pending_coast_s, pending_drop_kg, e->thrust_N, e->mass_flow_kg_s,
                        duration_s});
  pending_coast_s = 0.0;
  pending_drop_kg = 0.0;
  burn_for(*e, duration_s, propellant_kg);
  return true;
}

}  // namespace

std::optional<guidance::BurnModel> plan_burns(const BurnPlanRequest& r, std::string& why) {
  const FlightModel& model = r.model;
  const vehicle::Vehicle& veh = *model.mission().vehicle;
  const std::optional<Engines> now = engines_of(veh, r.ds, why);
  if (!now) return std::nullopt;
  if (!(now->thrust_N > 0.0)) {
    why = "no engine burns in the phase";
    return std::nullopt;
  }
  std::vector<double> propellant_kg(veh.stage_count());
  for (std::size_t k = 0; k < propellant_kg.size(); ++k) {
    propellant_kg[k] = r.x[model.layout().propellant + static_cast<int>(k)];
  }
  guidance::BurnModel burn{now->thrust_N, now->mass_flow_kg_s,
                           time_to_depletion_s(*now, propellant_kg), {}};
  if (r.through == r.phase) return burn;
  const PhaseConfig& phase = model.mission().phases[r.phase];
  burn.max_burn_s =
      std::min(burn.max_burn_s, time_in_phase_end_s(phase) - r.time_in_phase_s);
  burn_for(*now, burn.max_burn_s, propellant_kg);
  DiscreteState ds = r.ds;
  double coast_s = 0.0;
  double drop_kg = 0.0;
  for (std::size_t q = r.phase + 1; q <= r.through; ++q) {
    if (!plan_later_phase(model, q, q == r.through, ds, propellant_kg, coast_s, drop_kg, burn,
                          why)) {
      return std::nullopt;
    }
  }
  return burn;
}

std::size_t later_phase_index(const MissionConfig& mission, std::size_t phase,
                              const std::string& name, const std::string& key) {
  if (const std::optional<std::size_t> q = later_phase(mission, phase, name)) return *q;
  std::string later;
  for (std::size_t q = phase + 1; q < mission.phases.size(); ++q) {
    later += (later.empty() ? "" : ", ") + mission.phases[q].name;
  }
  throw InputError(key, fmt::format("no later phase is called '{}' (the phases after '{}': {})",
                                    name, mission.phases[phase].name,
                                    later.empty() ? "none" : later));
}

}  // namespace simspace::sim
