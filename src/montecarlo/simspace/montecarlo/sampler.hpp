#pragma once
/// The dispersed values of a sample: one normal score per dispersion from the counter-based
/// generator, correlated within groups by the Cholesky factor of the group's correlation
/// matrix, mapped through each dispersion's distribution.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "simspace/math/types.hpp"
#include "simspace/montecarlo/distribution.hpp"

namespace simspace::montecarlo {

/// Dispersions whose normal scores are correlated: indices into the sampler's list and the
/// correlation matrix R between them (symmetric, unit diagonal, positive definite).
struct CorrelationGroup {
  std::vector<std::size_t> members;
  Eigen::MatrixXd correlation;
};

class Sampler {
 public:
  /// Checks every distribution (check_distribution, keys "dispersions[i]") and group
  /// (indices in range, each dispersion in one group at most, R of the group's size with a
  /// unit diagonal, symmetric, entries in [-1, 1], positive definite: keys "correlations[g]")
  /// and factors each R = L L^T. InputError otherwise.
  Sampler(std::vector<Distribution> distributions, std::vector<CorrelationGroup> groups);

  std::size_t size() const noexcept { return distributions_.size(); }
  const Distribution& distribution(std::size_t i) const { return distributions_.at(i); }

  /// Writes the values of sample `sample` under `seed` into `out` (size()): with
  /// u_j = uniform_open(seed, sample, j) and e_j = Phi^-1(u_j) (independent standard normal),
  /// z = L e within each group (z_j = e_j outside groups), and out_j = F_j^-1(Phi(z_j))
  /// (Distribution::value). A pure function of (seed, sample): no state, any thread.
  void draw(std::uint64_t seed, std::uint64_t sample, std::span<double> out) const;

 private:
  std::vector<Distribution> distributions_;
  std::vector<CorrelationGroup> groups_;
  std::vector<Eigen::MatrixXd> factors_;  ///< L of each group
};

}  // namespace simspace::montecarlo
