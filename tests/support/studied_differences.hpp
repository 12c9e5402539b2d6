#pragma once
/// The choice of a step study among difference estimates taken at decreasing steps: of two
/// neighbouring steps whose estimates agree best, the finer one's (large steps see the
/// function's curvature, small ones its rounding; the least disagreement brackets the best
/// step). Shared by the tests that check derivatives against differences.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace simspace::testing {

/// The whole estimate whose relative disagreement (norm) with the one before is least.
inline Eigen::VectorXd studied_estimate(const std::vector<Eigen::VectorXd>& estimates) {
  std::size_t best = 1;
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < estimates.size(); ++k) {
    const double disagreement =
        (estimates[k] - estimates[k - 1]).norm() / std::max(estimates[k].norm(), 1e-300);
    if (disagreement < least) {
      least = disagreement;
      best = k;
    }
  }
  return estimates.at(best);
}

/// Component k chosen on its own: the value whose absolute disagreement with the one before
/// is least.
inline double studied_component(const std::vector<Eigen::VectorXd>& estimates, Eigen::Index k) {
  double least = std::numeric_limits<double>::infinity();
  double chosen = 0.0;
  for (std::size_t e = 1; e < estimates.size(); ++e) {
    const double gap = std::abs(estimates[e][k] - estimates[e - 1][k]);
    if (gap < least) {
      least = gap;
      chosen = estimates[e][k];
    }
  }
  return chosen;
}

}  // namespace simspace::testing
