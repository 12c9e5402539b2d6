#include "simspace/sim/flight_sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/sim/flight_tangent.hpp"
#include "simspace/sim/phase_events.hpp"
#include "simspace/sim/phase_runner.hpp"

namespace simspace::sim {
namespace {

/// Relative move of the central differences taken here (event partials, start attitudes,
/// scheduled instants): values smooth to rounding, so truncation ~1e-12 and rounding ~1e-10.
constexpr double k_rel = 1e-6;

/// The step along column j of (dt, dx, instants) whose largest relative move is k_rel.
double direction_step(double t, const VecX& x, const RowVecX& dt, const MatX& dx,
                      const flow::DiscreteTangent& instants, Eigen::Index j) {
  double s = std::max(std::abs(dt[j]), std::abs(instants.phase_start[j]));
  if (instants.ignitions.rows() > 0) s = std::max(s, instants.ignitions.col(j).cwiseAbs().maxCoeff());
  s /= std::max(std::abs(t), 1.0);
  s = std::max(s, instants.attitude.col(j).cwiseAbs().maxCoeff());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    s = std::max(s, std::abs(dx(i, j)) / std::max(std::abs(x[i]), 1.0));
  }
  return s > 0.0 ? k_rel / s : 0.0;
}

VecX mat_to_flat(const Mat3& m) { return Eigen::Map<const VecX>(m.data(), 9); }

/// One parameter's two missions, each with its own system and the current phase's blocks.
struct Perturbed {
  const ParameterModels* p = nullptr;
  std::unique_ptr<FlightSystem> system[2];  // +step, -step
  std::unique_ptr<PhaseComputation> computation[2];
  bool active = false;  // in the current phase
};

class SensitivityFlight {
 public:
  SensitivityFlight(const FlightModel& model, std::span<const ParameterModels> parameters,
                    const std::function<void(const ode::TangentPoint&)>& on_sample);
  SensitivityRunResult run();

 private:
  void check_phase(const PhaseConfig& phase, std::size_t k) const;
  void start_phase(std::size_t k);
  Mat3 start_attitude(std::size_t k, MatX& attitude_tangent);
  void activate(std::size_t k);
  /// One integration to the next event or scheduled instant; false when the phase is over.
  bool fly_to_next_event(const PhaseConfig& phase, SensitivityRunResult& out);
  ode::SensitivityEvent with_partials(const PhaseEvents& ev, std::size_t i,
                                      const std::vector<PhaseEvents>& perturbed_events);
  RowVecX scheduled_tangent(const PhaseConfig& phase, std::size_t index,
                            const std::vector<PhaseEvents>& perturbed_events);
  void shut_down_empty_tanks();

  const FlightModel& model_;
  std::span<const ParameterModels> parameters_;
  const std::function<void(const ode::TangentPoint&)>& on_sample_;
  int m_;
  FlightSystem system_;
  DiscreteState ds_;
  flow::DiscreteTangent instants_;
  std::unique_ptr<PhaseComputation> computation_;
  std::vector<Perturbed> perturbed_;
  ode::TangentPoint point_;
  std::size_t phase_ = 0;
  bool started_ = false;
};

SensitivityFlight::SensitivityFlight(const FlightModel& model,
                                     std::span<const ParameterModels> parameters,
                                     const std::function<void(const ode::TangentPoint&)>& on_sample)
    : model_(model),
      parameters_(parameters),
      on_sample_(on_sample),
      m_(static_cast<int>(parameters.size())),
      system_(model),
      ds_(*model.mission().vehicle) {
  if (m_ < 1) throw InputError("parameters", "expected at least one parameter");
  instants_ = flow::DiscreteTangent::zero(model.mission().vehicle->motor_count(), m_);
  for (const ParameterModels& p : parameters_) {
    if (p.plus == nullptr || p.minus == nullptr || !(p.step > 0.0)) {
      throw InputError("parameters", "each parameter needs its two missions and a step > 0");
    }
    Perturbed q;
    q.p = &p;
    q.system[0] = std::make_unique<FlightSystem>(*p.plus);
    q.system[1] = std::make_unique<FlightSystem>(*p.minus);
    perturbed_.push_back(std::move(q));
  }
  const VecX x0 = initial_state(model);
  point_ = ode::TangentPoint::fixed(0.0, x0, m_);
  for (int j = 0; j < m_; ++j) {
    const ParameterModels& p = parameters_[static_cast<std::size_t>(j)];
    point_.dx.col(j) = (initial_state(*p.plus) - initial_state(*p.minus)) / (2.0 * p.step);
  }
}

void SensitivityFlight::check_phase(const PhaseConfig& phase, std::size_t k) const {
  const std::string key = fmt::format("phases[{}]", k);
  if (phase.integrator.method != "rk4") {
    throw InputError(key + ".integrator", fmt::format("sensitivities are carried through rk4 "
                                                      "phases only; this one is '{}'",
                                                      phase.integrator.method));
  }
  if (phase.explicit_guidance) {
    throw InputError(key + ".guidance", "sensitivities are not carried through explicit "
                                        "guidance yet; use finite differences");
  }
  if (!phase.events.empty()) {
    throw InputError(key + ".events", "sensitivities are not carried through in-phase events "
                                      "yet; use finite differences");
  }
  if (phase.end.empty()) {
    throw InputError(key + ".end", "sensitivities need every phase to end on a condition");
  }
}

Mat3 SensitivityFlight::start_attitude(std::size_t k, MatX& attitude_tangent) {
  const MotionModel& motion = model_.motion();
  const bool after_a_phase = started_;
  // The nominal attitude: for 3-DOF the last command, so the old phase is evaluated at its end.
  if (after_a_phase) system_.evaluate(point_.t, point_.x);
  VecX x = point_.x;
  const Mat3 attitude = motion.phase_start_attitude(model_, k, x, system_.workspace());
  attitude_tangent = MatX::Zero(9, m_);
  MatX dx = point_.dx;
  for (Eigen::Index j = 0; j < m_; ++j) {
    const double h = direction_step(point_.t, point_.x, point_.dt, point_.dx, instants_, j);
    if (h == 0.0) continue;
    VecX moved[2];
    Mat3 moved_attitude[2];
    for (int s = 0; s < 2; ++s) {
      const double hs = s == 0 ? h : -h;
      moved[s] = point_.x + hs * point_.dx.col(j);
      const DiscreteState moved_ds = instants_.moved(ds_, j, hs);
      if (after_a_phase) {
        system_.use_discrete(moved_ds);
        system_.evaluate(point_.t + hs * point_.dt[j], moved[s]);
      }
      moved_attitude[s] = motion.phase_start_attitude(model_, k, moved[s], system_.workspace());
    }
    if (after_a_phase) system_.use_discrete(ds_);
    attitude_tangent.col(j) = mat_to_flat(moved_attitude[0] - moved_attitude[1]) / (2.0 * h);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      // A component the start changes (the renormalised quaternion) takes its difference.
      if (moved[0][i] != point_.x[i] + h * point_.dx(i, j) ||
          moved[1][i] != point_.x[i] - h * point_.dx(i, j)) {
        dx(i, j) = (moved[0][i] - moved[1][i]) / (2.0 * h);
      }
    }
  }
  // The parameters' own part: the two missions at the nominal end (the old phase's commands).
  for (std::size_t j = 0; j < perturbed_.size(); ++j) {
    Perturbed& q = perturbed_[j];
    if (after_a_phase && !q.active) continue;
    Mat3 a[2];
    for (int s = 0; s < 2; ++s) {
      VecX xs = point_.x;
      if (after_a_phase) q.system[s]->evaluate(point_.t, xs);
      a[s] = motion.phase_start_attitude(q.system[s]->model(), k, xs, q.system[s]->workspace());
    }
    attitude_tangent.col(static_cast<Eigen::Index>(j)) +=
        mat_to_flat(a[0] - a[1]) / (2.0 * q.p->step);
  }
  point_.x = x;
  point_.dx = dx;
  return attitude;
}

void SensitivityFlight::activate(std::size_t k) {
  for (Perturbed& q : perturbed_) {
    q.active = q.p->only_phase == std::numeric_limits<std::size_t>::max() || q.p->only_phase == k;
    for (int s = 0; s < 2; ++s) {
      q.system[s]->set_phase(nullptr, point_.t);
      q.computation[s].reset();
      if (!q.active) continue;
      const FlightModel& pm = q.system[s]->model();
      q.computation[s] = std::make_unique<PhaseComputation>(pm, pm.mission().phases.at(k), ds_);
      q.system[s]->set_phase(q.computation[s].get(), point_.t);
    }
  }
}

void SensitivityFlight::start_phase(std::size_t k) {
  const PhaseConfig& phase = model_.mission().phases.at(k);
  check_phase(phase, k);
  MatX attitude_tangent;
  const Mat3 attitude = start_attitude(k, attitude_tangent);
  ds_.begin_phase(k, point_.t, attitude);
  instants_.phase_start = point_.dt;
  instants_.attitude = attitude_tangent;
  const vehicle::Vehicle& veh = *model_.mission().vehicle;
  std::vector<double> ignitions(veh.motor_count());
  for (std::size_t i = 0; i < veh.motor_count(); ++i) ignitions[i] = ds_.ignition_time_s(i);
  apply_transitions(veh, phase, point_.t, ds_);
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    const double t_ign = ds_.ignition_time_s(i);
    if (!(t_ign == ignitions[i])) instants_.ignitions.row(static_cast<Eigen::Index>(i)) = point_.dt;
  }
  system_.set_phase(nullptr, point_.t);
  computation_ = std::make_unique<PhaseComputation>(model_, phase, ds_);
  system_.set_phase(computation_.get(), point_.t);
  activate(k);
  phase_ = k;
  started_ = true;
}

void SensitivityFlight::shut_down_empty_tanks() {
  const vehicle::Vehicle& veh = *model_.mission().vehicle;
  const int propellant = model_.layout().propellant;
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (ds_.burning(veh, i) && !veh.motor(i).is_solid() &&
        point_.x[propellant + static_cast<int>(veh.motor_tank(i))] <= 0.0) {
      ds_.shut_down(i);
    }
  }
}

ode::SensitivityEvent SensitivityFlight::with_partials(
    const PhaseEvents& ev, std::size_t i, const std::vector<PhaseEvents>& perturbed_events) {
  const ode::Event& e = ev.events[i];
  ode::SensitivityEvent out;
  out.name = e.name;
  out.dir = e.dir;
  out.g = e.g;
  out.partials = [this, g = e.g, i, &perturbed_events](double t, const VecX& x) {
    ode::EventPartials p;
    const double ht = k_rel * std::max(std::abs(t), 1.0);
    p.g_t = (g(t + ht, x) - g(t - ht, x)) / (2.0 * ht);
    p.g_x = VecX::Zero(x.size());
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      const double h = k_rel * std::max(std::abs(x[k]), 1.0);
      VecX hi = x, lo = x;
      hi[k] += h;
      lo[k] -= h;
      p.g_x[k] = (g(t, hi) - g(t, lo)) / (2.0 * h);
    }
    p.g_p = RowVecX::Zero(m_);
    for (std::size_t j = 0; j < perturbed_.size(); ++j) {
      if (!perturbed_[j].active) continue;
      const PhaseEvents& plus = perturbed_events[2 * j];
      const PhaseEvents& minus = perturbed_events[2 * j + 1];
      p.g_p[static_cast<Eigen::Index>(j)] =
          (plus.events[i].g(t, x) - minus.events[i].g(t, x)) / (2.0 * perturbed_[j].p->step);
    }
    // The instants' part (g through t_phase, the ignition times, the start attitude).
    for (Eigen::Index j = 0; j < m_; ++j) {
      if (instants_.fixed(j)) continue;
      const double h = direction_step(t, x, RowVecX::Zero(m_), MatX::Zero(x.size(), m_),
                                      instants_, j);
      double gs[2];
      for (int s = 0; s < 2; ++s) {
        const DiscreteState moved = instants_.moved(ds_, j, s == 0 ? h : -h);
        system_.use_discrete(moved);
        gs[s] = g(t, x);
      }
      system_.use_discrete(ds_);
      p.g_p[j] += (gs[0] - gs[1]) / (2.0 * h);
    }
    return p;
  };
  return out;
}

RowVecX SensitivityFlight::scheduled_tangent(const PhaseConfig& phase, std::size_t index,
                                             const std::vector<PhaseEvents>& perturbed_events) {
  RowVecX d = RowVecX::Zero(m_);
  const double s0 = make_phase_events(system_, phase, ds_).scheduled.at(index).t_s;
  for (Eigen::Index j = 0; j < m_; ++j) {
    if (instants_.fixed(j)) continue;
    const double h = direction_step(s0, VecX(), RowVecX::Zero(m_), MatX(), instants_, j);
    double s[2];
    for (int k = 0; k < 2; ++k) {
      const DiscreteState moved = instants_.moved(ds_, j, k == 0 ? h : -h);
      s[k] = make_phase_events(system_, phase, moved).scheduled.at(index).t_s;
    }
    d[j] = (s[0] - s[1]) / (2.0 * h);
  }
  for (std::size_t j = 0; j < perturbed_.size(); ++j) {
    if (!perturbed_[j].active) continue;
    d[static_cast<Eigen::Index>(j)] += (perturbed_events[2 * j].scheduled.at(index).t_s -
                                        perturbed_events[2 * j + 1].scheduled.at(index).t_s) /
                                       (2.0 * perturbed_[j].p->step);
  }
  return d;
}

bool SensitivityFlight::fly_to_next_event(const PhaseConfig& phase, SensitivityRunResult& out) {
  const SimulationConfig& sim = model_.mission().simulation;
  shut_down_empty_tanks();
  const PhaseEvents ev = make_phase_events(system_, phase, ds_);
  std::vector<PhaseEvents> perturbed_events(2 * perturbed_.size());
  for (std::size_t j = 0; j < perturbed_.size(); ++j) {
    if (!perturbed_[j].active) continue;
    for (int s = 0; s < 2; ++s) {
      const FlightModel& pm = perturbed_[j].system[s]->model();
      perturbed_events[2 * j + static_cast<std::size_t>(s)] =
          make_phase_events(*perturbed_[j].system[s], pm.mission().phases.at(phase_), ds_);
    }
  }
  const double t_call = point_.t;
  double t_stop = sim.max_time_s;
  std::size_t stop_index = ev.scheduled.size();
  for (std::size_t k = 0; k < ev.scheduled.size(); ++k) {
    if (ev.scheduled[k].t_s > t_call && ev.scheduled[k].t_s < t_stop) {
      t_stop = ev.scheduled[k].t_s;
      stop_index = k;
    }
  }
  std::vector<ode::SensitivityEvent> events;
  for (std::size_t i = 0; i < ev.events.size(); ++i) {
    events.push_back(with_partials(ev, i, perturbed_events));
  }
  FlightTangentSystem tangent(system_, m_, instants_);
  for (std::size_t j = 0; j < perturbed_.size(); ++j) {
    if (!perturbed_[j].active) continue;
    tangent.add_parameter(static_cast<int>(j), *perturbed_[j].system[0],
                          *perturbed_[j].system[1], perturbed_[j].p->step);
  }
  ode::SensitivityOptions o;
  o.step_s = phase.integrator.options.step_s;
  o.t_end = t_stop;
  if (stop_index < ev.scheduled.size()) {
    o.dt_end = scheduled_tangent(phase, stop_index, perturbed_events);
  }
  o.event_time_tol_s = sim.event_time_tol_s;
  o.output_interval_s = on_sample_ ? sim.output_interval_s : 0.0;
  o.output_origin_s = 0.0;
  o.observer = on_sample_;
  o.observe_end = false;
  o.max_steps = sim.max_steps_per_phase;
  const ode::SensitivityResult r = ode::integrate_rk4_sensitivities(tangent, point_, events, o);
  out.steps += r.steps;
  out.tangent_evaluations += r.evaluations;
  point_ = r.end;

  std::vector<EventTag> happened;
  if (r.reason == ode::IntegrateResult::Reason::event) {
    happened.push_back(ev.tags[static_cast<std::size_t>(r.event_index)]);
  }
  const double reach = point_.t + sim.event_time_tol_s;
  for (const ScheduledEvent& s : ev.scheduled) {
    if (s.t_s > t_call && s.t_s <= reach) happened.push_back(s.tag);
  }
  if (happened.empty()) {
    out.reason = r.reason == ode::IntegrateResult::Reason::max_steps ? StopReason::numerical
                                                                     : StopReason::max_time;
    out.message = fmt::format("phase '{}' did not end (t = {} s)", phase.name, point_.t);
    return false;
  }
  for (const EventTag& tag : happened) {
    if (tag.motor >= 0) ds_.shut_down(static_cast<std::size_t>(tag.motor));
  }
  for (const EventTag& tag : happened) {
    if (tag.kind == EventKind::ground_impact) {
      out.reason = StopReason::ground_impact;
      out.message = fmt::format("ground impact at t = {:.6f} s in phase '{}'", point_.t,
                                phase.name);
      return false;
    }
    if (tag.ends_phase) {
      out.phase_ends.push_back({phase_, phase.name, tag.name, point_});
      return false;
    }
  }
  return true;
}

SensitivityRunResult SensitivityFlight::run() {
  SensitivityRunResult out;
  const std::size_t phases = model_.mission().phases.size();
  for (std::size_t k = 0; k < phases; ++k) {
    start_phase(k);
    const PhaseConfig& phase = model_.mission().phases[k];
    const std::size_t ends_before = out.phase_ends.size();
    while (fly_to_next_event(phase, out)) {
    }
    if (out.phase_ends.size() == ends_before) break;  // stopped inside the phase
    if (k + 1 == phases) {
      out.reason = StopReason::completed;
      out.message = fmt::format("last phase '{}' ended at t = {:.6f} s", phase.name, point_.t);
    }
  }
  system_.set_phase(nullptr, point_.t);
  for (Perturbed& q : perturbed_) {
    for (auto& s : q.system) s->set_phase(nullptr, point_.t);
  }
  out.final = point_;
  return out;
}

}  // namespace

SensitivityRunResult fly_sensitivities(
    const FlightModel& model, std::span<const ParameterModels> parameters,
    const std::function<void(const ode::TangentPoint&)>& on_sample) {
  SensitivityFlight flight(model, parameters, on_sample);
  return flight.run();
}

}  // namespace simspace::sim
