#include "simspace/flow/discrete_state.hpp"

#include <cmath>
#include <limits>

namespace simspace::flow {

DiscreteState::DiscreteState(const vehicle::Vehicle& vehicle)
    : attached_(vehicle.all_attached()),
      ignition_time_s_(vehicle.motor_count(), std::numeric_limits<double>::quiet_NaN()),
      cut_off_(vehicle.motor_count(), 0) {}

void DiscreteState::jettison_stage(std::size_t stage) {
  attached_.set_stage(stage, false);
  ++version_;
}

void DiscreteState::jettison_item(std::size_t item) {
  attached_.set_item(item, false);
  ++version_;
}

void DiscreteState::ignite(std::size_t i, double t_s) {
  ignition_time_s_.at(i) = t_s;
  cut_off_.at(i) = 0;
  ++version_;
}

void DiscreteState::shut_down(std::size_t i) {
  cut_off_.at(i) = 1;
  ++version_;
}

void DiscreteState::begin_phase(std::size_t phase, double t_s, const Mat3& dcm_body_from_eci) {
  phase_ = phase;
  phase_start_s_ = t_s;
  dcm_at_phase_start_ = dcm_body_from_eci;
  steering_program_ = SteeringProgram{};
  ++version_;
}

DiscreteState DiscreteState::moved(double phase_start_shift_s,
                                   const std::vector<double>& ignition_shifts_s,
                                   const Mat3& attitude_shift) const {
  DiscreteState out = *this;
  out.phase_start_s_ += phase_start_shift_s;
  for (std::size_t i = 0; i < ignition_shifts_s.size() && i < out.ignition_time_s_.size(); ++i) {
    out.ignition_time_s_[i] += ignition_shifts_s[i];  // NaN (not ignited) stays NaN
  }
  out.dcm_at_phase_start_ += attitude_shift;
  ++out.version_;
  return out;
}

void DiscreteState::set_steering_program(const SteeringProgram& program) {
  steering_program_ = program;
  ++version_;
}

}  // namespace simspace::flow
