#include "simspace/sim/flight_tangent.hpp"

#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::sim {

FlightTangentSystem::FlightTangentSystem(FlightSystem& system, int m,
                                         flow::DiscreteTangent instants,
                                         flow::TangentOptions options)
    : system_(system), m_(m), instants_(std::move(instants)), options_(options) {
  if (m < 1 || instants_.phase_start.size() != m) {
    throw InputError("directions", "expected m >= 1 and instants' tangents of m columns");
  }
}

void FlightTangentSystem::add_parameter(int j, FlightSystem& plus, FlightSystem& minus,
                                        double step) {
  if (j < 0 || j >= m_ || !(step > 0.0)) {
    throw InputError("parameters", "expected a direction in [0, m) and a step > 0");
  }
  parameters_.push_back({j, &plus, &minus, step});
}

void FlightTangentSystem::tangent_derivatives(double t, const VecX& x, const RowVecX& dt,
                                              const MatX& dx, VecX& dxdt, MatX& d_dxdt) {
  system_.tangent_derivatives(t, x, dt, dx, instants_, dxdt, d_dxdt, options_);
  f_plus_.resize(x.size());
  f_minus_.resize(x.size());
  for (const Parameter& p : parameters_) {
    // df/dp_j at fixed state and instants (separate systems: the nominal one's evaluation
    // stays in its workspace).
    p.plus->derivatives(t, x, f_plus_);
    p.minus->derivatives(t, x, f_minus_);
    d_dxdt.col(p.column) += (f_plus_ - f_minus_) / (2.0 * p.step);
  }
}

ode::EventPartials variable_partials(FlightSystem& system, VarId id, double t, const VecX& x,
                                     const flow::TangentOptions& options) {
  const Eigen::Index n = x.size();
  RowVecX dt = RowVecX::Zero(n + 1);
  dt[0] = 1.0;
  MatX dx = MatX::Zero(n, n + 1);
  dx.rightCols(n).setIdentity();
  VecX f(n);
  MatX df(n, n + 1);
  system.tangent_derivatives(t, x, dt, dx,
                             flow::DiscreteTangent::zero(0, static_cast<int>(n + 1)), f, df,
                             options);
  const RowVecX row = system.tangent().of(id).row(0);
  ode::EventPartials out;
  out.g_t = row[0];
  out.g_x = row.tail(n).transpose();
  return out;
}

ode::SensitivityEvent variable_event(FlightSystem& system, VarId id, double value,
                                     ode::Direction dir, const flow::TangentOptions& options) {
  ode::SensitivityEvent e;
  e.name = system.model().registry().name(id);
  e.dir = dir;
  e.g = [&system, id, value](double t, const VecX& x) {
    system.evaluate(t, x);
    return system.workspace().scalar(id) - value;
  };
  e.partials = [&system, id, options](double t, const VecX& x) {
    return variable_partials(system, id, t, x, options);
  };
  return e;
}

}  // namespace simspace::sim
