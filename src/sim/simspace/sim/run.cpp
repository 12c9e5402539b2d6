#include "simspace/sim/run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <string>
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
    case EventKind::end_unreachable:
      return "end_unreachable";
    case EventKind::guidance_cutoff:
      return "guidance_cutoff";
    case EventKind::guidance_cycle:
      return "guidance_cycle";
    case EventKind::phase_event:
      return "phase_event";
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
    case StopReason::end_unreachable:
      return "end_unreachable";
    case StopReason::numerical:
      return "numerical";
  }
  return "unknown";
}

std::string to_string(RunStatus status) {
  switch (status) {
    case RunStatus::completed:
      return "completed";
    case RunStatus::incomplete:
      return "incomplete";
    case RunStatus::failed:
      return "failed";
  }
  return "unknown";
}

namespace {

/// The status of a run that stopped for `reason` in phase `phase` of `m`: a stop other than
/// the last phase's own end completes the mission only when that phase has no end to reach.
RunStatus status_of(const MissionConfig& m, StopReason reason, std::size_t phase) {
  switch (reason) {
    case StopReason::completed:
      return RunStatus::completed;
    case StopReason::numerical:
      return RunStatus::failed;
    case StopReason::ground_impact:
    case StopReason::max_time:
      return phase + 1 == m.phases.size() && m.phases[phase].end.empty() ? RunStatus::completed
                                                                           : RunStatus::incomplete;
    case StopReason::end_unreachable:
      return RunStatus::incomplete;
  }
  return RunStatus::failed;
}

/// Flies phases `first` onwards from (t, x, ds) into `result`, keeping checkpoints if asked.
void fly_phases(const FlightModel& model, const RunOptions& options, std::size_t first,
                double t, VecX x, DiscreteState& ds, const Mat3* start_attitude,
                RunResult& result) {
  const MissionConfig& m = model.mission();
  FlightSystem system(model);
  PhaseRunner runner(system, ds, result.trajectory, options);
  for (std::size_t p = first; p < m.phases.size(); ++p) {
    if (options.keep_checkpoints) {
      result.checkpoints.push_back({p, t, x, ds, Mat3::Identity(), result.trajectory.rows.size(),
                                    result.events.size(), result.rhs_evaluations, result.steps});
    }
    PhaseOutcome outcome = runner.fly(p, t, x, p == first ? start_attitude : nullptr);
    if (options.keep_checkpoints) result.checkpoints.back().start_attitude = outcome.start_attitude;
    result.rhs_evaluations += outcome.rhs_evaluations;
    result.steps += outcome.steps;
    for (EventRecord& e : outcome.events) result.events.push_back(std::move(e));
    result.velocity_losses.push_back(std::move(outcome.losses));
    if (outcome.stop) {
      result.reason = *outcome.stop;
      result.status = status_of(m, result.reason, p);
      result.stop_phase = p;
      result.message = std::move(outcome.message);
      break;
    }
  }
  result.final_state = x;
  result.final_time_s = t;
  const int propellant = model.layout().propellant;
  for (std::size_t i = 0; i < m.vehicle->tank_count(); ++i) {
    result.propellant_left_kg.push_back(x[propellant + static_cast<int>(i)]);
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

RunResult run_mission(const FlightModel& model, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const MissionConfig& m = model.mission();
  if (m.phases.empty()) throw InputError("phases", "the mission has no phase");
  RunResult result;
  for (const auto& p : m.phases) result.trajectory.phase_names.push_back(p.name);
  DiscreteState ds(*m.vehicle);
  fly_phases(model, options, 0, 0.0, initial_state(model), ds, nullptr, result);
  result.wall_time_s = seconds_since(wall_start);
  return result;
}

RunResult resume_mission(const FlightModel& model, const RunResult& base, std::size_t phase,
                         const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto it = std::find_if(base.checkpoints.begin(), base.checkpoints.end(),
                               [&](const PhaseCheckpoint& c) { return c.phase == phase; });
  if (it == base.checkpoints.end()) {
    throw InputError("phases[" + std::to_string(phase) + "]",
                     "the run to resume did not keep a checkpoint at this phase's start");
  }
  const PhaseCheckpoint& c = *it;
  RunResult result;
  result.trajectory.phase_names = base.trajectory.phase_names;
  const auto rows = static_cast<std::ptrdiff_t>(c.rows);
  result.trajectory.rows.assign(base.trajectory.rows.begin(), base.trajectory.rows.begin() + rows);
  result.trajectory.phase_of_row.assign(base.trajectory.phase_of_row.begin(),
                                        base.trajectory.phase_of_row.begin() + rows);
  result.events.assign(base.events.begin(),
                       base.events.begin() + static_cast<std::ptrdiff_t>(c.events));
  result.rhs_evaluations = c.rhs_evaluations;
  result.steps = c.steps;
  result.velocity_losses.assign(
      base.velocity_losses.begin(),
      base.velocity_losses.begin() +
          static_cast<std::ptrdiff_t>(std::min(phase, base.velocity_losses.size())));
  if (options.keep_checkpoints) {
    result.checkpoints.assign(base.checkpoints.begin(), it);
  }
  DiscreteState ds = c.discrete;
  fly_phases(model, options, phase, c.t_s, c.x, ds, &c.start_attitude, result);
  result.wall_time_s = seconds_since(wall_start);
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
