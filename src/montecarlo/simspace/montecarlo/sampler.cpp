#include "simspace/montecarlo/sampler.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/montecarlo/normal.hpp"
#include "simspace/montecarlo/rng.hpp"

namespace simspace::montecarlo {
namespace {

/// Largest departure from symmetry accepted in a correlation matrix (entries are written in
/// files with a few digits; a transposed pair that differs more is a typing error).
constexpr double k_symmetry_tolerance = 1e-12;

void check_entries(const Eigen::MatrixXd& r, const std::string& key) {
  for (Eigen::Index i = 0; i < r.rows(); ++i) {
    if (r(i, i) != 1.0) throw InputError(key, "a correlation matrix has ones on its diagonal");
    for (Eigen::Index j = 0; j < r.cols(); ++j) {
      if (!(std::abs(r(i, j)) <= 1.0)) {
        throw InputError(key, fmt::format("correlation ({}, {}) is {}: expected -1 to 1", i, j,
                                          r(i, j)));
      }
      if (std::abs(r(i, j) - r(j, i)) > k_symmetry_tolerance) {
        throw InputError(key, fmt::format("the correlation matrix is not symmetric at ({}, {})",
                                          i, j));
      }
    }
  }
}

Eigen::MatrixXd factor(const CorrelationGroup& g, std::size_t n, std::vector<bool>& taken,
                       const std::string& key) {
  const auto m = static_cast<Eigen::Index>(g.members.size());
  if (g.members.size() < 2) throw InputError(key, "a correlated group needs two dispersions");
  if (g.correlation.rows() != m || g.correlation.cols() != m) {
    throw InputError(key, fmt::format("expected a {0} x {0} correlation matrix", m));
  }
  for (std::size_t member : g.members) {
    if (member >= n) throw InputError(key, fmt::format("no dispersion {}", member));
    if (taken[member]) throw InputError(key, "a dispersion belongs to one correlated group only");
    taken[member] = true;
  }
  check_entries(g.correlation, key);
  const Eigen::LLT<Eigen::MatrixXd> llt(g.correlation);
  if (llt.info() != Eigen::Success) {
    throw InputError(key, "the correlation matrix is not positive definite");
  }
  return llt.matrixL();
}

}  // namespace

Sampler::Sampler(std::vector<Distribution> distributions, std::vector<CorrelationGroup> groups)
    : distributions_(std::move(distributions)), groups_(std::move(groups)) {
  for (std::size_t i = 0; i < distributions_.size(); ++i) {
    check_distribution(distributions_[i], fmt::format("dispersions[{}]", i));
  }
  std::vector<bool> taken(distributions_.size(), false);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    factors_.push_back(
        factor(groups_[g], distributions_.size(), taken, fmt::format("correlations[{}]", g)));
  }
}

void Sampler::draw(std::uint64_t seed, std::uint64_t sample, std::span<double> out) const {
  if (out.size() != distributions_.size()) {
    throw InputError("sampler", fmt::format("expected room for {} values, got {}",
                                            distributions_.size(), out.size()));
  }
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = normal_quantile(uniform_open(seed, sample, static_cast<std::uint32_t>(j)));
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const std::vector<std::size_t>& members = groups_[g].members;
    Eigen::VectorXd e(static_cast<Eigen::Index>(members.size()));
    for (std::size_t k = 0; k < members.size(); ++k) e[static_cast<Eigen::Index>(k)] = out[members[k]];
    const Eigen::VectorXd z = factors_[g] * e;
    for (std::size_t k = 0; k < members.size(); ++k) out[members[k]] = z[static_cast<Eigen::Index>(k)];
  }
  for (std::size_t j = 0; j < out.size(); ++j) out[j] = distributions_[j].value(out[j]);
}

}  // namespace simspace::montecarlo
