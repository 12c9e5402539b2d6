#pragma once
/// The standard normal distribution's CDF, survival function and quantile, to full double
/// precision: what the sampler maps uniform draws and normal scores through.

namespace simspace::montecarlo {

/// Phi(z) = erfc(-z / sqrt 2) / 2, the standard normal CDF.
double normal_cdf(double z) noexcept;

/// Q(z) = 1 - Phi(z) = erfc(z / sqrt 2) / 2, computed without the cancellation of 1 - Phi.
double normal_survival(double z) noexcept;

/// Phi^-1(p) for p in (0, 1): Acklam's rational approximation (relative error 1.15e-9; P. J.
/// Acklam, "An algorithm for computing the inverse normal cumulative distribution function",
/// 2003) refined by one Halley step on Phi(x) - p with e = Phi(x) - p,
/// u = e sqrt(2 pi) exp(x^2 / 2), x <- x - u / (1 + x u / 2), which brings it to a few ulp.
/// NaN outside (0, 1).
double normal_quantile(double p) noexcept;

/// Q^-1(q) = -Phi^-1(q) for q in (0, 1), exact in the upper tail where 1 - q is not.
double normal_survival_quantile(double q) noexcept;

}  // namespace simspace::montecarlo
