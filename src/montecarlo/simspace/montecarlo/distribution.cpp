#include "simspace/montecarlo/distribution.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "simspace/core/error.hpp"
#include "simspace/montecarlo/normal.hpp"

namespace simspace::montecarlo {
namespace {

/// The standard normal density phi(x).
double normal_pdf(double x) noexcept {
  return std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi);
}

double truncated_value(const Distribution& d, double z) noexcept {
  const double alpha = (d.min - d.mean) / d.sd;
  const double beta = (d.max - d.mean) / d.sd;
  const double u = normal_cdf(z);
  if (alpha > 0.0) {
    const double qa = normal_survival(alpha);
    const double qb = normal_survival(beta);
    return d.mean + d.sd * normal_survival_quantile(qa - u * (qa - qb));
  }
  const double pa = normal_cdf(alpha);
  const double pb = normal_cdf(beta);
  const double x = d.mean + d.sd * normal_quantile(pa + u * (pb - pa));
  return std::fmin(std::fmax(x, d.min), d.max);  // the last ulp of the ends
}

/// Z = Phi(beta) - Phi(alpha) of a truncated normal, and its standardised ends.
struct Truncation {
  double alpha, beta, z;
};

Truncation truncation(const Distribution& d) noexcept {
  const double alpha = (d.min - d.mean) / d.sd;
  const double beta = (d.max - d.mean) / d.sd;
  return {alpha, beta, normal_cdf(beta) - normal_cdf(alpha)};
}

}  // namespace

double Distribution::value(double z) const noexcept {
  switch (kind) {
    case Kind::normal:
      return mean + sd * z;
    case Kind::uniform:
      return min == max ? min : min + (max - min) * normal_cdf(z);
    case Kind::truncated_normal:
      return sd == 0.0 || min == max ? std::fmin(std::fmax(mean, min), max)
                                     : truncated_value(*this, z);
  }
  return mean;
}

double Distribution::expected_mean() const noexcept {
  switch (kind) {
    case Kind::normal:
      return mean;
    case Kind::uniform:
      return 0.5 * (min + max);
    case Kind::truncated_normal: {
      if (sd == 0.0) return mean;
      const Truncation t = truncation(*this);
      return mean + sd * (normal_pdf(t.alpha) - normal_pdf(t.beta)) / t.z;
    }
  }
  return mean;
}

double Distribution::expected_sd() const noexcept {
  switch (kind) {
    case Kind::normal:
      return sd;
    case Kind::uniform:
      return (max - min) / std::sqrt(12.0);
    case Kind::truncated_normal: {
      if (sd == 0.0) return 0.0;
      const Truncation t = truncation(*this);
      const double pa = normal_pdf(t.alpha);
      const double pb = normal_pdf(t.beta);
      const double shift = (pa - pb) / t.z;
      const double spread = (t.alpha * pa - t.beta * pb) / t.z;
      return sd * std::sqrt(1.0 + spread - shift * shift);
    }
  }
  return sd;
}

std::string to_string(Distribution::Kind kind) {
  switch (kind) {
    case Distribution::Kind::normal:
      return "normal";
    case Distribution::Kind::uniform:
      return "uniform";
    case Distribution::Kind::truncated_normal:
      return "truncated_normal";
  }
  return "normal";
}

void check_distribution(const Distribution& d, const std::string& key) {
  if (!std::isfinite(d.mean) || !std::isfinite(d.sd) || !std::isfinite(d.min) ||
      !std::isfinite(d.max)) {
    throw InputError(key, "a distribution's parameters must be finite");
  }
  const bool has_sd = d.kind != Distribution::Kind::uniform;
  const bool has_ends = d.kind != Distribution::Kind::normal;
  if (has_sd && d.sd < 0.0) {
    throw InputError(key, fmt::format("expected a standard deviation >= 0, got {}", d.sd));
  }
  if (has_ends && !(d.min <= d.max)) {
    throw InputError(key, fmt::format("expected min <= max, got min {} and max {}", d.min, d.max));
  }
  if (d.kind == Distribution::Kind::truncated_normal && !(d.min <= d.mean && d.mean <= d.max)) {
    throw InputError(key, fmt::format("the truncation [{}, {}] excludes the mean {}: expected "
                                      "min <= mean <= max",
                                      d.min, d.max, d.mean));
  }
}

}  // namespace simspace::montecarlo
