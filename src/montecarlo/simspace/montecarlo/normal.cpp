#include "simspace/montecarlo/normal.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace simspace::montecarlo {
namespace {

constexpr double k_a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
constexpr double k_b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01, -1.328068155288572e+01};
constexpr double k_c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
constexpr double k_d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
/// Below this probability Acklam's tail branch applies.
constexpr double k_p_low = 0.02425;

/// Acklam's approximation for p <= 1/2 (the lower half; the upper is its mirror).
double acklam_lower(double p) noexcept {
  if (p < k_p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((k_c[0] * q + k_c[1]) * q + k_c[2]) * q + k_c[3]) * q + k_c[4]) * q + k_c[5]) /
           ((((k_d[0] * q + k_d[1]) * q + k_d[2]) * q + k_d[3]) * q + 1.0);
  }
  const double q = p - 0.5;
  const double r = q * q;
  return (((((k_a[0] * r + k_a[1]) * r + k_a[2]) * r + k_a[3]) * r + k_a[4]) * r + k_a[5]) * q /
         (((((k_b[0] * r + k_b[1]) * r + k_b[2]) * r + k_b[3]) * r + k_b[4]) * r + 1.0);
}

/// x with Phi(x) = p for p <= 1/2, refined by one Halley step.
double lower_quantile(double p) noexcept {
  const double x = acklam_lower(p);
  const double e = normal_cdf(x) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

}  // namespace

double normal_cdf(double z) noexcept { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double normal_survival(double z) noexcept { return 0.5 * std::erfc(z / std::numbers::sqrt2); }

double normal_quantile(double p) noexcept {
  if (!(p > 0.0 && p < 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return p <= 0.5 ? lower_quantile(p) : -lower_quantile(1.0 - p);
}

double normal_survival_quantile(double q) noexcept {
  if (!(q > 0.0 && q < 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return q <= 0.5 ? -lower_quantile(q) : lower_quantile(1.0 - q);
}

}  // namespace simspace::montecarlo
