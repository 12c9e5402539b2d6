#pragma once
/// Jet damping (paper eq. 26, F_J and M_J): the exhaust's Coriolis force and the angular
/// momentum it carries away (dynamics::jet_damping_force, jet_damping_moment).

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "jet_damping": reads mass_flow, jet_exit_body, cg_body, omega_body; writes
/// jet_force_body and jet_moment_body, with the exit at jet_exit_body - cg_body. A phase with
/// jet damping off (`enabled` false) writes zeros.
class JetDampingBlock final : public flow::Block {
 public:
  JetDampingBlock(const FlightVariables& v, bool enabled);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  bool enabled_;
};

}  // namespace simspace::dynamics
