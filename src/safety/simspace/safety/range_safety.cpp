#include "simspace/safety/range_safety.hpp"

#include <algorithm>

#include "simspace/core/error.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/safety/drag_models.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::safety {
namespace {

/// Column indices a row state needs, looked up once.
struct RowColumns {
  std::size_t t = sim::column_index("t");
  std::size_t eci_x = sim::column_index("eci_x");
  std::size_t lat = sim::column_index("latitude");
  std::size_t lon = sim::column_index("longitude");
  std::size_t v_north = sim::column_index("v_north");
  std::size_t mass = sim::column_index("mass");
};

/// The aerodynamic model of phase `phase` or of the latest earlier phase with one.
const vehicle::AeroModel* aero_model_up_to(const sim::MissionConfig& m, std::size_t phase) {
  for (std::size_t p = std::min(phase + 1, m.phases.size()); p-- > 0;) {
    if (m.phases[p].aero) return m.phases[p].aero.get();
  }
  return nullptr;
}

/// A part's mass at separation from the checkpoint state x [kg].
double part_mass_kg(const sim::MissionConfig& m, const vehicle::Vehicle::Part& part, const VecX& x,
                    int propellant_offset) {
  const vehicle::Vehicle& veh = *m.vehicle;
  if (part.kind == vehicle::Vehicle::Part::Kind::item) return veh.item(part.index).mass.mass_kg;
  const double left = x[propellant_offset + static_cast<int>(part.index)];
  return veh.stage(part.index).dry.mass_kg + std::max(0.0, left);
}

/// The reference area a part flies with: its own, or the default (debris.hpp).
double part_area_m2(const sim::MissionConfig& m, const DebrisConfig& debris, std::size_t phase) {
  if (debris.reference_area_m2) return *debris.reference_area_m2;
  const vehicle::AeroModel* aero = aero_model_up_to(m, phase == 0 ? 0 : phase - 1);
  const double s = aero != nullptr ? reference_area_m2(*aero) : 0.0;
  return s > 0 ? s : k_fallback_reference_area_m2;
}

}  // namespace

BallisticEnvironment ballistic_environment(const sim::EnvironmentConfig& env) {
  BallisticEnvironment b;
  b.gravity = env.gravity.get();
  b.atmosphere = env.atmosphere.get();
  b.wind = env.wind.get();
  b.shape = env.shape;
  b.rotation_rate_rad_s = env.rotation_rate_rad_s;
  b.rotation_angle_at_epoch_rad = env.rotation_angle_at_epoch_rad;
  b.mu_m3_s2 = env.mu_m3_s2;
  return b;
}

BallisticState row_state(const sim::MissionConfig& mission, const std::vector<double>& row) {
  static const RowColumns k;
  const auto& env = mission.environment;
  const double t = row[k.t];
  const Vec3 r_eci(row[k.eci_x], row[k.eci_x + 1], row[k.eci_x + 2]);
  const Vec3 v_ned(row[k.v_north], row[k.v_north + 1], row[k.v_north + 2]);
  const Vec3 v_ecef = math::dcm_ned_from_ecef(row[k.lat], row[k.lon]).transpose() * v_ned;
  const double era =
      math::earth_rotation_angle_rad(t, env.rotation_rate_rad_s, env.rotation_angle_at_epoch_rad);
  const Vec3 v_eci = math::dcm_ecef_from_eci(era).transpose() * v_ecef +
                     Vec3(0, 0, env.rotation_rate_rad_s).cross(r_eci);
  return {t, r_eci, v_eci};
}

std::vector<IipSample> vacuum_iip_trace(const ImpactPredictor& predictor,
                                        const sim::MissionConfig& mission,
                                        const sim::Trajectory& trajectory) {
  std::vector<IipSample> out;
  out.reserve(trajectory.rows.size());
  double step_hint_s = 0.0;
  for (const auto& row : trajectory.rows) {
    const BallisticState s = row_state(mission, row);
    out.push_back({s.t_s, predictor.vacuum(s, &step_hint_s)});
  }
  return out;
}

std::vector<IipSample> drag_iip_trace(const ImpactPredictor& predictor,
                                      const sim::MissionConfig& mission,
                                      const sim::Trajectory& trajectory) {
  static const RowColumns k;
  std::vector<IipSample> out;
  out.reserve(trajectory.rows.size());
  double step_hint_s = 0.0;
  for (std::size_t i = 0; i < trajectory.rows.size(); ++i) {
    const auto& row = trajectory.rows[i];
    const BallisticState s = row_state(mission, row);
    const vehicle::AeroModel* aero = aero_model_up_to(mission, trajectory.phase_of_row[i]);
    if (aero == nullptr) {
      out.push_back({s.t_s, predictor.vacuum(s, &step_hint_s)});
      continue;
    }
    const AxialDrag drag(*aero);
    out.push_back({s.t_s, predictor.with_drag(s, row[k.mass], drag, &step_hint_s)});
  }
  return out;
}

/// A part separated at (t, x) in phase `p`, flown to its impact.
PartImpact fly_part(const ImpactPredictor& predictor, const sim::MissionConfig& mission,
                    const RangeSafetyConfig& config, const std::string& name, std::size_t p,
                    double t_s, const VecX& x) {
  const int propellant_offset = 6 + (mission.simulation.dof == sim::Dof::six ? 7 : 0);
  PartImpact part;
  part.part = name;
  part.phase = mission.phases.at(p).name;
  part.debris = config.debris_of(name);
  part.reference_area_m2 = part_area_m2(mission, part.debris, p);
  part.mass_kg = part_mass_kg(mission, mission.vehicle->part(name), x, propellant_offset);
  part.separation_time_s = t_s;
  part.separation = {t_s, x.segment<3>(0), x.segment<3>(3)};
  const DebrisDrag drag(part.debris, part.reference_area_m2);
  part.impact = predictor.fly(part.separation, part.mass_kg, &drag, &part.track);
  if (config.footprint) part.footprint = part_footprint(predictor, part);
  return part;
}

std::vector<PartImpact> fly_jettisoned_parts(const ImpactPredictor& predictor,
                                             const sim::MissionConfig& mission,
                                             const sim::RunResult& result,
                                             const RangeSafetyConfig& config) {
  std::vector<PartImpact> out;
  for (const sim::PhaseCheckpoint& cp : result.checkpoints) {
    for (const std::string& name : mission.phases.at(cp.phase).jettison) {
      out.push_back(fly_part(predictor, mission, config, name, cp.phase, cp.t_s, cp.x));
    }
  }
  // Parts dropped by in-phase events (a fairing on a heat-flux limit), from the event's state.
  for (const sim::EventRecord& e : result.events) {
    if (e.kind != sim::EventKind::phase_event || e.state.size() == 0) continue;
    const auto it = std::find_if(mission.phases.begin(), mission.phases.end(),
                                 [&](const sim::PhaseConfig& ph) { return ph.name == e.phase; });
    if (it == mission.phases.end()) continue;
    const auto p = static_cast<std::size_t>(it - mission.phases.begin());
    for (const std::string& name : it->events.at(static_cast<std::size_t>(e.event)).jettison) {
      out.push_back(fly_part(predictor, mission, config, name, p, e.t_s, e.state));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PartImpact& a, const PartImpact& b) {
    return a.separation_time_s < b.separation_time_s;
  });
  return out;
}

RangeSafetyResult analyse_run(const sim::MissionConfig& mission, const sim::RunResult& result,
                              const RangeSafetyConfig& config) {
  RangeSafetyResult out;
  if (!config.enabled) return out;
  const ImpactPredictor predictor(ballistic_environment(mission.environment), mission.launch.site);
  if (config.iip_vacuum) out.iip_vacuum = vacuum_iip_trace(predictor, mission, result.trajectory);
  if (config.iip_drag) out.iip_drag = drag_iip_trace(predictor, mission, result.trajectory);
  if (config.impacts) {
    if (result.checkpoints.empty() && !mission.phases.empty()) {
      throw InputError("range_safety.impacts",
                       "the run kept no phase checkpoints (RunOptions::keep_checkpoints)");
    }
    out.impacts = fly_jettisoned_parts(predictor, mission, result, config);
  }
  out.zones = check_run_zones(config, out);
  out.zones_checked = config.zones;
  if (config.population) out.casualties = run_casualties(config, out);
  return out;
}

namespace {

/// The IIP trace the zones and the failure term read: vacuum, else with drag.
std::vector<TraceSample> trace_of(const RangeSafetyResult& r) {
  const std::vector<IipSample>& iip = r.iip_vacuum.empty() ? r.iip_drag : r.iip_vacuum;
  std::vector<TraceSample> out;
  out.reserve(iip.size());
  for (const IipSample& s : iip) {
    out.push_back({s.t_s, s.impact.exists, {s.impact.latitude_rad, s.impact.longitude_rad}});
  }
  return out;
}

std::vector<ImpactSite> sites_of(const RangeSafetyResult& r) {
  std::vector<ImpactSite> out;
  for (const PartImpact& p : r.impacts) {
    if (!p.impact.exists) continue;
    out.push_back({p.part, p.impact.impact_time_s, {p.impact.latitude_rad, p.impact.longitude_rad}});
  }
  return out;
}

/// A part's impact as the casualty estimate needs it: its casualty area and the normal
/// dispersion whose footprint_sigmas standard deviations make the footprint's half-widths.
DebrisImpact debris_impact(const PartImpact& p, double footprint_sigmas) {
  DebrisImpact d;
  d.part = p.part;
  d.point = {p.impact.latitude_rad, p.impact.longitude_rad};
  d.casualty_area_m2 = p.debris.casualty_area_m2.value_or(casualty_area_m2(p.reference_area_m2));
  if (p.footprint.computed) {
    d.dispersion = {p.footprint.along_range_half_width_m / footprint_sigmas,
                    p.footprint.cross_range_half_width_m / footprint_sigmas,
                    p.footprint.along_bearing_rad};
  }
  return d;
}

}  // namespace

ZoneReport check_run_zones(const RangeSafetyConfig& config, const RangeSafetyResult& result) {
  if (config.zones.empty()) return {};
  return check_zones(config.zones, trace_of(result), sites_of(result));
}

CasualtyReport run_casualties(const RangeSafetyConfig& config, const RangeSafetyResult& result) {
  if (!config.population) {
    throw InputError("range_safety.population", "casualty expectation needs a population grid");
  }
  std::vector<DebrisImpact> impacts;
  for (const PartImpact& p : result.impacts) {
    if (p.impact.exists) impacts.push_back(debris_impact(p, config.footprint_sigmas));
  }
  return expected_casualties(*config.population, impacts, trace_of(result), config.failure);
}

}  // namespace simspace::safety
