#include "simspace/nlp/path_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "simspace/core/error.hpp"

namespace simspace::nlp {

double path_constraint_functional(std::span<const double> t_s, std::span<const double> xi,
                                  const PathConstraintConstants& constants) {
  if (t_s.size() != xi.size()) {
    throw InputError("path_constraint.xi", "expected as many samples as times, got " +
                                               std::to_string(xi.size()) + " and " +
                                               std::to_string(t_s.size()));
  }
  if (t_s.size() < 2) throw InputError("path_constraint.t_s", "expected at least 2 samples");
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    if (!(t_s[i] > t_s[i - 1])) {
      throw InputError("path_constraint.t_s[" + std::to_string(i) + "]",
                       "expected strictly increasing times");
    }
  }
  const PathConstraintConstants& c = constants;
  if (!(c.a_per_s > 0.0)) throw InputError("path_constraint.a", "expected A > 0");
  if (!(c.b > 0.0)) throw InputError("path_constraint.b", "expected B > 0");
  if (!(c.c_max > 0.0)) throw InputError("path_constraint.c_max", "expected C_max > 0");
  if (!(c.c_min < 0.0)) throw InputError("path_constraint.c_min", "expected C_min < 0");
  auto weight = [&](double v) {
    return c.a_per_s * std::exp(-c.b * std::clamp(v, c.c_min, c.c_max));
  };
  double integral = 0.0;
  std::size_t k = 0;
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    integral += 0.5 * (weight(xi[i - 1]) + weight(xi[i])) * (t_s[i] - t_s[i - 1]);
    if (xi[i] < xi[k]) k = i;
  }
  return sampled_minimum(t_s, xi, k) * integral;
}

double sampled_minimum(std::span<const double> t_s, std::span<const double> xi, std::size_t k) {
  const double lowest = xi[k];
  if (k == 0 || k + 1 >= xi.size()) {
    return lowest;
  }
  // Parabola through (t_{k-1}, xi_{k-1}), (t_k, xi_k), (t_{k+1}, xi_{k+1}) in divided
  // differences: p(t) = xi_k + d1 (t - t_k) + d2 (t - t_k)(t - t_{k+1}) ... written about t_k.
  const double h0 = t_s[k] - t_s[k - 1];
  const double h1 = t_s[k + 1] - t_s[k];
  const double s0 = (xi[k] - xi[k - 1]) / h0;  // slope on the left interval
  const double s1 = (xi[k + 1] - xi[k]) / h1;  // slope on the right interval
  const double curvature = (s1 - s0) / (h0 + h1);  // p''/2
  if (!(curvature > 0.0)) {
    return lowest;
  }
  // p(t) = xi_k + b (t - t_k) + curvature (t - t_k)^2, with b = slope at t_k.
  const double b = (s0 * h1 + s1 * h0) / (h0 + h1);
  const double dt = -b / (2.0 * curvature);
  if (dt < -h0 || dt > h1) {
    return lowest;
  }
  return std::min(lowest, xi[k] + b * dt + curvature * dt * dt);
}

}  // namespace simspace::nlp
