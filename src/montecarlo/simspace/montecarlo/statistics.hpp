#pragma once
/// Sample statistics of a campaign's outputs: moments, order statistics and the confidence
/// interval of a proportion. Every result is a function of the values in the order given (the
/// caller gives them by sample index), so that it is bit for bit the same however the samples
/// were flown.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace simspace::montecarlo {

/// The percentiles every summary reports [%]: the 1-D probabilities below -3, -2, 0, 2 and 3
/// standard deviations of a normal distribution (0.135, 2.275, 50, 97.725, 99.865).
inline constexpr std::array<double, 5> k_percentiles = {
    0.13498980316300946, 2.2750131948179209, 50.0, 97.724986805182079, 99.86501019683699};
/// Their labels in outputs, as the percentiles are usually quoted.
inline constexpr std::array<const char*, 5> k_percentile_labels = {"0.135", "2.275", "50",
                                                                   "97.725", "99.865"};

/// The summary of one output over the samples where it is finite.
struct Summary {
  std::size_t count = 0;  ///< finite values
  double mean = 0.0;      ///< (1/n) sum x_i, summed in the order given
  double sd = 0.0;        ///< sqrt(sum (x_i - mean)^2 / (n - 1)) (0 for n = 1)
  double min = 0.0;
  double max = 0.0;
  std::array<double, k_percentiles.size()> percentiles{};  ///< at k_percentiles
};

/// The p-th percentile (p in [0, 100]) of `sorted` (ascending, not empty) by linear
/// interpolation between order statistics (Hyndman and Fan 1996, definition 7, the default of
/// R and NumPy): h = (n - 1) p / 100, x_(floor h) + (h - floor h) (x_(floor h + 1) - x_(floor h)).
double percentile(std::span<const double> sorted, double p);

/// The summary of the finite values among `values` (NaN and infinities are left out and not
/// counted). An empty summary (count 0) holds NaN.
Summary summarise(std::span<const double> values);

/// The sample covariance sum (x_i - mx)(y_i - my) / (n - 1) of paired values (n >= 2).
double covariance(std::span<const double> x, std::span<const double> y, double mean_x,
                  double mean_y);

/// A two-sided confidence interval [lower, upper] of a proportion.
struct Interval {
  double lower = 0.0;
  double upper = 1.0;
};

/// The Wilson score interval of k successes in n trials at normal quantile z (1.96 for 95 %):
/// (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), p = k / n (E. B. Wilson, "Probable
/// inference, the law of succession, and statistical inference", JASA 22, 1927). Unlike the
/// normal approximation it stays inside [0, 1] and is not empty at k = 0: the bound that a
/// campaign without a single violation still leaves. n = 0 gives [0, 1].
Interval wilson_interval(std::size_t k, std::size_t n, double z);

}  // namespace simspace::montecarlo
