#pragma once
/// Small missions for the flight tests: a single-stage vehicle in empty space, whose motion has
/// closed forms.

#include <memory>
#include <utility>

#include "simspace/env/gravity.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::sim::testing {

/// A single-stage vehicle with a liquid motor (or none: thrust_n = 0) at body x = -5 m, a
/// diagonal dry inertia and a propellant body at the cg with `prop_inertia_diag_kg_m2` at full
/// load (scaled with the propellant left, vehicle::StageConfig).
inline std::shared_ptr<const vehicle::Vehicle> make_vehicle(
    double dry_kg, double prop_kg, double thrust_n, double isp_s, const Vec3& inertia_diag_kg_m2,
    const Vec3& prop_inertia_diag_kg_m2 = Vec3::Zero()) {
  vehicle::StageConfig st;
  st.name = "stage";
  st.dry.mass_kg = dry_kg;
  st.dry.inertia_cg_body_kg_m2 = inertia_diag_kg_m2.asDiagonal();
  st.propellant.mass_kg = prop_kg;
  st.propellant.inertia_cg_body_kg_m2 = prop_inertia_diag_kg_m2.asDiagonal();
  if (thrust_n > 0) {
    vehicle::LiquidMotorConfig m;
    m.name = "engine";
    m.vacuum_thrust_N = thrust_n;
    m.vacuum_isp_s = isp_s;
    m.thrust_point_body_m = Vec3(-5.0, 0.0, 0.0);
    st.motors.emplace_back(m);
  }
  vehicle::VehicleConfig vc;
  vc.stages.push_back(st);
  return std::make_shared<vehicle::Vehicle>(vc);
}

/// A mission in empty space (no gravity, no air, no earth rotation) 2,000 km up.
inline std::shared_ptr<MissionConfig> free_space_mission(
    std::shared_ptr<const vehicle::Vehicle> veh, Dof dof) {
  auto m = std::make_shared<MissionConfig>();
  m->name = "free space";
  m->environment.gravity = std::make_shared<env::ConstantGravity>(Vec3::Zero());
  m->environment.rotation_rate_rad_s = 0.0;
  m->vehicle = std::move(veh);
  m->initial.position = {0.0, 0.0, 2.0e6};
  m->simulation.dof = dof;
  m->simulation.output_interval_s = 1.0;
  m->simulation.stop_at_ground_impact = false;
  return m;
}

/// A phase integrated with `method` at `step_s` (tolerances 1e-10) ending on `end`.
inline PhaseConfig phase(const char* name, const char* method, double step_s, EndCondition end) {
  PhaseConfig p;
  p.name = name;
  p.integrator.method = method;
  p.integrator.options.step_s = step_s;
  p.integrator.options.abs_tol = 1e-10;
  p.integrator.options.rel_tol = 1e-10;
  p.end.push_back(std::move(end));
  return p;
}

/// End condition: `t_s` after the start of the phase.
inline EndCondition at_phase_time(double t_s) {
  EndCondition e;
  e.kind = EndCondition::Kind::phase_time;
  e.value = t_s;
  e.label = "end.time_in_phase";
  return e;
}

}  // namespace simspace::sim::testing
