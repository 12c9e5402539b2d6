#pragma once
/// The equations of motion as blocks (paper §2.5; the forms of rigid_body.hpp): the
/// translational equation sums a list of forces, the rotational one a list of moments. A 3-DOF
/// flight flies the first alone (the attitude is the guidance command); a 6-DOF flight both.

#include <vector>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"

namespace simspace::dynamics {

/// Block "translational_motion": d_r = v_eci; d_v = C_eci_body (sum of `forces_body`) / m +
/// gravity_eci; d_propellant = -propellant_rate. Reads v_eci, dcm_body_from_eci, mass,
/// gravity_eci, propellant_rate and every force (body axes, N).
class TranslationalMotion final : public flow::Block {
 public:
  TranslationalMotion(const FlightVariables& v, std::vector<VarId> forces_body);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  bool has_exact_tangent() const noexcept override { return true; }
  void do_evaluate_tangent(double t_s, const RowVecX& dt, const flow::Workspace& ws,
                           flow::TangentWorkspace& tangent) const override;
  FlightVariables v_;
  std::vector<VarId> forces_;
};

/// Block "rotational_motion": d_omega = I^-1 (sum of `moments_body` - w x (I w) - I' w) and
/// d_q = math::quat_derivative(q, w). Reads q_body_from_eci, omega_body, inertia_body, every
/// moment (about the cg, body axes, N m) and, with `inertia_rate_term`, inertia_rate_body
/// (without it, I w' = M - w x (I w): rigid_body.hpp says when each applies).
class RotationalMotion final : public flow::Block {
 public:
  RotationalMotion(const FlightVariables& v, std::vector<VarId> moments_body,
                   bool inertia_rate_term);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::vector<VarId> moments_;
  bool inertia_rate_term_;
};

}  // namespace simspace::dynamics
