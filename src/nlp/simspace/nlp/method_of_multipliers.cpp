#include "simspace/nlp/method_of_multipliers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/nlp/finite_difference.hpp"

namespace simspace::nlp {

double inequality_penalty(double g, double mu, double c) {
  if (g <= mu / (2.0 * c)) return -mu * g + c * g * g;
  return -mu * mu / (4.0 * c);
}

double augmented_objective(const NlpProblem& problem, const VecX& x, const VecX& lambda,
                           const VecX& k_penalty, const VecX& mu, const VecX& c_penalty) {
  double j = problem.objective(x);
  if (problem.equalities) {
    const VecX h = problem.equalities(x);
    j += lambda.dot(h) + k_penalty.dot(h.cwiseAbs2());
  }
  if (problem.inequalities) {
    const VecX g = problem.inequalities(x);
    for (Eigen::Index k = 0; k < g.size(); ++k) j += inequality_penalty(g[k], mu[k], c_penalty[k]);
  }
  return j;
}

namespace {

void check_options(const MultiplierOptions& o) {
  if (o.max_outer < 1) throw InputError("nlp.max_outer", "expected >= 1");
  if (!(o.violation_tol >= 0.0)) throw InputError("nlp.violation_tol", "expected >= 0");
  if (!(o.multiplier_tol >= 0.0)) throw InputError("nlp.multiplier_tol", "expected >= 0");
  if (!(o.initial_penalty > 0.0)) throw InputError("nlp.initial_penalty", "expected > 0");
  if (!(o.penalty_growth > 1.0)) throw InputError("nlp.penalty_growth", "expected > 1");
  if (!(o.required_reduction > 0.0 && o.required_reduction < 1.0)) {
    throw InputError("nlp.required_reduction", "expected a value in (0, 1)");
  }
  if (!(o.max_penalty >= o.initial_penalty)) {
    throw InputError("nlp.max_penalty", "expected >= initial_penalty");
  }
  if (!(o.stationarity_tol > 0.0)) throw InputError("nlp.stationarity_tol", "expected > 0");
  if (!(o.initial_inner_tol >= 0.0)) throw InputError("nlp.initial_inner_tol", "expected >= 0");
  if (!(o.inner_tol_reduction > 0.0 && o.inner_tol_reduction <= 1.0)) {
    throw InputError("nlp.inner_tol_reduction", "expected a value in (0, 1]");
  }
}

/// d phi / d g of `inequality_penalty`: -mu + 2 C g on the active branch, 0 beyond it.
double inequality_penalty_slope(double g, double mu, double c) {
  return g <= mu / (2.0 * c) ? -mu + 2.0 * c * g : 0.0;
}

/// Multipliers and penalties of one inner minimisation (eq. 60's lambda, K, mu, C).
struct Augmentation {
  VecX lambda, k_pen, mu, c_pen;
};

/// I, h, g and their differenced derivatives at one point, all from the same difference
/// points (one evaluation of the problem per point when the caller caches runs).
struct Linearisation {
  VecX x;
  VecX grad_i;
  VecX h, g;
  Eigen::MatrixXd jac_h, jac_g;  ///< rows: constraints, columns: x
};

void linearise(const NlpProblem& problem, const VecX& x, const VecX& lower, const VecX& upper,
               const DifferenceScheme& scheme, Linearisation& lin) {
  lin.x = x;
  if (problem.objective_gradient) {
    lin.grad_i = problem.objective_gradient(x);
  } else {
    finite_difference_gradient(problem.objective, x, problem.objective(x), lower, upper,
                               lin.grad_i, scheme);
  }
  lin.h = evaluate_equalities(problem, x);
  lin.g = evaluate_inequalities(problem, x);
  auto jacobian = [&](const VectorFunction& c, const JacobianFunction& exact, const VecX& c_x) {
    if (!c) return Eigen::MatrixXd(0, x.size());
    if (exact) return exact(x);
    return finite_difference_jacobian(c, x, c_x, lower, upper, scheme);
  };
  lin.jac_h = jacobian(problem.equalities, problem.equality_jacobian, lin.h);
  lin.jac_g = jacobian(problem.inequalities, problem.inequality_jacobian, lin.g);
}

/// grad J by the chain rule: grad I + jac_h^T (lambda + 2 K h) + jac_g^T phi'(g).
void augmented_gradient(const Linearisation& lin, const Augmentation& a, VecX& grad) {
  VecX weight_g(lin.g.size());
  for (Eigen::Index k = 0; k < lin.g.size(); ++k) {
    weight_g[k] = inequality_penalty_slope(lin.g[k], a.mu[k], a.c_pen[k]);
  }
  grad = lin.grad_i;
  grad.noalias() += lin.jac_h.transpose() * (a.lambda + 2.0 * a.k_pen.cwiseProduct(lin.h));
  grad.noalias() += lin.jac_g.transpose() * weight_g;
}

/// The Gauss-Newton part of the penalty's Hessian: 2 K_k grad h_k grad h_k^T for every
/// equality plus 2 C_k grad g_k grad g_k^T for every inequality on its active branch. The
/// rest of the Hessian of J (that of I, and the constraints' curvature times lambda + 2 K h)
/// stays of the order of the Lagrangian's and is left to the quasi-Newton model.
void penalty_gauss_newton(const Linearisation& lin, const Augmentation& a, Eigen::MatrixXd& k) {
  k.noalias() = lin.jac_h.transpose() * (2.0 * a.k_pen).asDiagonal() * lin.jac_h;
  for (Eigen::Index j = 0; j < lin.g.size(); ++j) {
    if (lin.g[j] <= a.mu[j] / (2.0 * a.c_pen[j])) {
      k.noalias() += 2.0 * a.c_pen[j] * lin.jac_g.row(j).transpose() * lin.jac_g.row(j);
    }
  }
}

/// The normals of the equalities and of the inequalities `active_g` on the components `free`,
/// as the columns of A^T (rows: free components; columns: every equality, then each active
/// inequality; signs as in the Jacobians).
Eigen::MatrixXd free_normals(const Linearisation& lin, const std::vector<Eigen::Index>& free,
                             const std::vector<Eigen::Index>& active_g) {
  Eigen::MatrixXd a_t(static_cast<Eigen::Index>(free.size()),
                      lin.jac_h.rows() + static_cast<Eigen::Index>(active_g.size()));
  a_t << lin.jac_h(Eigen::all, free).transpose(), lin.jac_g(active_g, free).transpose();
  return a_t;
}

/// First-order KKT residual at lin.x: max |grad I + A^T m| over the components not held on a
/// bound, A the gradients of the equalities and of the inequalities with mu > 0 (restricted
/// to those components), m their least-squares multipliers. Unlike grad J (= grad L at the
/// method's own multipliers) it does not grow with the penalty: a multiplier still off by
/// 2 K h moves grad L along the constraint normals, which m absorbs. A component is held on a
/// bound when x sits there and grad L at the method's multipliers (`grad_j`) points outwards.
double kkt_residual(const Linearisation& lin, const VecX& mu, const VecX& grad_j, const VecX& lower,
                    const VecX& upper) {
  std::vector<Eigen::Index> free;
  for (Eigen::Index i = 0; i < lin.x.size(); ++i) {
    const bool held =
        (lin.x[i] <= lower[i] && grad_j[i] > 0.0) || (lin.x[i] >= upper[i] && grad_j[i] < 0.0);
    if (!held) free.push_back(i);
  }
  std::vector<Eigen::Index> active_g;
  for (Eigen::Index k = 0; k < mu.size(); ++k) {
    if (mu[k] > 0.0) active_g.push_back(k);
  }
  if (free.empty()) return 0.0;
  const VecX b = lin.grad_i(free);
  const Eigen::MatrixXd a_t = free_normals(lin, free, active_g);
  if (a_t.cols() == 0) return b.lpNorm<Eigen::Infinity>();
  const VecX m = a_t.colPivHouseholderQr().solve(-b);
  return (b + a_t * m).lpNorm<Eigen::Infinity>();
}

/// Step (i)'s multipliers from the start point itself: the least-squares solution of the
/// first-order conditions grad I + A_h^T lambda - A_g^T mu = 0 on the free components, over
/// the equalities and the inequalities within `near` of their bound (scaled units), the
/// inequalities whose mu comes out negative dropped and the solve repeated (an active-set
/// non-negative least squares). Inequalities left out get mu = 0.
void least_squares_multipliers(const Linearisation& lin, const VecX& lower, const VecX& upper,
                               double near, VecX& lambda, VecX& mu) {
  std::vector<Eigen::Index> free;
  for (Eigen::Index i = 0; i < lin.x.size(); ++i) {
    if (lin.x[i] > lower[i] && lin.x[i] < upper[i]) free.push_back(i);
  }
  std::vector<Eigen::Index> active;
  for (Eigen::Index k = 0; k < lin.g.size(); ++k) {
    if (lin.g[k] <= near) active.push_back(k);
  }
  lambda = VecX::Zero(lin.h.size());
  mu = VecX::Zero(lin.g.size());
  if (free.empty()) return;
  const VecX b = lin.grad_i(free);
  const Eigen::Index n_h = lin.h.size();
  for (int pass = 0; pass <= static_cast<int>(lin.g.size()); ++pass) {
    const Eigen::MatrixXd a_t = free_normals(lin, free, active);
    if (a_t.cols() == 0) return;
    // grad I + A_h^T lambda + A_g^T s = 0 with s = -mu: mu >= 0 is s <= 0.
    const VecX sol = a_t.completeOrthogonalDecomposition().solve(-b);
    std::vector<Eigen::Index> kept;
    for (std::size_t k = 0; k < active.size(); ++k) {
      if (sol[n_h + static_cast<Eigen::Index>(k)] <= 0.0) kept.push_back(active[k]);
    }
    if (kept.size() == active.size()) {
      lambda = sol.head(n_h);
      for (std::size_t k = 0; k < active.size(); ++k) {
        mu[active[k]] = -sol[n_h + static_cast<Eigen::Index>(k)];
      }
      return;
    }
    active = kept;
  }
}

VecX initial_multipliers(const VecX& given, Eigen::Index size, const std::string& key) {
  if (given.size() == 0) return VecX::Zero(size);
  if (given.size() != size) {
    throw InputError(key, "expected " + std::to_string(size) + " multipliers, got " +
                              std::to_string(given.size()));
  }
  return given;
}

/// Powell (1969): raise the penalty of every constraint whose violation measure did not fall
/// by the required factor (and is not already within tolerance).
void powell_update(const VecX& measure, const VecX& previous, const MultiplierOptions& o,
                   VecX& penalty) {
  for (Eigen::Index k = 0; k < measure.size(); ++k) {
    if (measure[k] > o.violation_tol && measure[k] > o.required_reduction * previous[k]) {
      penalty[k] = std::min(o.max_penalty, penalty[k] * o.penalty_growth);
    }
  }
}

double max_relative_change(const VecX& before, const VecX& after) {
  double m = 0.0;
  for (Eigen::Index k = 0; k < after.size(); ++k) {
    m = std::max(m, std::abs(after[k] - before[k]) / (1.0 + std::abs(after[k])));
  }
  return m;
}

}  // namespace

NlpResult solve_method_of_multipliers(const NlpProblem& problem, const VecX& x0,
                                      const UnconstrainedMinimiser& inner,
                                      const MultiplierOptions& options, const VecX& lambda0,
                                      const VecX& mu0) {
  validate(problem);
  check_options(options);
  if (x0.size() != problem.n) {
    throw InputError("nlp.x0", "expected " + std::to_string(problem.n) + " components, got " +
                                   std::to_string(x0.size()));
  }
  const VecX lower = lower_bounds(problem), upper = upper_bounds(problem);
  VecX x = project_to_bounds(x0, lower, upper);
  VecX h = evaluate_equalities(problem, x);
  VecX g = evaluate_inequalities(problem, x);
  Augmentation a;
  a.lambda = initial_multipliers(lambda0, h.size(), "nlp.lambda0");
  a.mu = initial_multipliers(mu0, g.size(), "nlp.mu0");
  if ((a.mu.array() < 0.0).any()) throw InputError("nlp.mu0", "expected multipliers >= 0");
  const DifferenceScheme start_scheme = inner.options().differences;
  if (options.least_squares_start && lambda0.size() == 0 && mu0.size() == 0 &&
      h.size() + g.size() > 0) {
    Linearisation start;
    linearise(problem, x, lower, upper, start_scheme, start);
    least_squares_multipliers(start, lower, upper, options.least_squares_near, a.lambda, a.mu);
    if (!a.lambda.allFinite() || !a.mu.allFinite()) {  // a start the problem cannot linearise
      a.lambda.setZero();
      a.mu.setZero();
    }
  }
  a.k_pen = VecX::Constant(h.size(), options.initial_penalty);
  a.c_pen = VecX::Constant(g.size(), options.initial_penalty);
  // Previous violation measures: +infinity, so the first outer iteration never raises penalties.
  VecX prev_h = VecX::Constant(h.size(), std::numeric_limits<double>::infinity());
  VecX prev_g = VecX::Constant(g.size(), std::numeric_limits<double>::infinity());

  const double final_inner_tol = inner.options().gradient_tol;
  double inner_tol = std::max(final_inner_tol, options.initial_inner_tol);
  const DifferenceScheme scheme = inner.options().differences;
  const int per_gradient = static_cast<int>(scheme.forward ? problem.n : 2 * problem.n);
  Linearisation lin;  // the last one the inner minimiser asked for

  NlpResult r;
  r.message = "outer iteration limit reached";
  for (int outer = 1; outer <= options.max_outer; ++outer) {
    const ScalarFunction j = [&](const VecX& xv) {
      return augmented_objective(problem, xv, a.lambda, a.k_pen, a.mu, a.c_pen);
    };
    MinimiseControl control;
    if (inner_tol > 0.0) control.gradient_tol = inner_tol;
    if (options.structured_derivatives) {
      control.gradient = [&](const VecX& xv, double, VecX& grad) {
        linearise(problem, xv, lower, upper, scheme, lin);
        augmented_gradient(lin, a, grad);
      };
      control.evaluations_per_gradient = per_gradient;
      control.known_hessian = [&](const VecX& xv, Eigen::MatrixXd& k) {
        if (!(lin.x.size() == xv.size() && lin.x == xv)) {
          linearise(problem, xv, lower, upper, scheme, lin);
        }
        penalty_gauss_newton(lin, a, k);
      };
    }
    const UnconstrainedResult in = inner.minimise(j, x, lower, upper, control);
    x = in.x;
    h = evaluate_equalities(problem, x);
    g = evaluate_inequalities(problem, x);
    const VecX measure_h = h.cwiseAbs();
    VecX measure_g(g.size());
    for (Eigen::Index k = 0; k < g.size(); ++k) {
      measure_g[k] = std::abs(std::min(g[k], a.mu[k] / (2.0 * a.c_pen[k])));
    }
    // The KKT test needs a gradient-based inner minimiser (its gradient_tol sets the scale).
    const bool by_kkt = !std::isnan(in.projected_gradient);
    int extra_evaluations = 0;
    if (by_kkt && !(lin.x.size() == x.size() && lin.x == x)) {
      linearise(problem, x, lower, upper, scheme, lin);  // the inner's last gradient was elsewhere
      extra_evaluations = per_gradient;
    }
    VecX grad_j;
    if (by_kkt) augmented_gradient(lin, a, grad_j);
    const VecX lambda_new = a.lambda + 2.0 * a.k_pen.cwiseProduct(h);
    const VecX mu_new = (a.mu - 2.0 * a.c_pen.cwiseProduct(g)).cwiseMax(0.0);
    const double change =
        std::max(max_relative_change(a.lambda, lambda_new), max_relative_change(a.mu, mu_new));
    a.lambda = lambda_new;
    a.mu = mu_new;
    powell_update(measure_h, prev_h, options, a.k_pen);
    powell_update(measure_g, prev_g, options, a.c_pen);
    prev_h = measure_h;
    prev_g = measure_g;

    const double measure = std::max(measure_h.size() ? measure_h.maxCoeff() : 0.0,
                                    measure_g.size() ? measure_g.maxCoeff() : 0.0);
    const double objective = problem.objective(x);
    const double residual = by_kkt ? kkt_residual(lin, a.mu, grad_j, lower, upper) : 0.0;
    const double scale = std::max(1.0, std::abs(objective));
    const double residual_limit = options.stationarity_tol * scale;
    // Settled multipliers (Hestenes: then h ~ 0 to the penalty's precision) at a KKT point.
    const bool stationary =
        change <= options.multiplier_tol && (!by_kkt || residual <= residual_limit);

    OuterIterate it;
    it.objective = objective;
    it.max_violation = max_violation(h, g);
    it.max_multiplier_change = change;
    it.max_penalty = std::max(a.k_pen.size() ? a.k_pen.maxCoeff() : 0.0,
                              a.c_pen.size() ? a.c_pen.maxCoeff() : 0.0);
    it.inner_evaluations = in.evaluations + extra_evaluations;
    it.inner_message = in.message;
    if (!std::isnan(in.projected_gradient)) {
      it.inner_message +=
          fmt::format(", projected grad J {:.2g} (tol {:.2g})", in.projected_gradient,
                      inner_tol * std::max(1.0, std::abs(in.f)));
    }
    if (by_kkt) it.inner_message += fmt::format("; KKT residual {:.2g}", residual);
    r.history.push_back(it);
    if (options.on_outer) {
      options.on_outer(it, x);
    }
    r.inner_evaluations += it.inner_evaluations;
    r.outer = outer;
    const std::string stationarity =
        fmt::format("multiplier change {:.3g} (tol {:.3g})", change, options.multiplier_tol) +
        (by_kkt ? fmt::format(", KKT residual {:.3g} (tol {:.3g})", residual, residual_limit)
                : std::string());
    if (measure <= options.violation_tol && stationary) {
      r.converged = true;
      r.message = fmt::format("constraints met and {} (inner: {})", stationarity, in.message);
      break;
    }
    if (outer == options.max_outer) {
      r.message = fmt::format("outer iteration limit reached: violation {:.3g} (tol {:.3g}), {}",
                              measure, options.violation_tol, stationarity);
    }
    // Tighten the inner solves with the outer progress; once feasible, only stationarity is
    // missing, so ask for the final tolerance at once.
    inner_tol = measure <= options.violation_tol
                    ? final_inner_tol
                    : std::max(final_inner_tol, inner_tol * options.inner_tol_reduction);
  }
  r.x = x;
  r.objective = problem.objective(x);
  r.max_violation = max_violation(h, g);
  r.equality_multipliers = a.lambda;
  r.inequality_multipliers = a.mu;
  return r;
}

}  // namespace simspace::nlp
