#pragma once
/// The thrust-direction program an explicit guidance law computes at its guidance cycles and
/// the steering block follows between them (docs/guidance.md, "Explicit guidance"): part of
/// the discrete state, because it changes only at those instants.

#include <cmath>

#include "simspace/math/types.hpp"

namespace simspace::flow {

/// u(t) = (lambda + lambda_dot (t - t_ref)) / |lambda + lambda_dot (t - t_ref)|, ECI
/// components: the linear primer vector of the optimal-thrust problem in a uniform field
/// (Lawden 1963), whose in-plane form is the linear tangent law.
struct SteeringProgram {
  bool valid = false;            ///< false until the guidance's first cycle
  double t_ref_s = 0.0;          ///< mission time of the cycle that computed it [s]
  Vec3 lambda = Vec3::UnitX();   ///< direction at t_ref (unit)
  Vec3 lambda_dot_per_s = Vec3::Zero();  ///< its rate [1/s]

  /// The primer lambda + lambda_dot (t - t_ref) (not normalised).
  Vec3 primer(double t_s) const { return lambda + lambda_dot_per_s * (t_s - t_ref_s); }
  /// The unit thrust direction u(t).
  Vec3 direction(double t_s) const { return primer(t_s).normalized(); }
  /// du/dt = (I - u u^T) lambda_dot / |primer| [1/s].
  Vec3 direction_rate_per_s(double t_s) const {
    const Vec3 p = primer(t_s);
    const double n = p.norm();
    const Vec3 u = p / n;
    return (lambda_dot_per_s - u * u.dot(lambda_dot_per_s)) / n;
  }
};

}  // namespace simspace::flow
