#pragma once
/// A flight phase as an ode::SensitivitySystem: the tangents of its state along m directions
/// (a state transition matrix when the directions are the initial state's components), and
/// events on a flight variable with the partial derivatives the sensitivity loop needs.

#include <vector>

#include "simspace/flow/tangent.hpp"
#include "simspace/ode/sensitivity.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {

/// The phase set on `system` (FlightSystem::set_phase) with m tangent directions; the
/// discrete state's instants have the tangents `instants` (zero for instants that do not
/// move). A direction j may also be a parameter of the right-hand side itself: set with
/// add_parameter, its column gains df/dp_j by central differences of two systems flown with
/// p_j moved by +step and -step (the same phase and discrete state, evaluated at the same
/// point).
class FlightTangentSystem final : public ode::SensitivitySystem {
 public:
  FlightTangentSystem(FlightSystem& system, int m, flow::DiscreteTangent instants,
                      flow::TangentOptions options = {});

  /// Direction j is a parameter: plus and minus are `system`'s mission with it moved by
  /// +step and -step, on the same phase (they must outlive this).
  void add_parameter(int j, FlightSystem& plus, FlightSystem& minus, double step);

  int dimension() const override { return system_.dimension(); }
  int second_order_size() const override { return system_.second_order_size(); }
  int parameters() const override { return m_; }
  void derivatives(double t, const VecX& x, VecX& dxdt) override {
    system_.derivatives(t, x, dxdt);
  }
  void tangent_derivatives(double t, const VecX& x, const RowVecX& dt, const MatX& dx,
                           VecX& dxdt, MatX& d_dxdt) override;

 private:
  struct Parameter {
    int column;
    FlightSystem* plus;
    FlightSystem* minus;
    double step;
  };
  FlightSystem& system_;
  int m_;
  flow::DiscreteTangent instants_;
  flow::TangentOptions options_;
  std::vector<Parameter> parameters_;
  VecX f_plus_, f_minus_;
};

/// The partial derivatives of the scalar flight variable `id` at (t, x) in the current phase
/// of `system` (its phase start held): g_t and g_x from one tangent evaluation along the
/// n + 1 directions (t, x_1 .. x_n). g_p is left empty.
ode::EventPartials variable_partials(FlightSystem& system, VarId id, double t, const VecX& x,
                                     const flow::TangentOptions& options = {});

/// The event "scalar flight variable `id` crosses `value` in direction `dir`" on the current
/// phase of `system`, with its partials (variable_partials). `system` must outlive it.
ode::SensitivityEvent variable_event(FlightSystem& system, VarId id, double value,
                                     ode::Direction dir, const flow::TangentOptions& options = {});

}  // namespace simspace::sim
