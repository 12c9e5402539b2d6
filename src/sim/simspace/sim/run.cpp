#include "simspace/sim/run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <sstream>

#include "simspace/core/error.hpp"
#include "simspace/sim/phase_runner.hpp"

namespace simspace::sim {

std::string to_string(EventKind kind) {
  switch (kind) {
    case EventKind::end_condition:
      return "end_condition";
    case EventKind::burnout:
      return "burnout";
    case EventKind::ground_impact:
      return "ground_impact";
    case EventKind::max_time:
      return "max_time";
    case EventKind::step_limit:
      return "step_limit";
  }
  return "unknown";
}

std::string to_string(StopReason reason) {
  switch (reason) {
    case StopReason::completed:
      return "completed";
    case StopReason::ground_impact:
      return "ground_impact";
    case StopReason::max_time:
      return "max_time";
    case StopReason::numerical:
      return "numerical";
  }
  return "unknown";
}

RunResult run_mission(const FlightModel& model, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const MissionConfig& m = model.mission();
  const vehicle::Vehicle& veh = *m.vehicle;
  if (m.phases.empty()) throw InputError("phases", "the mission has no phase");

  RunResult result;
  for (const auto& p : m.phases) result.trajectory.phase_names.push_back(p.name);
  DiscreteState ds(veh);
  FlightSystem system(model);
  PhaseRunner runner(system, ds, result.trajectory, options);
  VecX x = initial_state(model);
  double t = 0.0;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    PhaseOutcome outcome = runner.fly(p, t, x);
    result.rhs_evaluations += outcome.rhs_evaluations;
    result.steps += outcome.steps;
    for (EventRecord& e : outcome.events) result.events.push_back(std::move(e));
    if (outcome.stop) {
      result.reason = *outcome.stop;
      result.message = std::move(outcome.message);
      break;
    }
  }
  result.final_state = x;
  result.final_time_s = t;
  const int propellant = model.layout().propellant;
  for (std::size_t i = 0; i < veh.tank_count(); ++i) {
    result.propellant_left_kg.push_back(x[propellant + static_cast<int>(i)]);
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

std::string describe_plan(const FlightModel& model) {
  const MissionConfig& m = model.mission();
  const vehicle::Vehicle& veh = *m.vehicle;
  std::ostringstream out;
  out << "mission: " << m.name << " (" << (model.six_dof() ? "6-DOF" : "3-DOF") << ", "
      << model.layout().size << " states)\n";
  DiscreteState ds(veh);
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const PhaseConfig& phase = m.phases[p];
    apply_transitions(veh, phase, static_cast<double>(p), ds);
    out << "\nphase " << p + 1 << ": " << phase.name << "\n";
    auto list = [&](const char* what, const std::vector<std::string>& names) {
      if (names.empty()) return;
      out << "  " << what << ":";
      for (const auto& n : names) out << " " << n;
      out << "\n";
    };
    list("ignite", phase.ignite);
    list("cut off", phase.cut_off);
    list("jettison", phase.jettison);
    out << "  integrator: " << phase.integrator.method << " (step "
        << phase.integrator.options.step_s << " s)\n";
    out << "  guidance: " << (phase.steering ? "yes" : "none") << ", control: "
        << (!phase.control ? "none" : (model.six_dof() ? "yes" : "ignored in 3-DOF"))
        << ", aerodynamics: " << (phase.aero ? phase.aero->name() : std::string("none")) << "\n";
    out << "  ends on:";
    for (const auto& e : phase.end) out << " " << (e.label.empty() ? "end" : e.label);
    out << "\n";
    const PhaseComputation computation(model, phase, ds);
    std::istringstream plan(computation.sequence().format());
    for (std::string line; std::getline(plan, line);) out << "  " << line << "\n";
  }
  return out.str();
}

}  // namespace simspace::sim
