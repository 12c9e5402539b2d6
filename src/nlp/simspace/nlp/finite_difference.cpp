#include "simspace/nlp/finite_difference.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace simspace::nlp {

namespace {

double step_for(double x_i) {
  static constexpr double k_rel = 6.0555e-6;  // cbrt(DBL_EPSILON) = cbrt(2.22e-16)
  return k_rel * std::max(1.0, std::abs(x_i));
}

}  // namespace

void finite_difference_gradient(const ScalarFunction& f, const VecX& x, double f_x,
                                const VecX& lower, const VecX& upper, VecX& grad) {
  finite_difference_gradient(f, x, f_x, lower, upper, grad, DifferenceScheme{});
}

double difference_step(double x_i, const DifferenceScheme& scheme) {
  if (scheme.forward) {
    static constexpr double k_sqrt_eps = 1.4901e-8;  // sqrt(DBL_EPSILON)
    const double rel = scheme.relative_step > 0.0 ? scheme.relative_step : k_sqrt_eps;
    return rel * std::max(1.0, std::abs(x_i));
  }
  return scheme.relative_step > 0.0 ? scheme.relative_step * std::max(1.0, std::abs(x_i))
                                    : step_for(x_i);
}

namespace {

/// How coordinate i is probed: the gradient and the Jacobian use the same rule, so that a
/// caller that caches evaluations pays once for both at the same x.
struct Probe {
  enum class Kind { central, one_sided, forward } kind = Kind::central;
  double h = 0.0;  ///< step; for one_sided the points are x + s h and x + 2 s h
  double s = 1.0;  ///< direction of one_sided (+1 forwards, -1 backwards)
};

/// The step of coordinate i before the bounds are looked at.
double base_step(Eigen::Index i, double x_i, const DifferenceScheme& scheme) {
  if (!scheme.steps.empty()) return std::abs(scheme.steps.at(static_cast<std::size_t>(i)));
  return difference_step(x_i, scheme);
}

Probe probe_for(Eigen::Index i, const VecX& x, const VecX& lower, const VecX& upper,
                const DifferenceScheme& scheme) {
  const double x_i = x[i];
  const double upper_i = upper[i];
  const double lower_i = lower[i];
  Probe p;
  p.h = base_step(i, x_i, scheme);
  if (scheme.forward) {
    p.kind = Probe::Kind::forward;
    if (!(x_i + p.h <= upper_i)) p.h = -p.h;
    return p;
  }
  const bool up_ok = x_i + p.h <= upper_i;
  const bool down_ok = x_i - p.h >= lower_i;
  if (!(up_ok && down_ok)) {
    p.kind = Probe::Kind::one_sided;
    p.s = up_ok || !down_ok ? 1.0 : -1.0;
  }
  return p;
}

/// The points `difference` evaluates for probe p of coordinate i, appended to `out`.
void append_points(const VecX& x, Eigen::Index i, const Probe& p, std::vector<VecX>& out) {
  const auto at = [&](double offset) {
    VecX xp = x;
    xp[i] += offset;
    out.push_back(std::move(xp));
  };
  switch (p.kind) {
    case Probe::Kind::forward:
      at(p.h);
      break;
    case Probe::Kind::central:
      at(p.h);
      at(-p.h);
      break;
    case Probe::Kind::one_sided:
      at(p.s * p.h);
      at(2.0 * p.s * p.h);
      break;
  }
}

void prefetch(const VecX& x, const VecX& lower, const VecX& upper,
              const DifferenceScheme& scheme) {
  if (scheme.prefetch) scheme.prefetch(difference_points(x, lower, upper, scheme));
}

/// Column i of the difference quotient of `f` (scalar or vector valued) at x, f_x = f(x).
template <class Value, class Function>
Value difference(const Function& f, VecX& xp, Eigen::Index i, const Value& f_x, const Probe& p) {
  const double x_i = xp[i];
  Value d{};
  switch (p.kind) {
    case Probe::Kind::forward: {
      xp[i] = x_i + p.h;
      d = (f(xp) - f_x) / p.h;
      break;
    }
    case Probe::Kind::central: {
      xp[i] = x_i + p.h;
      const Value fp = f(xp);
      xp[i] = x_i - p.h;
      d = (fp - f(xp)) / (2.0 * p.h);
      break;
    }
    case Probe::Kind::one_sided: {
      xp[i] = x_i + p.s * p.h;
      const Value f1 = f(xp);
      xp[i] = x_i + 2.0 * p.s * p.h;
      d = p.s * (-3.0 * f_x + 4.0 * f1 - f(xp)) / (2.0 * p.h);
      break;
    }
  }
  xp[i] = x_i;
  return d;
}

}  // namespace


std::vector<VecX> difference_points(const VecX& x, const VecX& lower, const VecX& upper,
                                    const DifferenceScheme& scheme) {
  std::vector<VecX> points;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    append_points(x, i, probe_for(i, x, lower, upper, scheme), points);
  }
  return points;
}

void finite_difference_gradient(const ScalarFunction& f, const VecX& x, double f_x,
                                const VecX& lower, const VecX& upper, VecX& grad,
                                const DifferenceScheme& scheme) {
  const Eigen::Index n = x.size();
  grad.resize(n);
  prefetch(x, lower, upper, scheme);
  VecX xp = x;
  for (Eigen::Index i = 0; i < n; ++i) {
    grad[i] = difference(f, xp, i, f_x, probe_for(i, x, lower, upper, scheme));
  }
}

Eigen::MatrixXd finite_difference_jacobian(const VectorFunction& c, const VecX& x, const VecX& c_x,
                                           const VecX& lower, const VecX& upper,
                                           const DifferenceScheme& scheme) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd jac(c_x.size(), n);
  prefetch(x, lower, upper, scheme);
  VecX xp = x;
  for (Eigen::Index i = 0; i < n; ++i) {
    jac.col(i) = difference(c, xp, i, c_x, probe_for(i, x, lower, upper, scheme));
  }
  return jac;
}

}  // namespace simspace::nlp
