#pragma once
/// The discrete state of a flight: what changes only at events and phase transitions.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "simspace/flow/steering_program.hpp"
#include "simspace/math/types.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::flow {

/// Attached parts, motor ignitions and cut-offs, the current phase, its start time and the
/// attitude at its start (for attitude hold). Every change goes through a mutator, which
/// increments version(): a computation that cached values derived from the discrete state
/// (FlightSystem's memo) compares versions instead of trusting its caller to say so.
class DiscreteState {
 public:
  /// Every part of `vehicle` attached, no motor ignited, phase 0 starting at t = 0.
  explicit DiscreteState(const vehicle::Vehicle& vehicle);

  const vehicle::AttachedSet& attached() const noexcept { return attached_; }
  /// Ignition time of motor `i` [s]; NaN while not ignited.
  double ignition_time_s(std::size_t i) const { return ignition_time_s_.at(i); }
  /// Whether motor `i` has been shut down (cut off or burnt out) since its last ignition.
  bool cut_off(std::size_t i) const { return cut_off_.at(i) != 0; }
  /// Whether motor `i` of `vehicle` (the vehicle this state was built for) burns: ignited, not
  /// shut down, and both its stage and the stage of its tank (the tank of stage k is tank k;
  /// a cross-fed engine draws on another stage's) attached. Inline: the propulsion block asks
  /// it of every motor at every evaluation.
  bool burning(const vehicle::Vehicle& vehicle, std::size_t i) const {
    return !std::isnan(ignition_time_s(i)) && !cut_off(i) &&
           attached_.stage(vehicle.motor_stage(i)) && attached_.stage(vehicle.motor_tank(i));
  }
  std::size_t phase() const noexcept { return phase_; }
  double phase_start_s() const noexcept { return phase_start_s_; }
  const Mat3& dcm_body_from_eci_at_phase_start() const noexcept { return dcm_at_phase_start_; }
  /// The explicit guidance's thrust-direction program (invalid until its first cycle).
  const SteeringProgram& steering_program() const noexcept { return steering_program_; }
  /// Incremented by every mutator.
  std::uint64_t version() const noexcept { return version_; }

  void jettison_stage(std::size_t stage);
  void jettison_item(std::size_t item);
  /// Ignites motor `i` at `t_s` (a relight clears its cut-off).
  void ignite(std::size_t i, double t_s);
  /// Shuts motor `i` down (a commanded cut-off or a burnout).
  void shut_down(std::size_t i);
  /// Starts phase `phase` at `t_s` with the body attitude `dcm_body_from_eci` [ECI -> body].
  void begin_phase(std::size_t phase, double t_s, const Mat3& dcm_body_from_eci);
  /// A copy whose instants are moved: the phase start by `phase_start_shift_s`, each ignition
  /// time i (of an ignited motor) by ignition_shifts_s[i] (empty: none), the attitude at the
  /// phase start by `attitude_shift` (added, not renormalised: a difference of the tangents).
  /// What the difference tangents of flow/tangent.hpp move when the instants move with p.
  DiscreteState moved(double phase_start_shift_s, const std::vector<double>& ignition_shifts_s,
                      const Mat3& attitude_shift) const;
  /// Sets the thrust-direction program (an explicit guidance cycle).
  void set_steering_program(const SteeringProgram& program);

 private:
  vehicle::AttachedSet attached_;
  std::vector<double> ignition_time_s_;
  std::vector<char> cut_off_;
  std::size_t phase_ = 0;
  double phase_start_s_ = 0.0;
  Mat3 dcm_at_phase_start_ = Mat3::Identity();
  SteeringProgram steering_program_;
  std::uint64_t version_ = 0;
};

}  // namespace simspace::flow
