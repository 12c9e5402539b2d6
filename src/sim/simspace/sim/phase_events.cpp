#include "simspace/sim/phase_events.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "simspace/analysis/orbital_elements.hpp"
#include "simspace/core/error.hpp"

namespace simspace::sim {
namespace {

/// A witness function g(t, x) of ode::Event.
using Witness = std::function<double(double, const VecX&)>;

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

/// The witness g(t, x) = value of the scalar flight variable `id` at (t, x).
Witness variable_at(FlightSystem& system, VarId id) {
  FlightSystem* sys = &system;
  return [sys, id](double t, const VecX& x) {
    sys->evaluate(t, x);
    return sys->workspace().scalar(id);
  };
}

/// The witness g(t, x) = f(earth-relative velocity in NED at (t, x)).
template <typename F>
Witness v_ned_at(FlightSystem& system, F f) {
  FlightSystem* sys = &system;
  const VarId id = system.model().vars().v_ned;
  return [sys, id, f](double t, const VecX& x) {
    sys->evaluate(t, x);
    return f(Vec3(Eigen::Map<const Vec3>(sys->workspace().view(id).data())));
  };
}

/// The flight variable an end condition on a scalar watches.
VarId watched_variable(const FlightModel& model, const PhaseConfig& phase, const EndCondition& c) {
  using K = EndCondition::Kind;
  const FlightVariables& v = model.vars();
  const VarId id = c.kind == K::altitude           ? v.altitude
                   : c.kind == K::mach             ? v.mach
                   : c.kind == K::dynamic_pressure ? v.qbar
                                                   : model.registry().find(c.variable);
  if (model.registry().size(id) != 1) {
    throw InputError(phase_key(phase, "end.variable"),
                     "'" + c.variable + "' is not a scalar flight variable");
  }
  return id;
}

bool is_orbital(EndCondition::Kind kind) {
  using K = EndCondition::Kind;
  return kind == K::apogee_altitude || kind == K::perigee_altitude ||
         kind == K::semi_major_axis || kind == K::specific_energy || kind == K::eccentricity ||
         kind == K::inclination;
}

/// The witness of an end condition on an osculating element of (r, v), less its value.
Witness orbital_witness(const FlightModel& model, const EndCondition& c) {
  using K = EndCondition::Kind;
  const StateLayout l = model.layout();
  const double mu = model.mission().environment.mu_m3_s2;
  const double r_eq = model.mission().environment.shape.a_m;
  const double value = c.value;
  const K kind = c.kind;
  return [l, mu, r_eq, value, kind](double, const VecX& x) {
    const analysis::OrbitalElements e =
        analysis::orbital_elements(x.segment<3>(l.r), x.segment<3>(l.v), mu);
    // An open orbit has no apogee: its witness stays far above any value.
    const double apogee = std::isfinite(e.apogee_radius_m) ? e.apogee_radius_m - r_eq : 1e30;
    const double element = kind == K::apogee_altitude    ? apogee
                           : kind == K::perigee_altitude ? e.perigee_radius_m - r_eq
                           : kind == K::semi_major_axis  ? e.semi_major_axis_m
                           : kind == K::specific_energy  ? e.specific_energy_j_kg
                           : kind == K::eccentricity     ? e.eccentricity
                                                         : e.inclination_rad;
    return element - value;
  };
}

/// The witness of a state-crossing end condition (every kind but the times and burnout).
Witness crossing_witness(FlightSystem& system, const PhaseConfig& phase,
                                    const EndCondition& c) {
  using K = EndCondition::Kind;
  const StateLayout l = system.model().layout();
  const double value = c.value;
  if (is_orbital(c.kind)) return orbital_witness(system.model(), c);
  switch (c.kind) {
    case K::inertial_speed:
      return [l, value](double, const VecX& x) { return x.segment<3>(l.v).norm() - value; };
    case K::relative_speed:
      return v_ned_at(system, [value](const Vec3& ned) { return ned.norm() - value; });
    case K::flight_path_angle:
      return v_ned_at(system, [value](const Vec3& ned) {
        const double n = ned.norm();
        return (n > 0 ? std::asin(std::clamp(-ned.z() / n, -1.0, 1.0)) : 0.0) - value;
      });
    case K::heat_flux: {  // rho |v_air|^3 / 2
      auto rho = variable_at(system, system.model().vars().density);
      auto speed = variable_at(system, system.model().vars().airspeed);
      return [rho, speed, value](double t, const VecX& x) {
        const double v = speed(t, x);
        return 0.5 * rho(t, x) * v * v * v - value;
      };
    }
    case K::apogee:  // the radial speed r.v / |r| falls through zero
      return [l](double, const VecX& x) {
        return x.segment<3>(l.r).dot(x.segment<3>(l.v)) / x.segment<3>(l.r).norm();
      };
    default: {
      auto g = variable_at(system, watched_variable(system.model(), phase, c));
      return [g, value](double t, const VecX& x) { return g(t, x) - value; };
    }
  }
}

}  // namespace

std::string phase_key(const PhaseConfig& phase, const char* what) {
  return "phases." + phase.name + "." + what;
}

namespace {

/// Adds one condition (a time, a burnout or a crossing) with its tag to `out`.
void add_condition(FlightSystem& system, const PhaseConfig& phase, const DiscreteState& ds,
                   const EndCondition& c, const EventTag& tag, PhaseEvents& out) {
  using K = EndCondition::Kind;
  const FlightModel& model = system.model();
  const vehicle::Vehicle& veh = *model.mission().vehicle;
  if (c.kind == K::mission_time || c.kind == K::phase_time) {
    const double origin_s = c.kind == K::phase_time ? ds.phase_start_s() : 0.0;
    out.scheduled.push_back({origin_s + c.value, tag});
  } else if (c.kind == K::burnout) {
    const std::size_t i = veh.motor_index(c.motor);
    if (!ds.burning(veh, i)) {
      throw InputError(phase_key(phase, "end.burnout"),
                       "motor '" + c.motor + "' is not burning in this phase");
    }
    add_burnout(model, ds, i, tag, out);  // a phase end (in-phase events refuse burnouts)
  } else if (c.kind != K::guidance_cutoff) {
    const ode::Direction dir = c.kind == K::apogee ? ode::Direction::falling : c.direction;
    out.events.push_back({tag.name, crossing_witness(system, phase, c), dir});
    out.tags.push_back(tag);
  }
}

}  // namespace

void add_in_phase_events(FlightSystem& system, const PhaseConfig& phase, const DiscreteState& ds,
                         const std::vector<char>& fired, PhaseEvents& out) {
  for (std::size_t k = 0; k < phase.events.size(); ++k) {
    if (fired.at(k) != 0) continue;
    const EndCondition& c = phase.events[k].when;
    EventTag tag{EventKind::phase_event, false, c.label.empty() ? "event" : c.label, -1};
    tag.event = static_cast<int>(k);
    add_condition(system, phase, ds, c, tag, out);
  }
}

PhaseEvents make_phase_events(FlightSystem& system, const PhaseConfig& phase,
                              const DiscreteState& ds) {
  using K = EndCondition::Kind;
  const FlightModel& model = system.model();
  const vehicle::Vehicle& veh = *model.mission().vehicle;
  PhaseEvents out;
  std::vector<char> burnout_is_phase_end(veh.motor_count(), 0);
  // A guidance cut-off is scheduled by the phase runner from its guidance's solution.
  for (const EndCondition& c : phase.end) {
    const EventTag tag{EventKind::end_condition, true, c.label.empty() ? "end" : c.label, -1};
    if (c.kind == K::burnout) burnout_is_phase_end[veh.motor_index(c.motor)] = 1;
    add_condition(system, phase, ds, c, tag, out);
  }
  // Every other burning motor's burnout is located too: it is a discontinuity of the
  // right-hand side, and the integration restarts there.
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (ds.burning(veh, i) && !burnout_is_phase_end[i]) {
      add_burnout(model, ds, i, {EventKind::burnout, false, burnout_name(veh, i), -1}, out);
    }
  }
  if (model.mission().simulation.stop_at_ground_impact) {
    // Also a vehicle that starts on the ground (or a rounding below it) and sinks: thrust below
    // weight at lift-off ends the run at once instead of flying underground.
    out.events.push_back({"ground_impact", variable_at(system, model.vars().altitude),
                          ode::Direction::falling, true});
    out.tags.push_back({EventKind::ground_impact, false, "ground_impact", -1});
  }
  return out;
}

}  // namespace simspace::sim
