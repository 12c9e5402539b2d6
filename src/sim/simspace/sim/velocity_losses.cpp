#include "simspace/sim/velocity_losses.hpp"

#include "simspace/flow/access.hpp"

namespace simspace::sim {

namespace {

/// p sum(A_e) of the motors burning [N].
double back_pressure_N(const vehicle::Vehicle& veh, const flow::DiscreteState& ds,
                       double pressure_pa) {
  double area_m2 = 0.0;
  for (std::size_t i = 0; i < veh.motor_count(); ++i) {
    if (!ds.burning(veh, i)) continue;
    const vehicle::Motor& m = veh.motor(i);
    area_m2 += m.solid() != nullptr ? m.solid()->config().nozzle_exit_area_m2
                                    : m.liquid()->exit_area_m2();
  }
  return pressure_pa * area_m2;
}

}  // namespace

LossRates loss_rates(const FlightModel& model, const flow::Workspace& ws,
                     const flow::DiscreteState& ds) {
  const FlightVariables& v = model.vars();
  LossRates r;
  const Vec3 vel = flow::get3(ws, v.v_eci);
  const double speed = vel.norm();
  const double m = ws.scalar(v.mass);
  if (!(speed > 0.0) || !(m > 0.0)) return r;
  const Vec3 u = vel / speed;
  const Mat3 eci_from_body = flow::get33(ws, v.dcm_body_from_eci).transpose();
  const Vec3 thrust = eci_from_body * flow::get3(ws, v.thrust_force_body);
  const double t_n = thrust.norm();
  const double pressure = ws.scalar(v.pressure);  // 0 in vacuum (AtmosphereBlock)
  const double pa = t_n > 0.0 ? back_pressure_N(*model.mission().vehicle, ds, pressure) : 0.0;
  r.ideal = (t_n + pa) / m;
  r.pressure = pa / m;
  r.steering = t_n > 0.0 ? t_n * (1.0 - thrust.dot(u) / t_n) / m : 0.0;
  r.gravity = -flow::get3(ws, v.gravity_eci).dot(u);
  r.drag = -(eci_from_body * flow::get3(ws, v.aero_force_body)).dot(u) / m;
  return r;
}

void LossIntegrator::add(double t_s, const LossRates& rates, double speed_m_s) {
  if (!started_) {
    started_ = true;
    speed_first_m_s_ = speed_m_s;
  } else {
    const double h = 0.5 * (t_s - t_prev_s_);
    losses_.ideal_m_s += h * (prev_.ideal + rates.ideal);
    losses_.gravity_m_s += h * (prev_.gravity + rates.gravity);
    losses_.drag_m_s += h * (prev_.drag + rates.drag);
    losses_.steering_m_s += h * (prev_.steering + rates.steering);
    losses_.pressure_m_s += h * (prev_.pressure + rates.pressure);
  }
  losses_.inertial_speed_change_m_s = speed_m_s - speed_first_m_s_;
  t_prev_s_ = t_s;
  prev_ = rates;
}

}  // namespace simspace::sim
