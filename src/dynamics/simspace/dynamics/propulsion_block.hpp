#pragma once
/// Propulsion (paper §2.3, eq. 16-21 and 26): the thrust of every burning motor with its
/// nozzle-pressure correction and misalignment (vehicle::Motor), summed into a force, a moment
/// about the centre of mass, a mass flow per tank and the flow-weighted exit point.

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::dynamics {

/// Block "propulsion": reads propellant, pressure, cg_body and the discrete state (ignition
/// times, cut-offs, attached stages: a motor burns while its stage and the stage of its tank are
/// attached); writes thrust_force_body = sum F_i, thrust_moment_body =
/// sum (r_i - cg) x F_i (eq. 26, M_T), thrust = sum |F_i|, mass_flow, propellant_rate (per
/// tank) and jet_exit_body (the flow-weighted thrust point; the cg when nothing flows).
class PropulsionBlock final : public flow::Block {
 public:
  /// `vehicle` must outlive the block.
  PropulsionBlock(const FlightVariables& v, const vehicle::Vehicle& vehicle);

  /// Time since ignition [s] of `motor`, ignited at t_ign_s, at t_s. A solid motor's burnout
  /// is scheduled by the run at SolidMotor::burnout_time_s; at that instant t_s - t_ign_s may
  /// round one unit above the burn time, which would read as burned out. Up to the scheduled
  /// instant the time is therefore capped at the burn time.
  static double time_since_ignition_s(const vehicle::Motor& motor, double t_s, double t_ign_s);

 private:
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  const vehicle::Vehicle& vehicle_;
};

}  // namespace simspace::dynamics
