#include "simspace/dynamics/propulsion_block.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "simspace/flow/access.hpp"
#include "simspace/flow/discrete_state.hpp"

namespace simspace::dynamics {

PropulsionBlock::PropulsionBlock(const FlightVariables& v, const vehicle::Vehicle& vehicle)
    : Block("propulsion"), v_(v), vehicle_(vehicle) {
  for (VarId id : {v.propellant, v.pressure, v.cg_body}) declare_read(id);
  for (VarId id : {v.thrust_force_body, v.thrust_moment_body, v.thrust, v.mass_flow,
                   v.jet_exit_body, v.propellant_rate}) {
    declare_write(id);
  }
}

double PropulsionBlock::time_since_ignition_s(const vehicle::Motor& motor, double t_s,
                                              double t_ign_s) {
  const double elapsed_s = t_s - t_ign_s;
  const vehicle::SolidMotor* solid = motor.solid();
  if (!solid || t_s > solid->burnout_time_s(t_ign_s)) return elapsed_s;
  return std::min(elapsed_s, solid->burn_time_s());
}

void PropulsionBlock::do_evaluate(double t_s, flow::Workspace& ws) const {
  const flow::DiscreteState& ds = ws.discrete();
  const auto prop = ws.view(v_.propellant);
  auto rate = ws.view(v_.propellant_rate);
  std::fill(rate.begin(), rate.end(), 0.0);
  const Vec3 cg = flow::get3(ws, v_.cg_body);
  const double p_amb = ws.scalar(v_.pressure);
  Vec3 force = Vec3::Zero();
  Vec3 moment = Vec3::Zero();
  Vec3 flow_weighted_exit = Vec3::Zero();
  double thrust = 0.0;
  double flow = 0.0;
  for (std::size_t i = 0; i < vehicle_.motor_count(); ++i) {
    if (!ds.burning(vehicle_, i)) continue;
    const double t_ign = ds.ignition_time_s(i);
    const std::size_t tank = vehicle_.motor_tank(i);
    // Depletion is an event of the run (located, then the motor is cut off), so within a step
    // the motor burns on as if a trace of propellant were left: no step sees the thrust vanish
    // part-way.
    const double left = std::max(prop[tank], std::numeric_limits<double>::min());
    const vehicle::Motor& motor = vehicle_.motor(i);
    const vehicle::MotorOutput out = motor.evaluate(time_since_ignition_s(motor, t_s, t_ign),
                                                    std::isfinite(p_amb) ? p_amb : 0.0, left);
    if (out.burned_out) continue;
    const Vec3 f = out.thrust_N * out.direction_body;
    force += f;
    moment += (out.thrust_point_body_m - cg).cross(f);
    thrust += out.thrust_N;
    flow += out.mass_flow_kg_s;
    flow_weighted_exit += out.mass_flow_kg_s * out.thrust_point_body_m;
    rate[tank] += out.mass_flow_kg_s;
  }
  flow::put3(ws, v_.thrust_force_body) = force;
  flow::put3(ws, v_.thrust_moment_body) = moment;
  ws.scalar(v_.thrust) = thrust;
  ws.scalar(v_.mass_flow) = flow;
  flow::put3(ws, v_.jet_exit_body) = flow > 0 ? Vec3(flow_weighted_exit / flow) : cg;
}

}  // namespace simspace::dynamics
