#pragma once
/// Covariance ellipses of a pair of outputs (two orbit elements, an impact point's east and
/// north offsets): the regions that hold a given probability of a bivariate normal
/// distribution with the sample's mean and covariance.
///
/// Convention: the "n-sigma" ellipse holds the probability P_n that a 1-D normal variate lies
/// within n standard deviations (P_1 = 0.682689, P_2 = 0.954500, P_3 = 0.997300). For two
/// degrees of freedom the squared Mahalanobis distance d^2 = dx^T C^-1 dx is chi-square with
/// CDF 1 - exp(-d^2 / 2), so the ellipse is d^2 <= k_n = -2 ln(1 - P_n) = 2.2957, 6.1801,
/// 11.8292 (2.2789 is the quantile of P = 0.68 exactly). The ellipses d = n, k = n^2, would
/// hold only 0.3935, 0.8647 and 0.9889.

#include <array>
#include <span>
#include <vector>

#include "simspace/math/types.hpp"

namespace simspace::montecarlo {

/// One probability level of an ellipse.
struct EllipseLevel {
  int sigma = 1;             ///< n
  double probability = 0.0;  ///< P_n
  double chi_square = 0.0;   ///< k_n = -2 ln(1 - P_n)
  double semi_major = 0.0;   ///< sqrt(k_n lambda_1), in the units of the pair
  double semi_minor = 0.0;   ///< sqrt(k_n lambda_2)
  double inside_fraction = 0.0;  ///< the fraction of the samples with d^2 <= k_n
};

/// The ellipses of a sample of pairs.
struct CovarianceEllipse {
  std::size_t count = 0;              ///< pairs with both values finite (at least 3 used)
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();         ///< sample mean
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();   ///< sample covariance (n - 1)
  /// The angle of the major axis from the x axis towards the y axis [rad], in (-pi/2, pi/2]:
  /// theta = atan2(2 c_xy, c_xx - c_yy) / 2.
  double orientation_rad = 0.0;
  std::array<EllipseLevel, 3> levels{};  ///< 1, 2 and 3 sigma

  /// Points on the boundary of `level`, counter-clockwise, the first repeated at the end:
  /// mean + R(theta) (a cos t, b sin t) for `points` values of t over [0, 2 pi].
  std::vector<Eigen::Vector2d> boundary(const EllipseLevel& level, int points) const;
};

/// P_n = erf(n / sqrt 2) and k_n = -2 ln(1 - P_n) for n = 1, 2, 3.
double sigma_probability(int n);
double sigma_chi_square(int n);

/// The ellipses of the pairs (x_i, y_i) where both are finite; a sample of fewer than three
/// such pairs or with a singular covariance gives count 0 and zero axes.
CovarianceEllipse covariance_ellipse(std::span<const double> x, std::span<const double> y);

}  // namespace simspace::montecarlo
