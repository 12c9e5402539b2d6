#include "simspace/nlp/unconstrained.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/nlp/finite_difference.hpp"
#include "simspace/nlp/nlopt_adapter.hpp"
#include "simspace/nlp/sensitivity_directed.hpp"

namespace simspace::nlp {

UnconstrainedMinimiser::UnconstrainedMinimiser(UnconstrainedOptions options) : options_(options) {
  if (options_.max_evaluations < 1) {
    throw InputError("nlp.inner.max_evaluations",
                     "expected at least 1, got " + std::to_string(options_.max_evaluations));
  }
  if (!(options_.gradient_tol >= 0.0) || !(options_.x_tol >= 0.0) || !(options_.f_tol >= 0.0)) {
    throw InputError("nlp.inner.tolerances", "expected tolerances >= 0");
  }
}

UnconstrainedResult UnconstrainedMinimiser::minimise(const ScalarFunction& f, const VecX& x0,
                                                     const VecX& lower, const VecX& upper,
                                                     const MinimiseControl& control) const {
  if (!f) throw InputError("nlp.inner.function", "expected a function to minimise, got none");
  if (x0.size() < 1) throw InputError("nlp.inner.x0", "expected at least one variable");
  if (lower.size() != x0.size() || upper.size() != x0.size()) {
    throw InputError("nlp.inner.bounds",
                     "expected lower and upper of size " + std::to_string(x0.size()));
  }
  if ((lower.array() > upper.array()).any()) {
    throw InputError("nlp.inner.bounds", "expected lower <= upper in every component");
  }
  if (control.evaluations_per_gradient < 0) {
    throw InputError("nlp.inner.evaluations_per_gradient", "expected >= 0");
  }
  if (control.gradient_tol && !(*control.gradient_tol > 0.0)) {
    throw InputError("nlp.inner.gradient_tol", "expected a tolerance > 0");
  }
  return do_minimise_with(f, project_to_bounds(x0, lower, upper), lower, upper, control);
}

UnconstrainedResult UnconstrainedMinimiser::do_minimise_with(const ScalarFunction& f,
                                                             const VecX& x0, const VecX& lower,
                                                             const VecX& upper,
                                                             const MinimiseControl&) const {
  return do_minimise(f, x0, lower, upper);
}

int evaluations_per_gradient(const UnconstrainedOptions& options, const MinimiseControl& control,
                             Eigen::Index n) {
  if (control.gradient) return control.evaluations_per_gradient;
  return static_cast<int>(options.differences.forward ? n : 2 * n);
}

void minimiser_gradient(const ScalarFunction& f, const VecX& x, double f_x, const VecX& lower,
                        const VecX& upper, const UnconstrainedOptions& options,
                        const MinimiseControl& control, VecX& grad, Eigen::MatrixXd& known) {
  if (control.gradient) {
    control.gradient(x, f_x, grad);
  } else {
    finite_difference_gradient(f, x, f_x, lower, upper, grad, options.differences);
  }
  if (control.known_hessian) control.known_hessian(x, known);
}

// ---------------------------------------------------------------- BFGS

BfgsMinimiser::BfgsMinimiser(UnconstrainedOptions options) : UnconstrainedMinimiser(options) {}

namespace {

constexpr double k_armijo = 1e-4;   // sufficient-decrease constant (Nocedal & Wright §3.1)
constexpr int k_max_halvings = 60;  // 2^-60 ~ 1e-18: below any useful step

using ActiveSet = Eigen::Array<bool, Eigen::Dynamic, 1>;

/// Marks the components where x sits on a bound and the gradient points outwards, i.e.
/// where a descent step would leave the box (they are held fixed for the step).
void find_active(const VecX& x, const VecX& grad, const VecX& lower, const VecX& upper,
                 ActiveSet& active) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    active[i] = (x[i] <= lower[i] && grad[i] > 0.0) || (x[i] >= upper[i] && grad[i] < 0.0);
  }
}

void zero_active(const ActiveSet& active, VecX& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (active[i]) v[i] = 0.0;
  }
}

/// The step test of x_tol, component by component: |s_i| <= x_tol (1 + |x_i|) for every i.
/// Scaling every component by the largest |x_j| instead would let a variable of magnitude
/// 100 set the resolution of one of magnitude 1 (SLV-3 problem: the coast yaw, ~136 scaled
/// units, stopped steps of 1e-7 in the payload, ~3, which the penalty's curvature needs).
bool step_below_x_tol(const VecX& step, const VecX& x, double x_tol) {
  return (step.array().abs() <= x_tol * (1.0 + x.array().abs())).all();
}

/// max |grad_i| over the components not held on a bound (see find_active).
double projected_gradient_norm(const VecX& x, const VecX& grad, const VecX& lower,
                               const VecX& upper) {
  ActiveSet active(x.size());
  find_active(x, grad, lower, upper, active);
  double m = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!active[i]) m = std::max(m, std::abs(grad[i]));
  }
  return m;
}

/// The quasi-Newton model of BFGS. Plain: the inverse Hessian H, updated by alg. 6.1 of
/// Nocedal & Wright (2006) and scaled by eq. 6.20 after a reset. Structured (the caller
/// knows a part K(x) of the Hessian, MinimiseControl::known_hessian): a direct approximation
/// B of the rest only, updated with the structured secant pair (s, y - K(x+) s) of Dennis,
/// Gay & Welsch (1981) and Powell's damping (N&W procedure 18.2), the step solving
/// (B + K) d = -g. With K the penalty's 2 K_k grad h_k grad h_k^T the steps across the
/// constraints are exact from the first iteration and B learns the (much smaller) curvature
/// along them, which a model of the whole Hessian cannot resolve under noise.
class QuasiNewtonModel {
 public:
  QuasiNewtonModel(Eigen::Index n, bool structured)
      : structured_(structured), m_(Eigen::MatrixXd::Identity(n, n)) {}

  bool is_reset() const { return reset_; }

  void reset() {
    m_.setIdentity();
    if (structured_ && scale_ > 0.0) m_ *= scale_;
    reset_ = true;
  }

  /// d = -(model)^-1 g on the free components, 0 on the active ones.
  void direction(const VecX& pgrad, const ActiveSet& active, const Eigen::MatrixXd& known,
                 VecX& d) {
    if (!structured_) {
      d.noalias() = -(m_ * pgrad);
      zero_active(active, d);
      return;
    }
    if (reset_ && !(scale_ > 0.0)) {
      // No curvature seen yet: B = |g|_inf I makes the step along the free directions of
      // order one in x before backtracking.
      m_ = Eigen::MatrixXd::Identity(m_.rows(), m_.cols()) *
           std::max(pgrad.lpNorm<Eigen::Infinity>(), std::numeric_limits<double>::min());
    }
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < pgrad.size(); ++i) {
      if (!active[i]) free.push_back(i);
    }
    const auto nf = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd a(nf, nf);
    VecX rhs(nf);
    for (Eigen::Index p = 0; p < nf; ++p) {
      const Eigen::Index i = free[static_cast<std::size_t>(p)];
      rhs[p] = -pgrad[i];
      for (Eigen::Index q = 0; q < nf; ++q) {
        const Eigen::Index j = free[static_cast<std::size_t>(q)];
        a(p, q) = m_(i, j) + known(i, j);
      }
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(a);
    d.setZero();
    if (llt.info() != Eigen::Success) {
      d = -pgrad;
      zero_active(active, d);
      return;
    }
    const VecX df = llt.solve(rhs);
    for (Eigen::Index p = 0; p < nf; ++p) d[free[static_cast<std::size_t>(p)]] = df[p];
  }

  /// Takes the step s and gradient change y; `known` is K at the new point.
  void update(const VecX& s, const VecX& y, const Eigen::MatrixXd& known) {
    if (structured_) {
      update_structured(s, y - known * s);
    } else {
      update_inverse(s, y);
    }
  }

 private:
  void update_inverse(const VecX& s, const VecX& y) {
    const double sy = s.dot(y);
    if (sy <= 1e-14 * s.norm() * y.norm()) {  // curvature condition fails: restart the model
      reset();
      return;
    }
    if (reset_) m_ *= sy / y.squaredNorm();  // Nocedal & Wright eq. 6.20
    // H+ = (I - rho s y^T) H (I - rho y s^T) + rho s s^T, expanded so no n x n temporary.
    const double rho = 1.0 / sy;
    const VecX hy = m_ * y;
    const double yhy = y.dot(hy);
    m_.noalias() += (rho * rho * yhy + rho) * (s * s.transpose());
    m_.noalias() -= rho * (hy * s.transpose() + s * hy.transpose());
    reset_ = false;
  }

  void update_structured(const VecX& s, const VecX& y) {
    const double sy = s.dot(y);
    if (reset_ && sy > 0.0) {  // B form of eq. 6.20
      scale_ = y.squaredNorm() / sy;
      m_ = Eigen::MatrixXd::Identity(m_.rows(), m_.cols()) * scale_;
    }
    const VecX bs = m_ * s;
    const double sbs = s.dot(bs);
    if (!(sbs > 0.0)) return;
    // Powell's damping keeps B positive definite when s^T y is small or negative.
    const double theta = sy >= 0.2 * sbs ? 1.0 : 0.8 * sbs / (sbs - sy);
    const VecX r = theta * y + (1.0 - theta) * bs;
    m_.noalias() -= (bs * bs.transpose()) / sbs;
    m_.noalias() += (r * r.transpose()) / s.dot(r);
    reset_ = false;
  }

  bool structured_;
  bool reset_ = true;
  Eigen::MatrixXd m_;   ///< H (plain) or B (structured)
  double scale_ = 0.0;  ///< structured: scale of B after a reset (0: none seen yet)
};

}  // namespace

UnconstrainedResult BfgsMinimiser::do_minimise(const ScalarFunction& f, const VecX& x0,
                                               const VecX& lower, const VecX& upper) const {
  return do_minimise_with(f, x0, lower, upper, MinimiseControl{});
}

UnconstrainedResult BfgsMinimiser::do_minimise_with(const ScalarFunction& f, const VecX& x0,
                                                    const VecX& lower, const VecX& upper,
                                                    const MinimiseControl& control) const {
  const UnconstrainedOptions& opt = options();
  const Eigen::Index n = x0.size();
  const double gradient_tol = control.gradient_tol.value_or(opt.gradient_tol);
  UnconstrainedResult r;
  VecX x = x0;
  double fx = f(x);
  int evals = 1;
  VecX grad, grad_new, pgrad(n), d(n), x_trial(n), s(n), y(n);
  Eigen::MatrixXd known = Eigen::MatrixXd::Zero(n, n);
  const int per_gradient = evaluations_per_gradient(opt, control, n);
  const auto gradient = [&](const VecX& at, double f_at, VecX& out) {
    minimiser_gradient(f, at, f_at, lower, upper, opt, control, out, known);
    evals += per_gradient;
  };
  gradient(x, fx, grad);
  QuasiNewtonModel model(n, static_cast<bool>(control.known_hessian));
  ActiveSet active = ActiveSet::Constant(n, false), previous_active = active;
  r.message = "evaluation budget exhausted";
  while (evals < opt.max_evaluations) {
    find_active(x, grad, lower, upper, active);
    if ((active && !previous_active).any()) {  // a new bound is hit: the model was for another face
      model.reset();
    }
    previous_active = active;
    pgrad = grad;
    zero_active(active, pgrad);
    if (pgrad.lpNorm<Eigen::Infinity>() <= gradient_tol * std::max(1.0, std::abs(fx))) {
      r.converged = true;
      r.message = "projected gradient below tolerance";
      break;
    }
    model.direction(pgrad, active, known, d);
    if (grad.dot(d) >= 0.0) {  // not a descent direction: fall back to steepest descent
      model.reset();
      d = -pgrad;
    }
    double step = 1.0;
    double f_trial = fx;
    bool accepted = false;
    for (int k = 0; k < k_max_halvings && evals < opt.max_evaluations; ++k, step *= 0.5) {
      x_trial = project_to_bounds(x + step * d, lower, upper);
      f_trial = f(x_trial);
      ++evals;
      if (f_trial <= fx + k_armijo * grad.dot(x_trial - x)) {
        accepted = true;
        break;
      }
      if (step_below_x_tol(x_trial - x, x, opt.x_tol)) {
        break;
      }
    }
    if (!accepted) {
      if (!model.is_reset()) {  // retry once with a fresh model
        model.reset();
        continue;
      }
      // The reset model's direction finds no decrease within x_tol: f is round-off (or noise)
      // limited at this point.
      r.converged = true;
      r.message = "no decrease along the steepest descent (round-off limited)";
      break;
    }
    s = x_trial - x;
    const double df = fx - f_trial;
    x = x_trial;
    fx = f_trial;
    gradient(x, fx, grad_new);
    y = grad_new - grad;
    grad.swap(grad_new);
    ++r.iterations;
    if (step_below_x_tol(s, x, opt.x_tol)) {
      r.converged = true;
      r.message = "step below x_tol";
      break;
    }
    if (df <= opt.f_tol * (1.0 + std::abs(fx))) {
      r.converged = true;
      r.message = "decrease of f below f_tol";
      break;
    }
    model.update(s, y, known);
  }
  r.x = x;
  r.f = fx;
  r.evaluations = evals;
  r.projected_gradient = projected_gradient_norm(x, grad, lower, upper);
  return r;
}

// ---------------------------------------------------------------- Nelder-Mead

NelderMeadMinimiser::NelderMeadMinimiser(UnconstrainedOptions options)
    : UnconstrainedMinimiser(options) {}

namespace {

struct Simplex {
  std::vector<VecX> v;  // n + 1 vertices
  std::vector<double> f;
};

Simplex initial_simplex(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                        const VecX& upper) {
  const Eigen::Index n = x0.size();
  Simplex s;
  s.v.assign(static_cast<std::size_t>(n + 1), x0);
  for (Eigen::Index i = 0; i < n; ++i) {
    double delta = 0.05 * std::max(1.0, std::abs(x0[i]));
    if (x0[i] + delta > upper[i]) delta = -delta;
    VecX& vi = s.v[static_cast<std::size_t>(i + 1)];
    vi[i] += delta;
    vi = project_to_bounds(vi, lower, upper);
  }
  for (const VecX& vi : s.v) s.f.push_back(f(vi));
  return s;
}

/// One Nelder-Mead run from x0; returns the best vertex, its value and the evaluations used.
UnconstrainedResult nelder_mead_run(const ScalarFunction& f, const VecX& x0, const VecX& lower,
                                    const VecX& upper, const UnconstrainedOptions& opt,
                                    int budget) {
  const Eigen::Index n = x0.size();
  const std::size_t m = static_cast<std::size_t>(n + 1);
  Simplex s = initial_simplex(f, x0, lower, upper);
  int evals = static_cast<int>(m);
  std::vector<std::size_t> order(m);
  VecX centroid(n), xr(n), xe(n), xc(n);
  UnconstrainedResult r;
  r.message = "evaluation budget exhausted";
  auto eval = [&](const VecX& x) {
    ++evals;
    return f(x);
  };
  while (evals < budget) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return s.f[a] < s.f[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[m - 2];
    double size = 0.0;
    for (const VecX& vi : s.v) size = std::max(size, (vi - s.v[best]).lpNorm<Eigen::Infinity>());
    const double spread = s.f[worst] - s.f[best];
    if (spread <= opt.f_tol * (1.0 + std::abs(s.f[best])) &&
        size <= opt.x_tol * (1.0 + s.v[best].lpNorm<Eigen::Infinity>())) {
      r.converged = true;
      r.message = "simplex spread below f_tol and size below x_tol";
      break;
    }
    ++r.iterations;
    centroid.setZero();
    for (std::size_t k = 0; k + 1 < m; ++k) centroid += s.v[order[k]];
    centroid /= static_cast<double>(n);
    xr = project_to_bounds(2.0 * centroid - s.v[worst], lower, upper);
    const double fr = eval(xr);
    if (fr < s.f[best]) {
      xe = project_to_bounds(3.0 * centroid - 2.0 * s.v[worst], lower, upper);
      const double fe = eval(xe);
      if (fe < fr) {
        s.v[worst] = xe, s.f[worst] = fe;
      } else {
        s.v[worst] = xr, s.f[worst] = fr;
      }
      continue;
    }
    if (fr < s.f[second]) {
      s.v[worst] = xr, s.f[worst] = fr;
      continue;
    }
    const bool outside = fr < s.f[worst];
    xc = outside ? 0.5 * (centroid + xr) : 0.5 * (centroid + s.v[worst]);
    const double fc = eval(xc);
    if (fc < (outside ? fr : s.f[worst])) {
      s.v[worst] = xc, s.f[worst] = fc;
      continue;
    }
    for (std::size_t k = 0; k < m; ++k) {  // shrink towards the best vertex
      if (k == best) continue;
      s.v[k] = 0.5 * (s.v[best] + s.v[k]);
      s.f[k] = eval(s.v[k]);
    }
  }
  const auto it = std::min_element(s.f.begin(), s.f.end());
  r.x = s.v[static_cast<std::size_t>(it - s.f.begin())];
  r.f = *it;
  r.evaluations = evals;
  return r;
}

}  // namespace

UnconstrainedResult NelderMeadMinimiser::do_minimise(const ScalarFunction& f, const VecX& x0,
                                                     const VecX& lower, const VecX& upper) const {
  const UnconstrainedOptions& opt = options();
  UnconstrainedResult first = nelder_mead_run(f, x0, lower, upper, opt, opt.max_evaluations);
  if (!first.converged) return first;
  UnconstrainedResult second =
      nelder_mead_run(f, first.x, lower, upper, opt, opt.max_evaluations - first.evaluations);
  second.evaluations += first.evaluations;
  second.iterations += first.iterations;
  if (second.f > first.f) {
    second.x = first.x;
    second.f = first.f;
  }
  return second;
}

// ---------------------------------------------------------------- factory

std::unique_ptr<UnconstrainedMinimiser> make_minimiser(const std::string& name,
                                                       UnconstrainedOptions options,
                                                       const std::string& key) {
  if (name == "bfgs") return std::make_unique<BfgsMinimiser>(options);
  if (name == "nelder_mead") return std::make_unique<NelderMeadMinimiser>(options);
  if (name == "sensitivity_directed" || name == "sensitivity_directed:descending") {
    SensitivityDirectedOptions search;
    search.ascending = name == "sensitivity_directed";
    return std::make_unique<SensitivityDirectedMinimiser>(options, search);
  }
  const std::string prefix = "nlopt:";
  if (name.rfind(prefix, 0) == 0) {
    return std::make_unique<NloptMinimiser>(name.substr(prefix.size()), options, key);
  }
  throw InputError(key, "expected one of bfgs, nelder_mead, sensitivity_directed, "
                        "sensitivity_directed:descending, nlopt:<ALGORITHM>, got '" + name + "'");
}

}  // namespace simspace::nlp
