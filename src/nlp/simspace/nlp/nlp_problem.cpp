#include "simspace/nlp/nlp_problem.hpp"

#include <cmath>
#include <limits>

#include "simspace/core/error.hpp"

namespace simspace::nlp {

namespace {

void check_bound_vector(const VecX& bound, int n, const std::string& key) {
  if (bound.size() != 0 && bound.size() != n) {
    throw InputError(key, "expected " + std::to_string(n) + " components or none, got " +
                              std::to_string(bound.size()));
  }
  for (Eigen::Index i = 0; i < bound.size(); ++i) {
    if (std::isnan(bound[i])) {
      throw InputError(key + "[" + std::to_string(i) + "]", "expected a number, got NaN");
    }
  }
}

}  // namespace

void validate(const NlpProblem& problem) {
  if (problem.n < 1) {
    throw InputError("nlp.n",
                     "expected at least one decision variable, got " + std::to_string(problem.n));
  }
  if (!problem.objective) {
    throw InputError("nlp.objective", "expected an objective function, got none");
  }
  check_bound_vector(problem.lower, problem.n, "nlp.lower");
  check_bound_vector(problem.upper, problem.n, "nlp.upper");
  const VecX lo = lower_bounds(problem);
  const VecX hi = upper_bounds(problem);
  for (int i = 0; i < problem.n; ++i) {
    if (lo[i] > hi[i]) {
      throw InputError(
          "nlp.lower[" + std::to_string(i) + "]",
          "expected lower <= upper, got " + std::to_string(lo[i]) + " > " + std::to_string(hi[i]));
    }
  }
}

VecX lower_bounds(const NlpProblem& problem) {
  if (problem.lower.size() == problem.n) return problem.lower;
  return VecX::Constant(problem.n, -std::numeric_limits<double>::infinity());
}

VecX upper_bounds(const NlpProblem& problem) {
  if (problem.upper.size() == problem.n) return problem.upper;
  return VecX::Constant(problem.n, std::numeric_limits<double>::infinity());
}

VecX evaluate_equalities(const NlpProblem& problem, const VecX& x) {
  return problem.equalities ? problem.equalities(x) : VecX();
}

VecX evaluate_inequalities(const NlpProblem& problem, const VecX& x) {
  return problem.inequalities ? problem.inequalities(x) : VecX();
}

double max_violation(const VecX& h, const VecX& g) {
  double v = 0.0;
  if (h.size() > 0) v = h.cwiseAbs().maxCoeff();
  if (g.size() > 0) v = std::max(v, (-g).cwiseMax(0.0).maxCoeff());
  return v;
}

VecX project_to_bounds(const VecX& x, const VecX& lower, const VecX& upper) {
  return x.cwiseMax(lower).cwiseMin(upper);
}

}  // namespace simspace::nlp
