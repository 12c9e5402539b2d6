#include "simspace/sim/phase_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/ode/integrate.hpp"

namespace simspace::sim {

namespace {

/// Jettison, cut off, ignite (paper §2.6), in that order; errors keyed by `phase` and `where`
/// ("ignite", "events[0].ignite").
void apply_actions(const vehicle::Vehicle& veh, const PhaseConfig& phase,
                   const std::vector<std::string>& jettison,
                   const std::vector<std::string>& cut_off, const std::vector<std::string>& ignite,
                   const std::string& where, double t, DiscreteState& ds);

}  // namespace

void apply_transitions(const vehicle::Vehicle& veh, const PhaseConfig& phase, double t,
                       DiscreteState& ds) {
  apply_actions(veh, phase, phase.jettison, phase.cut_off, phase.ignite, "", t, ds);
}

namespace {

void apply_actions(const vehicle::Vehicle& veh, const PhaseConfig& phase,
                   const std::vector<std::string>& jettison,
                   const std::vector<std::string>& cut_off, const std::vector<std::string>& ignite,
                   const std::string& where, double t, DiscreteState& ds) {
  const std::string ignite_key = where + "ignite";
  for (const std::string& name : jettison) {
    const vehicle::Vehicle::Part part = veh.part(name);
    if (part.kind == vehicle::Vehicle::Part::Kind::stage) {
      ds.jettison_stage(part.index);
    } else {
      ds.jettison_item(part.index);
    }
  }
  // A cross-fed engine whose tank left with a jettisoned stage has no propellant: it stops.
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (!ds.attached().stage(veh.motor_tank(i)) && !std::isnan(ds.ignition_time_s(i)) &&
        !ds.cut_off(i)) {
      ds.shut_down(i);
    }
  }
  for (const std::string& name : cut_off) ds.shut_down(veh.motor_index(name));
  for (const std::string& name : ignite) {
    const std::size_t i = veh.motor_index(name);
    if (!ds.attached().stage(veh.motor_stage(i))) {
      throw InputError(phase_key(phase, ignite_key.c_str()),
                       "motor '" + name + "' belongs to a stage already jettisoned");
    }
    if (!ds.attached().stage(veh.motor_tank(i))) {
      throw InputError(phase_key(phase, ignite_key.c_str()),
                       "motor '" + name + "' is fed from the tank of stage '" +
                           veh.stage(veh.motor_tank(i)).name + "', already jettisoned");
    }
    if (veh.motor(i).is_solid() && !std::isnan(ds.ignition_time_s(i))) {
      throw InputError(phase_key(phase, ignite_key.c_str()),
                       "motor '" + name + "' is a solid motor already ignited: it cannot be relit");
    }
    ds.ignite(i, t);
  }
}

/// Whether t is a time of the output grid k * interval (within rounding).
bool on_output_grid(double t, double interval) {
  if (!(interval > 0.0)) return false;
  const double k = std::round(t / interval);
  return std::abs(k * interval - t) <= 1e-9 * std::max(1.0, std::abs(t));
}

/// A phase whose every end is a mission time at or before `t`: none of them can occur.
bool ends_are_past(const PhaseConfig& phase, double t) {
  return !phase.end.empty() &&
         std::all_of(phase.end.begin(), phase.end.end(), [&](const EndCondition& c) {
           return c.kind == EndCondition::Kind::mission_time && c.value <= t;
         });
}

}  // namespace

std::string PhaseRunner::before_its_end(const PhaseConfig& phase) const {
  if (phase.end.empty()) return "";
  return fmt::format(", before its end (phases[{}].end)", phase_index_);
}

PhaseRunner::PhaseRunner(FlightSystem& system, DiscreteState& ds, Trajectory& trajectory,
                         const RunOptions& options)
    : system_(system),
      model_(system.model()),
      ds_(ds),
      trajectory_(trajectory),
      options_(options) {}

void PhaseRunner::record(double t, const VecX& x, bool grid) {
  trajectory_.rows.push_back(grid && options_.grid_columns
                                 ? sample_columns(system_, ds_, t, x, *options_.grid_columns)
                                 : sample_trajectory(system_, ds_, t, x));
  if (losses_ && !options_.grid_columns) {  // the workspace holds the evaluation at (t, x)
    losses_->add(t, loss_rates(model_, system_.workspace(), ds_),
                 x.segment<3>(model_.layout().v).norm());
  }
  trajectory_.phase_of_row.push_back(ds_.phase());
  if (options_.progress) options_.progress(t, ds_.phase(), trajectory_.rows.back());
}

void PhaseRunner::record_event(PhaseOutcome& out, const PhaseConfig& phase, const EventTag& tag,
                               double t, const VecX& x) {
  record(t, x);
  EventRecord e;
  e.phase = phase.name;
  e.name = tag.name;
  e.kind = tag.kind;
  e.ends_phase = tag.ends_phase;
  e.motor = tag.motor;
  e.t_s = t;
  e.sample = trajectory_.rows.back();
  if (tag.kind == EventKind::phase_event) {
    e.event = tag.event;
    e.state = x;
  }
  out.events.push_back(std::move(e));
}

void PhaseRunner::stop(PhaseOutcome& out, StopReason reason, std::string message, double t,
                       const VecX& x, const PhaseConfig& phase, EventKind kind,
                       const char* name) {
  out.stop = reason;
  out.message = std::move(message);
  record_event(out, phase, EventTag{kind, false, name, -1}, t, x);
}

void PhaseRunner::shut_down_empty_tanks(const VecX& x) {
  const vehicle::Vehicle& veh = *model_.mission().vehicle;
  const int propellant = model_.layout().propellant;
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (ds_.burning(veh, i) && !veh.motor(i).is_solid() &&
        x[propellant + static_cast<int>(veh.motor_tank(i))] <= 0.0) {
      ds_.shut_down(i);
    }
  }
}

PhaseOutcome PhaseRunner::fly(std::size_t p, double& t, VecX& x, const Mat3* start_attitude) {
  const MissionConfig& m = model_.mission();
  const PhaseConfig& phase = m.phases.at(p);
  phase_index_ = p;
  last_phase_ = p + 1 == m.phases.size();
  // Called also when the attitude is given: it may normalise the state (the quaternion).
  const Mat3 derived = model_.motion().phase_start_attitude(model_, p, x, system_.workspace());
  const Mat3 attitude = start_attitude != nullptr ? *start_attitude : derived;
  ds_.begin_phase(p, t, attitude);
  apply_transitions(*m.vehicle, phase, t, ds_);
  computation_ = std::make_unique<PhaseComputation>(model_, phase, ds_);
  system_.set_phase(computation_.get(), t);
  fired_.assign(phase.events.size(), 0);
  if (phase.end.empty() && !last_phase_) {
    throw InputError(phase_key(phase, "end"), "a phase other than the last needs an end condition");
  }
  auto stepper = ode::make_stepper(phase.integrator.method, phase.integrator.options);
  PhaseOutcome out;
  out.start_attitude = attitude;
  guidance_.reset();
  losses_.emplace(phase.name);
  try {
    if (phase.explicit_guidance) {
      guidance_.emplace(model_, p);
      guidance_->update(system_, ds_, t, x);
    }
    record(t, x);  // the phase's first row, after its transitions
    fire_events_already_met(phase, t, x, out);
    if (ends_are_past(phase, t)) {
      stop(out, StopReason::end_unreachable,
           fmt::format("phase '{}' starts at t = {:.6f} s, after every end time it has "
                       "(phases[{}].end): it cannot end", phase.name, t, phase_index_),
           t, x, phase, EventKind::end_unreachable, "end_unreachable");
    }
    while (!out.stop && integrate_to_next_event(phase, *stepper, t, x, out)) {
    }
  } catch (const NumericalError& e) {
    out.stop = StopReason::numerical;
    out.message = fmt::format("phase '{}': {}", phase.name, e.what());
  } catch (const env::OutOfRange& e) {
    out.stop = StopReason::numerical;
    out.message = fmt::format("phase '{}': {}", phase.name, e.what());
  }
  out.losses = losses_->losses();
  losses_.reset();
  system_.set_phase(nullptr, t);  // the computation ends with this call
  computation_.reset();
  guidance_.reset();
  return out;
}

bool PhaseRunner::integrate_to_next_event(const PhaseConfig& phase, ode::Stepper& stepper,
                                          double& t, VecX& x, PhaseOutcome& out) {
  const SimulationConfig& sim = model_.mission().simulation;
  shut_down_empty_tanks(x);
  PhaseEvents ev = make_phase_events(system_, phase, ds_);
  add_in_phase_events(system_, phase, ds_, fired_, ev);
  add_guidance_instants(phase, ev);
  double t_stop = sim.max_time_s;
  for (const ScheduledEvent& s : ev.scheduled) {
    if (s.t_s > t && s.t_s < t_stop) t_stop = s.t_s;
  }
  if (!(t_stop > t)) {
    stop(out, StopReason::max_time,
         fmt::format("maximum time {} s (simulation.max_time) reached in phase '{}'{}",
                     sim.max_time_s, phase.name, before_its_end(phase)), t, x,
         phase, EventKind::max_time, "max_time");
    return false;
  }
  if (out.steps >= sim.max_steps_per_phase) {
    stop_at_step_limit(out, phase, t, x);
    return false;
  }
  ode::IntegrateOptions opts;
  opts.t_end = t_stop;
  opts.max_steps = sim.max_steps_per_phase - out.steps;
  opts.event_time_tol_s = sim.event_time_tol_s;
  opts.output_interval_s = sim.output_interval_s;
  opts.output_origin_s = 0.0;
  // Rows on the output grid; integrate() also reports its final instant, which is dropped
  // after the call and recorded with its event instead.
  opts.observer = [this](double tt, const VecX& xx) { record(tt, xx, true); };
  const double t_call = t;
  stepper.initialize(system_, t, x);
  const long evals_before = stepper.evaluations();
  const ode::IntegrateResult r = ode::integrate(system_, stepper, ev.events, opts);
  trajectory_.rows.pop_back();
  trajectory_.phase_of_row.pop_back();
  out.rhs_evaluations += stepper.evaluations() - evals_before;
  out.steps += r.steps;
  t = r.t;
  x = r.x;
  if (r.reason == ode::IntegrateResult::Reason::max_steps) {
    stop_at_step_limit(out, phase, t, x);
    return false;
  }
  std::vector<EventTag> happened;
  if (r.reason == ode::IntegrateResult::Reason::event) {
    happened.push_back(ev.tags[static_cast<std::size_t>(r.event_index)]);
  }
  // Every scheduled instant this call reached happened too, also when a located event ended
  // the call on (or within the event tolerance of) that instant.
  const double reach = t + sim.event_time_tol_s;
  for (const ScheduledEvent& s : ev.scheduled) {
    if (s.t_s > t_call && s.t_s <= reach) happened.push_back(s.tag);
  }
  if (!happened.empty() && on_output_grid(t, sim.output_interval_s) &&
      std::all_of(happened.begin(), happened.end(), [](const EventTag& tag) {
        return tag.kind == EventKind::guidance_cycle;
      })) {
    record(t, x, true);  // a grid row the call's end would otherwise drop: no event records it
  }
  if (happened.empty()) {
    stop(out, StopReason::max_time,
         fmt::format("maximum time {} s (simulation.max_time) reached in phase '{}'{}", t,
                     phase.name, before_its_end(phase)), t, x, phase,
         EventKind::max_time, "max_time");
    return false;
  }
  return handle_events(phase, std::move(happened), t, x, out);
}

void PhaseRunner::add_guidance_instants(const PhaseConfig& phase, PhaseEvents& ev) const {
  if (!guidance_) return;
  if (const auto next = guidance_->next_cycle_s()) {
    ev.scheduled.push_back({*next, {EventKind::guidance_cycle, false, "guidance_cycle", -1}});
  }
  const auto cutoff = guidance_->cutoff_s();
  if (cutoff && ends_on(phase, EndCondition::Kind::guidance_cutoff)) {
    ev.scheduled.push_back(
        {*cutoff, {EventKind::guidance_cutoff, true, "end.guidance_cutoff", -1}});
  }
}

void PhaseRunner::fire_in_phase_event(const PhaseConfig& phase, std::size_t k, double t) {
  const PhaseEvent& e = phase.events.at(k);
  fired_.at(k) = 1;
  apply_actions(*model_.mission().vehicle, phase, e.jettison, e.cut_off, e.ignite,
                fmt::format("events[{}].", k), t, ds_);
  if (!e.jettison.empty()) {
    computation_ = std::make_unique<PhaseComputation>(model_, phase, ds_);
    system_.set_phase(computation_.get(), ds_.phase_start_s());
  }
}

void PhaseRunner::fire_events_already_met(const PhaseConfig& phase, double t, const VecX& x,
                                          PhaseOutcome& out) {
  if (phase.events.empty()) return;
  PhaseEvents ev;
  add_in_phase_events(system_, phase, ds_, fired_, ev);
  std::vector<EventTag> met;
  for (std::size_t i = 0; i < ev.events.size(); ++i) {
    const ode::Event& e = ev.events[i];
    if (e.dir == ode::Direction::either) continue;  // no side is "met"
    const double g = e.g(t, x);
    if (e.dir == ode::Direction::falling ? g < 0.0 : g > 0.0) met.push_back(ev.tags[i]);
  }
  for (const ScheduledEvent& s : ev.scheduled) {
    if (s.t_s <= t) met.push_back(s.tag);
  }
  for (const EventTag& tag : met) {
    fire_in_phase_event(phase, static_cast<std::size_t>(tag.event), t);
    record_event(out, phase, tag, t, x);
  }
}

void PhaseRunner::shut_down_burning() {
  const vehicle::Vehicle& veh = *model_.mission().vehicle;
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (ds_.burning(veh, i)) ds_.shut_down(i);
  }
}

void PhaseRunner::stop_at_step_limit(PhaseOutcome& out, const PhaseConfig& phase, double t,
                                     const VecX& x) {
  const long limit = model_.mission().simulation.max_steps_per_phase;
  stop(out, StopReason::numerical,
       fmt::format("step limit reached at t = {} s in phase '{}': {} integrator steps, the most "
                   "a phase may take (k_max_steps_per_phase); a larger step or looser "
                   "tolerances (integrator: step, abs_tol, rel_tol, min_step) take fewer",
                   t, phase.name, limit),
       t, x, phase, EventKind::step_limit, "step_limit");
}

bool PhaseRunner::handle_events(const PhaseConfig& phase, std::vector<EventTag> happened,
                                double t, const VecX& x, PhaseOutcome& out) {
  // Burnouts first (several may coincide), then a phase end or the stop.
  std::stable_partition(happened.begin(), happened.end(), [](const EventTag& tag) {
    return tag.kind == EventKind::burnout && !tag.ends_phase;
  });
  for (const EventTag& tag : happened) {
    if (tag.motor >= 0) ds_.shut_down(static_cast<std::size_t>(tag.motor));
  }
  // A guidance cycle that coincides with the phase's end is moot; alone, it is not recorded.
  const bool ends = std::any_of(happened.begin(), happened.end(), [](const EventTag& tag) {
    return tag.ends_phase || tag.kind == EventKind::ground_impact;
  });
  for (const EventTag& tag : happened) {
    if (tag.kind == EventKind::guidance_cycle) {
      if (!ends) guidance_->update(system_, ds_, t, x);
      continue;
    }
    if (tag.kind == EventKind::guidance_cutoff) shut_down_burning();
    if (tag.kind == EventKind::phase_event) {
      fire_in_phase_event(phase, static_cast<std::size_t>(tag.event), t);
    }
    record_event(out, phase, tag, t, x);
    if (tag.kind == EventKind::ground_impact) {
      out.stop = StopReason::ground_impact;
      out.message = fmt::format("ground impact at t = {:.6f} s in phase '{}'{}", t, phase.name,
                                before_its_end(phase));
      return false;
    }
    if (tag.ends_phase) {
      if (last_phase_) {
        out.stop = StopReason::completed;
        out.message = fmt::format("last phase '{}' ended on {} at t = {:.6f} s", phase.name,
                                  tag.name, t);
      }
      return false;
    }
  }
  return true;
}

}  // namespace simspace::sim
