#pragma once
/// Velocity losses of a flight, per phase (the losses of the paper's level 2, §3.2, as a flown
/// trajectory has them): with v the inertial velocity, u = v / |v|, m the mass, T the thrust,
/// delta the angle between the thrust and v, D_v the aerodynamic force against u and p A_e the
/// nozzles' back-pressure term of the motors burning,
///   ideal    dv/dt = (T + p A_e) / m       the vacuum thrust's speed increment
///   gravity  dv/dt = -g . u
///   drag     dv/dt = D_v / m
///   steering dv/dt = T (1 - cos delta) / m
///   pressure dv/dt = p A_e / m
/// so that d|v|/dt = ideal - gravity - drag - steering - pressure, less the other forces' part
/// along v (control and jet-damping forces, lift in a turn of the velocity). The rates are
/// integrated by the trapezoidal rule over the output rows (the grid and every event).

#include <string>
#include <vector>

#include "simspace/flow/discrete_state.hpp"
#include "simspace/flow/variables.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {

/// The losses of one phase [m/s].
struct VelocityLosses {
  std::string phase;
  double ideal_m_s = 0.0;
  double gravity_m_s = 0.0;
  double drag_m_s = 0.0;
  double steering_m_s = 0.0;
  double pressure_m_s = 0.0;
  double inertial_speed_change_m_s = 0.0;  ///< |v| at the phase's last row less at its first
};

/// The loss rates at an evaluated workspace [m/s^2], in the order of VelocityLosses.
struct LossRates {
  double ideal = 0.0, gravity = 0.0, drag = 0.0, steering = 0.0, pressure = 0.0;
};

/// The rates of the flight evaluated in `ws` with discrete state `ds` (what burns).
LossRates loss_rates(const FlightModel& model, const flow::Workspace& ws,
                     const flow::DiscreteState& ds);

/// Integrates the rates of one phase over its rows.
class LossIntegrator {
 public:
  explicit LossIntegrator(std::string phase) { losses_.phase = std::move(phase); }
  /// Adds the row at mission time t (rows in time order; equal times add nothing).
  void add(double t_s, const LossRates& rates, double speed_m_s);
  const VelocityLosses& losses() const noexcept { return losses_; }

 private:
  VelocityLosses losses_;
  bool started_ = false;
  double t_prev_s_ = 0.0;
  double speed_first_m_s_ = 0.0;
  LossRates prev_;
};

}  // namespace simspace::sim
