#pragma once
/// Aerodynamic force and moment (paper §2.4, eq. 22-25) from a vehicle::AeroModel, and the
/// moment's incidence-rate terms (the C6-type coefficients of eq. 15).
///
/// A model whose moment depends on the incidence rates (AeroModel::uses_incidence_rates) is
/// flown in 6-DOF as three blocks, so that the rates come from the acceleration the force
/// causes without an algebraic loop: "aerodynamics" writes the force, the rate-free moment and
/// d(moment)/d(rates); "incidence_rates" (IncidenceRatesBlock) the rates from the total
/// acceleration; "aero_moment" (AeroMomentBlock) their sum. The moment is linear in the rates
/// and the force does not depend on them. Otherwise one block writes both.

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/vehicle/aerodynamics.hpp"

namespace simspace::dynamics {

/// How the aerodynamic block is wired.
struct AeroWiring {
  /// Reads omega_air_body (the body's rate relative to the air) for the damping terms; a
  /// translational flight has no body rate and passes zero.
  bool body_rate = false;
  /// Writes aero_moment_rate_free_body and aero_moment_per_rate instead of aero_moment_body
  /// (see the header comment).
  bool incidence_rate_terms = false;
};

/// Block "aerodynamics": reads mach, the incidence angles, qbar, airspeed, cg_body, altitude
/// (and omega_air_body); writes aero_force_body and the moment about the cg (see AeroWiring).
/// Without a model the force and moment are zero.
class AerodynamicsBlock final : public flow::Block {
 public:
  AerodynamicsBlock(const FlightVariables& v, std::shared_ptr<const vehicle::AeroModel> model,
                    AeroWiring wiring);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::shared_ptr<const vehicle::AeroModel> model_;
  AeroWiring wiring_;
  VarId moment_out_;
};

/// Block "aero_moment": aero_moment_body = aero_moment_rate_free_body + aero_moment_per_rate *
/// incidence_rates.
class AeroMomentBlock final : public flow::Block {
 public:
  explicit AeroMomentBlock(const FlightVariables& v);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
};

}  // namespace simspace::dynamics
