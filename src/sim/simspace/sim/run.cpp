#include "simspace/sim/run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/math/interp/table.hpp"
#include "simspace/math/rotations.hpp"

namespace simspace::sim {
namespace {

std::string phase_key(const PhaseConfig& phase, const char* what) {
  return "phases." + phase.name + "." + what;
}

/// Applies a phase's transitions (paper §2.6: ignite, cut off, jettison) at time t.
void apply_transitions(const vehicle::Vehicle& veh, const PhaseConfig& phase, double t,
                       DiscreteState& ds) {
  for (const std::string& name : phase.jettison) {
    const vehicle::Vehicle::Part part = veh.part(name);
    if (part.kind == vehicle::Vehicle::Part::Kind::stage) {
      ds.jettison_stage(part.index);
    } else {
      ds.jettison_item(part.index);
    }
  }
  for (const std::string& name : phase.cut_off) {
    ds.shut_down(veh.motor_index(name));
  }
  for (const std::string& name : phase.ignite) {
    const std::size_t i = veh.motor_index(name);
    if (!ds.attached().stage(veh.motor_stage(i))) {
      throw InputError(phase_key(phase, "ignite"),
                       "motor '" + name + "' belongs to a stage already jettisoned");
    }
    ds.ignite(i, t);
  }
}

/// The attitude at the start of the first phase, from the initial conditions.
/// What an event means to the run: the EventRecord it becomes, less its time and sample.
struct EventTag {
  EventKind kind = EventKind::end_condition;
  bool ends_phase = false;  ///< an end condition of the phase (a burnout may be one)
  std::string name;         ///< as reported, e.g. "end.altitude", "burnout(stage1_motor)"
  int motor = -1;           ///< the motor that burns out, if any
};

/// A known-in-advance instant (a time end condition, a solid motor's end of burn): the
/// integration is stopped exactly there, so no step straddles the discontinuity.
struct Scheduled {
  double t_s;
  EventTag tag;
};

/// The witness functions and scheduled instants of a phase, given what is burning now.
struct PhaseEvents {
  std::vector<ode::Event> events;
  std::vector<EventTag> tags;  ///< one per event
  std::vector<Scheduled> scheduled;
};

bool is_burning(const vehicle::Vehicle& veh, const DiscreteState& ds, std::size_t i) {
  return !std::isnan(ds.ignition_time_s(i)) && !ds.cut_off(i) &&
         ds.attached().stage(veh.motor_stage(i));
}

std::string burnout_name(const vehicle::Vehicle& veh, std::size_t i) {
  return "burnout(" + veh.motor(i).name() + ")";
}

/// Adds the burnout of motor i: a scheduled end of burn for a solid motor, a propellant
/// depletion witness for a liquid one.
void add_burnout(const FlightModel& model, const DiscreteState& ds, std::size_t i, EventTag tag,
                 PhaseEvents& out) {
  const vehicle::Vehicle& veh = *model.mission().vehicle;
  tag.kind = EventKind::burnout;
  tag.motor = static_cast<int>(i);
  if (const auto* solid = veh.motor(i).solid()) {
    out.scheduled.push_back({solid->burnout_time_s(ds.ignition_time_s(i)), std::move(tag)});
    return;
  }
  const int k = model.layout().propellant + static_cast<int>(veh.motor_tank(i));
  out.events.push_back(
      ode::Event{tag.name, [k](double, const VecX& x) { return x[k]; }, ode::Direction::falling});
  out.tags.push_back(std::move(tag));
}

PhaseEvents make_events(FlightSystem& system, const PhaseConfig& phase, const DiscreteState& ds) {
  const FlightModel& model = system.model();
  const MissionConfig& m = model.mission();
  const vehicle::Vehicle& veh = *m.vehicle;
  const FlightVariables& v = model.vars();
  const StateLayout& l = model.layout();
  const double phase_start_s = ds.phase_start_s();
  PhaseEvents out;
  FlightSystem* sys = &system;
  auto scalar_at = [sys](VarId id) {
    return [sys, id](double t, const VecX& x) {
      sys->evaluate(t, x);
      return sys->workspace().scalar(id);
    };
  };
  auto v_ned_at = [sys, v](double t, const VecX& x) {
    sys->evaluate(t, x);
    return Vec3(Eigen::Map<const Vec3>(sys->workspace().view(v.v_ned).data()));
  };
  auto add = [&](ode::Event e, EventTag tag) {
    out.events.push_back(std::move(e));
    out.tags.push_back(std::move(tag));
  };
  std::vector<char> burnout_is_phase_end(veh.motor_count(), 0);
  for (const EndCondition& c : phase.end) {
    using K = EndCondition::Kind;
    const EventTag tag{EventKind::end_condition, true, c.label.empty() ? "end" : c.label, -1};
    const double value = c.value;
    const ode::Direction dir = c.direction;
    switch (c.kind) {
      case K::mission_time:
        out.scheduled.push_back({value, tag});
        break;
      case K::phase_time:
        out.scheduled.push_back({phase_start_s + value, tag});
        break;
      case K::altitude:
      case K::mach:
      case K::dynamic_pressure:
      case K::variable: {
        const VarId id = c.kind == K::altitude           ? v.altitude
                         : c.kind == K::mach             ? v.mach
                         : c.kind == K::dynamic_pressure ? v.qbar
                                                         : model.registry().find(c.variable);
        if (model.registry().size(id) != 1) {
          throw InputError(phase_key(phase, "end.variable"),
                           "'" + c.variable + "' is not a scalar flight variable");
        }
        auto g = scalar_at(id);
        add({tag.name, [g, value](double t, const VecX& x) { return g(t, x) - value; }, dir}, tag);
        break;
      }
      case K::inertial_speed:
        add({tag.name,
             [l, value](double, const VecX& x) { return x.segment<3>(l.v).norm() - value; }, dir},
            tag);
        break;
      case K::relative_speed:
        add({tag.name,
             [v_ned_at, value](double t, const VecX& x) { return v_ned_at(t, x).norm() - value; },
             dir},
            tag);
        break;
      case K::flight_path_angle:
        add({tag.name,
             [v_ned_at, value](double t, const VecX& x) {
               const Vec3 ned = v_ned_at(t, x);
               const double n = ned.norm();
               return (n > 0 ? std::asin(std::clamp(-ned.z() / n, -1.0, 1.0)) : 0.0) - value;
             },
             dir},
            tag);
        break;
      case K::apogee:
        add({tag.name,
             [l](double, const VecX& x) {
               return x.segment<3>(l.r).dot(x.segment<3>(l.v)) / x.segment<3>(l.r).norm();
             },
             ode::Direction::falling},
            tag);
        break;
      case K::burnout: {
        const std::size_t i = veh.motor_index(c.motor);
        if (!is_burning(veh, ds, i)) {
          throw InputError(phase_key(phase, "end.burnout"),
                           "motor '" + c.motor + "' is not burning in this phase");
        }
        burnout_is_phase_end[i] = 1;
        add_burnout(model, ds, i, tag, out);
        break;
      }
    }
  }
  // Every other burning motor's burnout is located too: it is a discontinuity of the
  // right-hand side, and the integration restarts there.
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (is_burning(veh, ds, i) && !burnout_is_phase_end[i]) {
      add_burnout(model, ds, i, {EventKind::burnout, false, burnout_name(veh, i), -1}, out);
    }
  }
  if (m.simulation.stop_at_ground_impact) {
    add({"ground_impact", scalar_at(v.altitude), ode::Direction::falling},
        {EventKind::ground_impact, false, "ground_impact", -1});
  }
  return out;
}

}  // namespace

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
  DiscreteState ds(veh);
  for (const auto& p : m.phases) result.trajectory.phase_names.push_back(p.name);

  FlightSystem system(model);
  VecX x = initial_state(model);
  double t = 0.0;
  auto record = [&](double tt, const VecX& xx) {
    result.trajectory.rows.push_back(sample_trajectory(system, ds, tt, xx));
    result.trajectory.phase_of_row.push_back(ds.phase());
    if (options.progress) options.progress(tt, ds.phase(), result.trajectory.rows.back());
  };
  auto record_event = [&](const std::string& phase, const std::string& name, EventKind kind,
                          bool ends_phase = false, int motor = -1) {
    record(t, x);
    result.events.push_back({phase, name, kind, ends_phase, motor, t, result.trajectory.rows.back()});
  };
  const StateLayout& layout = model.layout();
  const double t_max = m.simulation.max_time_s;

  bool stopped = false;
  for (std::size_t p = 0; p < m.phases.size() && !stopped; ++p) {
    const PhaseConfig& phase = m.phases[p];
    const Mat3 dcm_at_start =
        model.motion().phase_start_attitude(model, p, x, system.workspace());
    ds.begin_phase(p, t, dcm_at_start);
    apply_transitions(veh, phase, t, ds);
    const PhaseComputation computation(model, phase, ds);
    system.set_phase(&computation, t);
    if (phase.end.empty() && p + 1 < m.phases.size()) {
      throw InputError(phase_key(phase, "end"),
                       "a phase other than the last needs an end condition");
    }
    auto stepper = ode::make_stepper(phase.integrator.method, phase.integrator.options);
    ode::IntegrateOptions opts;
    opts.event_time_tol_s = m.simulation.event_time_tol_s;
    opts.output_interval_s = m.simulation.output_interval_s;
    opts.output_origin_s = 0.0;
    // Rows on the output grid; integrate() also reports its final instant, which is
    // dropped after the call and recorded with its event instead.
    opts.observer = record;
    bool phase_done = false;
    try {
      record(t, x);  // the phase's first row, after its transitions
      while (!phase_done && !stopped) {
        // Liquid motors ignited on an empty tank burn out at once.
        for (std::size_t i = 0; i < veh.motor_count(); ++i) {
          if (is_burning(veh, ds, i) && !veh.motor(i).is_solid() &&
              x[layout.propellant + static_cast<int>(veh.motor_tank(i))] <= 0.0) {
            ds.shut_down(i);
          }
        }
        const PhaseEvents ev = make_events(system, phase, ds);
        double t_stop = t_max;
        for (const Scheduled& s : ev.scheduled) {
          if (s.t_s > t && s.t_s < t_stop) t_stop = s.t_s;
        }
        opts.t_end = t_stop;
        if (!(t_stop > t)) {
          result.reason = StopReason::max_time;
          result.message =
              fmt::format("maximum time {} s reached in phase '{}'", t_max, phase.name);
          record_event(phase.name, "max_time", EventKind::max_time);
          stopped = true;
          break;
        }
        const double t_call = t;
        stepper->initialize(system, t, x);
        const long evals_before = stepper->evaluations();
        const ode::IntegrateResult r = ode::integrate(system, *stepper, ev.events, opts);
        result.trajectory.rows.pop_back();
        result.trajectory.phase_of_row.pop_back();
        result.rhs_evaluations += stepper->evaluations() - evals_before;
        result.steps += r.steps;
        t = r.t;
        x = r.x;

        if (r.reason == ode::IntegrateResult::Reason::max_steps) {
          result.reason = StopReason::numerical;
          result.message =
              fmt::format("step limit reached at t = {} s in phase '{}'", t, phase.name);
          record_event(phase.name, "step_limit", EventKind::step_limit);
          stopped = true;
          break;
        }
        std::vector<EventTag> happened;
        if (r.reason == ode::IntegrateResult::Reason::event) {
          happened.push_back(ev.tags[static_cast<std::size_t>(r.event_index)]);
        }
        // Every scheduled instant this call reached happened too, also when a located event
        // ended the call on (or within the event tolerance of) that instant.
        const double reach = t + m.simulation.event_time_tol_s;
        for (const Scheduled& s : ev.scheduled) {
          if (s.t_s > t_call && s.t_s <= reach) happened.push_back(s.tag);
        }
        if (happened.empty()) {
          result.reason = StopReason::max_time;
          result.message = fmt::format("maximum time {} s reached in phase '{}'", t, phase.name);
          record_event(phase.name, "max_time", EventKind::max_time);
          stopped = true;
          break;
        }
        // Burnouts first (several may coincide), then a phase end or the stop.
        std::stable_partition(happened.begin(), happened.end(), [](const EventTag& tag) {
          return tag.kind == EventKind::burnout && !tag.ends_phase;
        });
        for (const EventTag& tag : happened) {
          if (tag.motor >= 0) ds.shut_down(static_cast<std::size_t>(tag.motor));
        }
        for (const EventTag& tag : happened) {
          record_event(phase.name, tag.name, tag.kind, tag.ends_phase, tag.motor);
          if (tag.kind == EventKind::ground_impact) {
            result.reason = StopReason::ground_impact;
            result.message =
                fmt::format("ground impact at t = {:.6f} s in phase '{}'", t, phase.name);
            stopped = true;
          } else if (tag.ends_phase) {
            phase_done = true;
            if (p + 1 == m.phases.size()) {
              result.reason = StopReason::completed;
              result.message = fmt::format("last phase '{}' ended on {} at t = {:.6f} s",
                                           phase.name, tag.name, t);
            }
          }
          if (stopped || phase_done) break;
        }
      }
    } catch (const NumericalError& e) {
      result.reason = StopReason::numerical;
      result.message = fmt::format("phase '{}': {}", phase.name, e.what());
      stopped = true;
    } catch (const env::OutOfRange& e) {
      result.reason = StopReason::numerical;
      result.message = fmt::format("phase '{}': {}", phase.name, e.what());
      stopped = true;
    }
  }
  result.final_state = x;
  result.final_time_s = t;
  for (std::size_t i = 0; i < veh.tank_count(); ++i) {
    result.propellant_left_kg.push_back(x[layout.propellant + static_cast<int>(i)]);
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
