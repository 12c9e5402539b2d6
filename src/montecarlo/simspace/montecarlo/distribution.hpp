#pragma once
/// The distribution of one dispersed quantity (an offset from its nominal value, in SI):
/// normal, uniform or truncated normal. Each is a map from a standard normal score z (what the
/// sampler draws, correlated or not) to the variate: x = F^-1(Phi(z)), so a group of
/// correlated dispersions is a Gaussian copula whatever their marginal distributions.

#include <string>

namespace simspace::montecarlo {

/// One dispersion's distribution [SI of the dispersed key].
struct Distribution {
  enum class Kind { normal, uniform, truncated_normal };
  Kind kind = Kind::normal;
  double mean = 0.0;  ///< normal, truncated normal: the untruncated mean mu
  double sd = 0.0;    ///< normal, truncated normal: the untruncated standard deviation sigma >= 0
  double min = 0.0;   ///< uniform, truncated normal: the lower end a
  double max = 0.0;   ///< uniform, truncated normal: the upper end b >= a

  /// The variate of normal score `z`:
  /// - normal: mu + sigma z;
  /// - uniform: a + (b - a) Phi(z);
  /// - truncated normal: mu + sigma Phi^-1(Phi(alpha) + Phi(z) (Phi(beta) - Phi(alpha))),
  ///   alpha = (a - mu) / sigma, beta = (b - mu) / sigma (computed on the survival function
  ///   when alpha > 0, so that a truncation far in the upper tail keeps its precision).
  /// A distribution of zero width (sigma = 0 or a = b) gives its centre for every z.
  double value(double z) const noexcept;

  /// The distribution's own mean and standard deviation (of the truncated distribution for a
  /// truncated normal: Johnson, Kotz, Balakrishnan, Continuous Univariate Distributions vol. 1,
  /// 2nd ed., §10.1, eq. 13.134-13.135), for the checks of sampled moments.
  double expected_mean() const noexcept;
  double expected_sd() const noexcept;
};

/// The name of a distribution kind as campaign files write it ("normal", "uniform",
/// "truncated_normal").
std::string to_string(Distribution::Kind kind);

/// Throws InputError (key `key`) unless the distribution is well formed: finite parameters,
/// sd >= 0, min <= max, and a truncated normal's interval [a, b] containing its mean (a
/// truncation that excludes the mean is almost always a sign error in the file).
void check_distribution(const Distribution& d, const std::string& key);

}  // namespace simspace::montecarlo
