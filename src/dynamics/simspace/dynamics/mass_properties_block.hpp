#pragma once
/// Mass properties of the attached vehicle (paper §2.2): mass, centre of mass and inertia
/// tensor from the propellant left, and (6-DOF) the rate of the inertia tensor.

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/vehicle/attached_mass_model.hpp"

namespace simspace::dynamics {

/// Block "mass_properties": reads propellant; writes mass, cg_body and inertia_body of the
/// parts attached while the phase flies (parts are jettisoned only at phase transitions, so
/// the model of the configuration is built once per phase: vehicle::AttachedMassModel).
class MassPropertiesBlock final : public flow::Block {
 public:
  MassPropertiesBlock(const FlightVariables& v,
                      std::shared_ptr<const vehicle::AttachedMassModel> model,
                      std::size_t tank_count);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::shared_ptr<const vehicle::AttachedMassModel> model_;
  std::size_t tanks_;
};

/// Block "mass_rate": reads propellant, propellant_rate, mass and cg_body; writes
/// inertia_rate_body, dI/dt about the moving centre of mass (vehicle::AttachedMassModel::rate),
/// for the -I' w term of the rotational equation.
class InertiaRateBlock final : public flow::Block {
 public:
  InertiaRateBlock(const FlightVariables& v,
                   std::shared_ptr<const vehicle::AttachedMassModel> model,
                   std::size_t tank_count);

 private:
  bool uses_time_or_instants() const noexcept override { return false; }
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  std::shared_ptr<const vehicle::AttachedMassModel> model_;
  std::size_t tanks_;
};

}  // namespace simspace::dynamics
