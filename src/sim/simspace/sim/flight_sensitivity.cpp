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
#include "simspace/sim/trajectory.hpp"

namespace simspace::sim {
namespace {

/// Relative move of the central differences taken here (event partials, start attitudes,
/// scheduled instants): values smooth to rounding, so truncation ~1e-12 and rounding ~1e-10.
constexpr double k_rel = 1e-6;

VecX mat_to_flat(const Mat3& m) { return Eigen::Map<const VecX>(m.data(), 9); }
Mat3 flat_to_mat(const VecX& v) { return Eigen::Map<const Mat3>(v.data()); }

/// One parameter's two missions, each with its own system and the current phase's blocks.
struct Perturbed {
  const ParameterModels* p = nullptr;
  std::unique_ptr<FlightSystem> system[2];  // +step, -step
  std::unique_ptr<PhaseComputation> computation[2];
  bool active = false;  // in the current phase
};

/// InputError unless phase k is one whose derivatives a sensitivity run carries.
void check_phase_support(const PhaseConfig& phase, std::size_t k) {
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

class SensitivityFlight {
 public:
  SensitivityFlight(const FlightModel& model, std::span<const ParameterModels> parameters,
                    const SensitivityRunOptions& options);
  SensitivityRunResult run();

 private:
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
  ColumnTangents column_tangents(const ode::TangentPoint& point,
                                 const std::vector<std::size_t>& columns);
  /// column_tangents of the sample columns (SensitivityRunOptions::sample_columns).
  ColumnTangents sample_tangents(const ode::TangentPoint& point) {
    return column_tangents(point, options_.sample_columns.empty() ? options_.columns
                                                                  : options_.sample_columns);
  }
  /// d f / dp at point p (rows x m) of f(t, x, ds), a function of the current phase: its
  /// Jacobian in each state component and in t by central differences (each moved by k_rel
  /// of its own magnitude, so that a position of 6.4e6 m and a rate are both differenced
  /// well) applied to the tangents, plus a directional difference in the instants per
  /// direction. Leaves the system on the nominal discrete state.
  template <typename F>
  MatX chain_rule(const F& f, const ode::TangentPoint& p, Eigen::Index rows);
  /// d f / d(instants) applied to their tangents (rows x m) for f(ds), a function of the
  /// discrete state: a central difference along each direction whose instants move (at the
  /// reference time t for the step). Leaves the system on the nominal discrete state.
  template <typename F>
  MatX instant_part(const F& f, double t, Eigen::Index rows);

  const FlightModel& model_;
  std::span<const ParameterModels> parameters_;
  const SensitivityRunOptions& options_;
  std::vector<ColumnTangents>* samples_ = nullptr;  // the result's, while a phase flies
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
                                     const SensitivityRunOptions& options)
    : model_(model),
      parameters_(parameters),
      options_(options),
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

template <typename F>
MatX SensitivityFlight::chain_rule(const F& f, const ode::TangentPoint& p, Eigen::Index rows) {
  MatX d = MatX::Zero(rows, m_);
  auto slope = [](const VecX& hi, const VecX& lo, double h) {
    VecX s = (hi - lo) / (2.0 * h);
    for (Eigen::Index r = 0; r < s.size(); ++r) {
      if (!std::isfinite(s[r])) s[r] = 0.0;  // undefined there (NaN): no derivative
    }
    return s;
  };
  for (Eigen::Index i = 0; i < p.x.size(); ++i) {
    if (p.dx.row(i).isZero(0.0)) continue;
    const double h = k_rel * std::max(std::abs(p.x[i]), 1.0);
    VecX hi = p.x, lo = p.x;
    hi[i] += h;
    lo[i] -= h;
    d += slope(f(p.t, hi, ds_), f(p.t, lo, ds_), h) * p.dx.row(i);
  }
  if (!p.dt.isZero(0.0)) {
    const double h = k_rel * std::max(std::abs(p.t), 1.0);
    d += slope(f(p.t + h, p.x, ds_), f(p.t - h, p.x, ds_), h) * p.dt;
  }
  return d + instant_part([&](const DiscreteState& ds) { return f(p.t, p.x, ds); }, p.t, rows);
}

template <typename F>
MatX SensitivityFlight::instant_part(const F& f, double t, Eigen::Index rows) {
  MatX d = MatX::Zero(rows, m_);
  for (Eigen::Index j = 0; j < m_; ++j) {
    if (instants_.fixed(j)) continue;
    const double h = instants_.step(t, 0.0, j, k_rel);
    const VecX s = (f(instants_.moved(ds_, j, h)) - f(instants_.moved(ds_, j, -h))) / (2.0 * h);
    for (Eigen::Index r = 0; r < rows; ++r) {
      if (std::isfinite(s[r])) d(r, j) = s[r];  // undefined there (NaN): no derivative
    }
  }
  system_.use_discrete(ds_);
  return d;
}

Mat3 SensitivityFlight::start_attitude(std::size_t k, MatX& attitude_tangent) {
  const MotionModel& motion = model_.motion();
  const bool after_a_phase = started_;
  const Eigen::Index n = point_.x.size();
  // The attitude and the state the start leaves (6-DOF renormalises the quaternion), as a
  // function of the old phase's end: for 3-DOF the last command, so the old phase is
  // evaluated there.
  auto start = [&](double t, const VecX& x, const DiscreteState& ds) {
    VecX xx = x;
    if (after_a_phase) {
      system_.use_discrete(ds);
      system_.evaluate(t, xx);
    }
    const Mat3 a = motion.phase_start_attitude(model_, k, xx, system_.workspace());
    VecX out(9 + n);
    out << mat_to_flat(a), xx;
    return out;
  };
  const VecX nominal = start(point_.t, point_.x, ds_);
  const MatX d = chain_rule(start, point_, 9 + n);
  attitude_tangent = d.topRows(9);
  for (Eigen::Index i = 0; i < n; ++i) {
    // A component the start changes (the renormalised quaternion) takes the chain rule's row.
    if (nominal[9 + i] != point_.x[i]) point_.dx.row(i) = d.row(9 + i);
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
  // The nominal evaluation last: for 3-DOF the attitude above is read from the workspace.
  if (after_a_phase) system_.evaluate(point_.t, point_.x);
  point_.x = nominal.tail(n);
  return flat_to_mat(nominal.head(9));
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
  check_phase_support(phase, k);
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
    p.g_p += instant_part(
                 [&](const DiscreteState& ds) {
                   system_.use_discrete(ds);
                   return VecX::Constant(1, g(t, x));
                 },
                 t, 1)
                 .row(0);
    return p;
  };
  return out;
}

RowVecX SensitivityFlight::scheduled_tangent(const PhaseConfig& phase, std::size_t index,
                                             const std::vector<PhaseEvents>& perturbed_events) {
  const double s0 = make_phase_events(system_, phase, ds_).scheduled.at(index).t_s;
  RowVecX d = instant_part(
                  [&](const DiscreteState& ds) {
                    return VecX::Constant(1, make_phase_events(system_, phase, ds)
                                                 .scheduled.at(index).t_s);
                  },
                  s0, 1)
                  .row(0);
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
  const bool sampled = options_.grid_samples && !options_.columns.empty();
  o.output_interval_s = sampled ? sim.output_interval_s : 0.0;
  o.output_origin_s = 0.0;
  if (sampled) {
    o.observer = [this](const ode::TangentPoint& p) { samples_->push_back(sample_tangents(p)); };
  }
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
  // The row the run records at the event, among the path samples (after its shut-downs).
  if (options_.grid_samples && !options_.columns.empty()) {
    samples_->push_back(sample_tangents(point_));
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
      if (!options_.columns.empty()) {
        out.phase_end_columns.push_back(column_tangents(point_, options_.columns));
      }
      return false;
    }
  }
  return true;
}

ColumnTangents SensitivityFlight::column_tangents(const ode::TangentPoint& point,
                                                  const std::vector<std::size_t>& columns) {
  const Eigen::Index rows = static_cast<Eigen::Index>(columns.size());
  auto pick = [&](const std::vector<double>& row) {
    VecX out(rows);
    for (Eigen::Index k = 0; k < rows; ++k) out[k] = row.at(columns[static_cast<std::size_t>(k)]);
    return out;
  };
  auto sample = [&](double t, const VecX& x, const DiscreteState& ds) {
    system_.use_discrete(ds);
    return pick(sample_columns(system_, ds, t, x, columns));
  };
  ColumnTangents ct;
  ct.t_s = point.t;
  ct.dt = point.dt;
  ct.phase = phase_;
  ct.d = chain_rule(sample, point, rows);
  for (std::size_t j = 0; j < perturbed_.size(); ++j) {
    Perturbed& q = perturbed_[j];
    if (!q.active) continue;
    const VecX diff = (pick(sample_columns(*q.system[0], ds_, point.t, point.x, columns)) -
                       pick(sample_columns(*q.system[1], ds_, point.t, point.x, columns))) /
                      (2.0 * q.p->step);
    for (Eigen::Index k = 0; k < rows; ++k) {
      if (std::isfinite(diff[k])) ct.d(k, static_cast<Eigen::Index>(j)) += diff[k];
    }
  }
  const VecX values = pick(sample_columns(system_, ds_, point.t, point.x, columns));
  ct.values.assign(values.data(), values.data() + values.size());
  return ct;
}

SensitivityRunResult SensitivityFlight::run() {
  SensitivityRunResult out;
  samples_ = &out.samples;
  const std::size_t phases = model_.mission().phases.size();
  for (std::size_t k = 0; k < phases; ++k) {
    start_phase(k);
    if (k == 0 && options_.grid_samples && !options_.columns.empty()) {
      out.samples.push_back(sample_tangents(point_));  // the run's first row
    }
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
  if (!options_.columns.empty()) out.final_columns = column_tangents(point_, options_.columns);
  system_.set_phase(nullptr, point_.t);
  for (Perturbed& q : perturbed_) {
    for (auto& s : q.system) s->set_phase(nullptr, point_.t);
  }
  out.final = point_;
  return out;
}

}  // namespace

void check_sensitivity_support(const FlightModel& model) {
  const std::vector<PhaseConfig>& phases = model.mission().phases;
  for (std::size_t k = 0; k < phases.size(); ++k) check_phase_support(phases[k], k);
}

SensitivityRunResult fly_sensitivities(const FlightModel& model,
                                       std::span<const ParameterModels> parameters,
                                       const SensitivityRunOptions& options) {
  SensitivityFlight flight(model, parameters, options);
  return flight.run();
}

}  // namespace simspace::sim
