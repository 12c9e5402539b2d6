#pragma once
/// Incidence of the air-relative velocity (paper §2.1, eq. 11-12).

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "incidence" (eq. 11-12): reads dcm_body_from_eci, dcm_ned_from_eci, v_air_ned; writes
/// v_air_body and the incidence angles alpha, beta, alpha_p, alpha_y, alpha_total.
class IncidenceBlock final : public flow::Block {
 public:
  explicit IncidenceBlock(const FlightVariables& v);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  bool has_exact_tangent() const noexcept override { return true; }
  void do_evaluate_tangent(double t_s, const RowVecX& dt, const flow::Workspace& ws,
                           flow::TangentWorkspace& tangent) const override;
  FlightVariables v_;
};

}  // namespace simspace::dynamics
