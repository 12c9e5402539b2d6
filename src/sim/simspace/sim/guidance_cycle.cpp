#include "simspace/sim/guidance_cycle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "simspace/analysis/orbital_elements.hpp"
#include "simspace/core/error.hpp"
#include "simspace/guidance/orbit_target.hpp"
#include "simspace/sim/burn_plan.hpp"

namespace simspace::sim {
namespace {

/// A target apogee this far below the current perigee cannot be meant [m].
constexpr double k_below_perigee_m = 1000.0;

const guidance::ExplicitGuidanceConfig& config_of(const FlightModel& model, std::size_t p) {
  const auto& cfg = model.mission().phases.at(p).explicit_guidance;
  if (!cfg) throw InputError(fmt::format("phases[{}].guidance", p), "no explicit guidance");
  return *cfg;
}

}  // namespace

GuidanceCycle::GuidanceCycle(const FlightModel& model, std::size_t p)
    : model_(model), phase_(p), config_(config_of(model, p)), through_(p) {
  if (!config_.through_phase.empty()) {
    through_ = later_phase_index(model.mission(), p, config_.through_phase,
                                 fmt::format("phases[{}].guidance.explicit.through", p));
  }
}

void GuidanceCycle::fail(double t_s, const std::string& why) const {
  const MissionConfig& m = model_.mission();
  std::string key = fmt::format("phases[{}].guidance.explicit", phase_);
  const auto it = m.input_locations.find(fmt::format("phases[{}].guidance", phase_));
  if (it != m.input_locations.end() && !it->second.file.empty()) {
    key += fmt::format(" at {}:{}", it->second.file, it->second.line);
  }
  throw NumericalError(fmt::format("explicit guidance of phase '{}' ({}) at t = {:.3f} s: {}",
                                   m.phases[phase_].name, key, t_s, why));
}

guidance::BurnModel GuidanceCycle::burn_model(const FlightSystem& system,
                                              const DiscreteState& ds, const VecX& x,
                                              double t_s) const {
  std::string why;
  const double time_in_phase_s = system.workspace().scalar(model_.vars().t_phase);
  const std::optional<guidance::BurnModel> burn =
      plan_burns({model_, phase_, through_, ds, x, time_in_phase_s}, why);
  if (!burn) fail(t_s, why);
  return *burn;
}

void GuidanceCycle::engage(const guidance::PoweredState& now, double t_s) {
  const MissionConfig& m = model_.mission();
  const guidance::GuidanceTarget& tg = config_.target;
  const double r_eq = m.environment.shape.a_m;
  const double mu = m.environment.mu_m3_s2;
  guidance::InsertionTarget target;
  if (tg.kind == guidance::GuidanceTarget::Kind::orbit) {
    const double rp = r_eq + tg.perigee_altitude_m;
    const double ra = r_eq + tg.apogee_altitude_m;
    const analysis::OrbitalElements current = analysis::orbital_elements(now.r_m, now.v_m_s, mu);
    if (ra < current.perigee_radius_m - k_below_perigee_m) {
      fail(t_s, fmt::format("the target apogee altitude {:.3f} km lies below the current "
                            "perigee altitude {:.3f} km",
                            tg.apogee_altitude_m / 1e3, (current.perigee_radius_m - r_eq) / 1e3));
    }
    osculating_rp_m_ = rp;
    osculating_ra_m_ = ra;
    if (tg.insertion_altitude_m) {
      target = guidance::insertion_on_orbit(rp, ra, r_eq + *tg.insertion_altitude_m, mu);
      target.altitude_m = *tg.insertion_altitude_m;
    } else {
      target = guidance::orbit_target(rp, ra, mu);
    }
  } else {
    target.kind = guidance::InsertionTarget::Kind::state;
    target.altitude_m = tg.altitude_m;
    target.speed_m_s = tg.speed_m_s;
    target.flight_path_rad = tg.flight_path_rad;
  }
  if (tg.raan_rad) {
    target.plane_normal = guidance::plane_normal(tg.inclination_rad, *tg.raan_rad);
  } else if (const auto n = guidance::plane_through(now.r_m, now.v_m_s, tg.inclination_rad)) {
    target.plane_normal = *n;
  } else {
    fail(t_s, fmt::format("no plane of inclination {:.4f} deg passes through the vehicle (its "
                          "latitude is higher, or it is off the equator for 0 deg)",
                          tg.inclination_rad / constants::k_deg));
  }
  guidance::VerticalReference reference;
  reference.radius_m = r_eq;
  solver_.emplace(target, reference, m.environment.gravity, config_.options);
}

guidance::ExplicitSolution GuidanceCycle::correct_for_coast(const guidance::PoweredState& now,
                                                            const guidance::BurnModel& burn,
                                                            const guidance::ExplicitSolution& s,
                                                            double t_s) {
  const EnvironmentConfig& env = model_.mission().environment;
  const guidance::ExplicitGuidanceOptions& o = config_.options;
  const int steps = solver_->free_burn_steps(burn, s.t_go_s);
  const guidance::PoweredState f = solver_->predict(now, burn, s.program, s.t_go_s, steps);
  const auto [rp_flown, ra_flown] =
      guidance::flown_apsides(f.r_m, f.v_m_s, *env.gravity, env.mu_m3_s2);
  const double r_eq = env.shape.a_m;
  // One fixed-point step per cycle: aim the osculating apsides off by the coast's drift.
  osculating_rp_m_ += r_eq + config_.target.perigee_altitude_m - rp_flown;
  osculating_ra_m_ += r_eq + config_.target.apogee_altitude_m - ra_flown;
  osculating_ra_m_ = std::max(osculating_ra_m_, osculating_rp_m_);
  guidance::InsertionTarget target =
      guidance::orbit_target(osculating_rp_m_, osculating_ra_m_, env.mu_m3_s2);
  target.plane_normal = solver_->target().plane_normal;
  solver_.emplace(target, guidance::VerticalReference{guidance::VerticalReference::Kind::radial,
                                                      r_eq},
                  env.gravity, o);
  guidance::ExplicitSolution corrected = solver_->solve(now, burn, &s);
  if (!corrected.converged) fail(t_s, corrected.message);
  return corrected;
}

void GuidanceCycle::update(FlightSystem& system, DiscreteState& ds, double t_s, const VecX& x) {
  const StateLayout& l = model_.layout();
  system.evaluate(t_s, x);
  guidance::PoweredState now;
  now.t_s = t_s;
  now.r_m = x.segment<3>(l.r);
  now.v_m_s = x.segment<3>(l.v);
  now.mass_kg = system.workspace().scalar(model_.vars().mass);
  const guidance::BurnModel burn = burn_model(system, ds, x, t_s);
  if (!solver_) engage(now, t_s);
  guidance::ExplicitSolution s = solver_->solve(now, burn, last_ ? &*last_ : nullptr);
  ++cycles_;
  if (!s.converged) fail(t_s, s.message);
  if (config_.target.flown_apsides) s = correct_for_coast(now, burn, s, t_s);
  last_ = s;
  ds.set_steering_program(s.program);
  cutoff_s_ = t_s + s.t_go_s;
  next_cycle_s_ = t_s + config_.cycle_s;
  if (s.t_go_s <= config_.freeze_s || *next_cycle_s_ >= *cutoff_s_) next_cycle_s_.reset();
}

}  // namespace simspace::sim
