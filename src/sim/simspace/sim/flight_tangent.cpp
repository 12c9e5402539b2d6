#include "simspace/sim/flight_tangent.hpp"

#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::sim {

FlightTangentSystem::FlightTangentSystem(FlightSystem& system, int m, RowVecX dt_phase_start,
                                         flow::TangentOptions options)
    : system_(system), m_(m), dt_phase_start_(std::move(dt_phase_start)), options_(options) {
  if (m < 1 || dt_phase_start_.size() != m) {
    throw InputError("directions", "expected m >= 1 and a phase-start tangent of m entries");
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
  system.tangent_derivatives(t, x, dt, dx, RowVecX::Zero(n + 1), f, df, options);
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
