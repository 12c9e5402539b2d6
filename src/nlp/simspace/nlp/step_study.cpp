#include "simspace/nlp/step_study.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "simspace/core/error.hpp"

namespace simspace::nlp {
namespace {

/// +1 when every trial step fits below the upper bound, else -1 (backwards) when they fit
/// above the lower one; otherwise the side with more room.
double direction(double x_i, double lower_i, double upper_i, double largest_step) {
  if (x_i + largest_step <= upper_i) return 1.0;
  if (x_i - largest_step >= lower_i) return -1.0;
  return upper_i - x_i >= x_i - lower_i ? 1.0 : -1.0;
}

/// Largest disagreement of two difference estimates over the components of F.
double disagreement(const VecX& d_coarse, const VecX& d_fine, double floor) {
  double worst = 0.0;
  for (Eigen::Index c = 0; c < d_coarse.size(); ++c) {
    const double size = std::max(std::abs(d_fine[c]), floor);
    worst = std::max(worst, std::abs(d_coarse[c] - d_fine[c]) / size);
  }
  return std::isfinite(worst) ? worst : std::numeric_limits<double>::infinity();
}

}  // namespace

StepStudyResult study_difference_steps(const VectorFunction& f, const VecX& x, const VecX& f_x,
                                       const VecX& lower, const VecX& upper,
                                       const StepStudyOptions& options) {
  const std::vector<double>& trials = options.trial_steps;
  if (trials.size() < 2) {
    throw InputError("solver.difference_step", "a step study needs at least two trial steps");
  }
  StepStudyResult r;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    // One variable's trial points at a time: they can fly together, and no more of them than
    // a gradient's are held at once.
    const double sign = direction(x[i], lower[i], upper[i], trials.front());
    std::vector<VecX> points;
    for (const double h : trials) {
      VecX xp = x;
      xp[i] += sign * h;
      points.push_back(std::move(xp));
    }
    if (options.prefetch) options.prefetch(points);
    std::vector<VecX> d;
    for (std::size_t k = 0; k < trials.size(); ++k) {
      d.push_back((f(points[k]) - f_x) / (sign * trials[k]));
      ++r.evaluations;
    }
    double best = std::numeric_limits<double>::infinity();
    std::size_t chosen = trials.size() - 1;
    for (std::size_t k = 0; k + 1 < trials.size(); ++k) {
      const double e = disagreement(d[k], d[k + 1], options.derivative_floor);
      if (e < best) {
        best = e;
        chosen = k + 1;  // the finer of the two that agree best: less truncation
      }
    }
    r.steps.push_back(trials[chosen]);
    r.disagreement.push_back(best);
  }
  return r;
}

}  // namespace simspace::nlp
