#include "simspace/nlp/nlopt_adapter.hpp"

#include <cmath>
#include <exception>
#include <functional>
#include <nlopt.hpp>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/nlp/finite_difference.hpp"

namespace simspace::nlp {

namespace {

nlopt::algorithm algorithm_by_name(const std::string& name, const std::string& key) {
  const int a = static_cast<int>(nlopt_algorithm_from_string(name.c_str()));
  if (a < 0 || a >= static_cast<int>(NLOPT_NUM_ALGORITHMS)) {
    throw InputError(
        key, "expected an NLopt algorithm name such as LN_BOBYQA or LD_SLSQP, got '" + name + "'");
  }
  return static_cast<nlopt::algorithm>(a);
}

/// The first exception thrown by a callback. NLopt's C++ interface turns any exception of a
/// callback into a forced stop with the result FAILURE and drops it; the callbacks keep it
/// here, and `run` throws it again once NLopt has returned, so that errors of the functions
/// (a rejected input, a caller's stop) reach the caller as they would from any other solver.
struct CallbackError {
  std::exception_ptr error;

  /// Calls `body`; an exception is kept and NLopt told to stop.
  template <typename Body>
  auto guard(Body&& body) -> decltype(body()) {
    try {
      return body();
    } catch (...) {
      if (!error) error = std::current_exception();
      throw nlopt::forced_stop();
    }
  }
};

/// What the objective callback needs; lives on the caller's stack during optimize().
struct ObjectiveData {
  const ScalarFunction* f;
  const ObjectiveGradient* gradient;  ///< exact gradient (null or empty: differences)
  const VecX* lower;
  const VecX* upper;
  int evaluations = 0;
  VecX x, grad;
  DifferenceScheme scheme{};
  const std::function<void(const VecX&)>* on_gradient = nullptr;
  CallbackError* errors = nullptr;
};

double objective_value(unsigned n, const double* x, double* grad, ObjectiveData* d) {
  d->x = Eigen::Map<const VecX>(x, n);
  const double fx = (*d->f)(d->x);
  ++d->evaluations;
  if (grad != nullptr && d->gradient != nullptr && *d->gradient) {
    d->grad = (*d->gradient)(d->x);
  } else if (grad != nullptr) {
    finite_difference_gradient(*d->f, d->x, fx, *d->lower, *d->upper, d->grad, d->scheme);
    d->evaluations += static_cast<int>(d->scheme.forward ? n : 2 * n);
  }
  if (grad != nullptr) {
    Eigen::Map<VecX>(grad, n) = d->grad;
    if (d->on_gradient != nullptr && *d->on_gradient) {
      (*d->on_gradient)(d->x);
    }
  }
  return fx;
}

double objective_callback(unsigned n, const double* x, double* grad, void* data) {
  auto* d = static_cast<ObjectiveData*>(data);
  return d->errors->guard([&] { return objective_value(n, x, grad, d); });
}

/// A vector constraint c(x) (scaled by `sign`) for NLopt's mconstraint interface.
struct ConstraintData {
  const VectorFunction* c;
  const JacobianFunction* jacobian;  ///< exact Jacobian, or empty
  double sign;
  const VecX* lower = nullptr;
  const VecX* upper = nullptr;
  DifferenceScheme scheme{};
  CallbackError* errors = nullptr;
};

void constraint_value(unsigned m, double* result, unsigned n, const double* x, double* grad,
                      const ConstraintData* d) {
  const VecX xv = Eigen::Map<const VecX>(x, n);
  const VecX cx = (*d->c)(xv);
  Eigen::Map<VecX>(result, m) = d->sign * cx;
  if (grad != nullptr) {
    // NLopt wants grad[i * n + j] = d c_i / d x_j: row-major m x n.
    const Eigen::MatrixXd jac =
        d->sign * (*d->jacobian ? (*d->jacobian)(xv)
                                : finite_difference_jacobian(*d->c, xv, cx, *d->lower, *d->upper,
                                                             d->scheme));
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m, n) =
        jac;
  }
}

void constraint_callback(unsigned m, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
  const auto* d = static_cast<const ConstraintData*>(data);
  d->errors->guard([&] { constraint_value(m, result, n, x, grad, d); });
}

std::vector<double> to_std(const VecX& v) {
  return {v.data(), v.data() + v.size()};
}

/// Runs `o` from x (in/out); returns the NLopt result code and a message. NLopt signals some
/// outcomes (round-off limited, forced stop) by exceptions; they are outcomes here. An
/// exception a callback kept in `errors` is thrown again.
std::pair<nlopt::result, std::string> run(nlopt::opt& o, std::vector<double>& x, double& fx,
                                          const CallbackError& errors) {
  std::pair<nlopt::result, std::string> outcome;
  try {
    const nlopt::result res = o.optimize(x, fx);
    outcome = {res, nlopt_result_to_string(static_cast<nlopt_result>(res))};
  } catch (const nlopt::roundoff_limited&) {
    outcome = {nlopt::ROUNDOFF_LIMITED, "ROUNDOFF_LIMITED"};
  } catch (const std::runtime_error& e) {  // nlopt::failure and friends
    outcome = {nlopt::FAILURE, e.what()};
  }
  if (errors.error) std::rethrow_exception(errors.error);
  return outcome;
}

}  // namespace

void check_nlopt_algorithm(const std::string& algorithm, const std::string& key) {
  (void)algorithm_by_name(algorithm, key);
}

NloptMinimiser::NloptMinimiser(const std::string& algorithm, UnconstrainedOptions options,
                               const std::string& key)
    : UnconstrainedMinimiser(options), algorithm_(algorithm) {
  algorithm_by_name(algorithm_, key);
  const bool local = algorithm_.size() > 1 && algorithm_[0] == 'L';
  const bool needs_subsidiary = algorithm_.find("AUGLAG") != std::string::npos;
  if (!local || needs_subsidiary) {
    throw InputError(key, "expected a local NLopt algorithm (LN_* or LD_*, not AUGLAG), got '" +
                              algorithm_ + "'");
  }
}

UnconstrainedResult NloptMinimiser::do_minimise(const ScalarFunction& f, const VecX& x0,
                                                const VecX& lower, const VecX& upper) const {
  const auto n = static_cast<unsigned>(x0.size());
  nlopt::opt o(algorithm_by_name(algorithm_, "nlp.minimiser"), n);
  CallbackError errors;
  ObjectiveData data{&f, nullptr, &lower, &upper, 0, VecX(n), VecX(n), options().differences,
                     nullptr, &errors};
  o.set_min_objective(objective_callback, &data);
  o.set_lower_bounds(to_std(lower));
  o.set_upper_bounds(to_std(upper));
  o.set_xtol_rel(options().x_tol);
  o.set_ftol_rel(options().f_tol);
  o.set_maxeval(options().max_evaluations);
  std::vector<double> x = to_std(x0);
  double fx = 0.0;
  const auto [res, message] = run(o, x, fx, errors);
  UnconstrainedResult r;
  r.x = Eigen::Map<const VecX>(x.data(), n);
  r.f = f(r.x);
  r.evaluations = data.evaluations + 1;
  r.iterations = o.get_numevals();
  r.converged = res > 0 && res != nlopt::MAXEVAL_REACHED && res != nlopt::MAXTIME_REACHED;
  r.message = "nlopt " + algorithm_ + ": " + message;
  return r;
}

NlpResult solve_with_nlopt(const NlpProblem& problem, const VecX& x0, const std::string& algorithm,
                           double x_tol, double constraint_tol, int max_evaluations,
                           const DifferenceScheme& differences,
                           const std::function<void(const VecX&)>& on_gradient) {
  validate(problem);
  if (x0.size() != problem.n) {
    throw InputError("nlp.x0", "expected " + std::to_string(problem.n) + " components, got " +
                                   std::to_string(x0.size()));
  }
  const VecX lower = lower_bounds(problem), upper = upper_bounds(problem);
  const VecX start = project_to_bounds(x0, lower, upper);
  const auto n = static_cast<unsigned>(problem.n);
  nlopt::opt o(algorithm_by_name(algorithm, "nlp.algorithm"), n);
  CallbackError errors;
  ObjectiveData data{&problem.objective, &problem.objective_gradient, &lower, &upper, 0,
                     VecX(n), VecX(n), differences, &on_gradient, &errors};
  o.set_min_objective(objective_callback, &data);
  o.set_lower_bounds(to_std(lower));
  o.set_upper_bounds(to_std(upper));
  ConstraintData eq{&problem.equalities, &problem.equality_jacobian, 1.0, &lower, &upper,
                    differences, &errors};
  ConstraintData ineq{&problem.inequalities, &problem.inequality_jacobian, -1.0, &lower, &upper,
                      differences, &errors};
  const Eigen::Index n_h = evaluate_equalities(problem, start).size();
  const Eigen::Index n_g = evaluate_inequalities(problem, start).size();
  if (n_h > 0) {
    o.add_equality_mconstraint(constraint_callback, &eq,
                               std::vector<double>(static_cast<std::size_t>(n_h), constraint_tol));
  }
  if (n_g > 0) {
    o.add_inequality_mconstraint(
        constraint_callback, &ineq,
        std::vector<double>(static_cast<std::size_t>(n_g), constraint_tol));
  }
  o.set_xtol_rel(x_tol);
  o.set_maxeval(max_evaluations);
  std::vector<double> x = to_std(start);
  double fx = 0.0;
  const auto [res, message] = run(o, x, fx, errors);
  NlpResult r;
  r.x = Eigen::Map<const VecX>(x.data(), n);
  r.objective = problem.objective(r.x);
  r.max_violation =
      max_violation(evaluate_equalities(problem, r.x), evaluate_inequalities(problem, r.x));
  r.outer = 1;
  r.inner_evaluations = data.evaluations;
  r.converged = res > 0 && res != nlopt::MAXEVAL_REACHED && res != nlopt::MAXTIME_REACHED;
  r.message = "nlopt " + algorithm + ": " + message;
  return r;
}

}  // namespace simspace::nlp
