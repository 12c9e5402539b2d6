#include "simspace/montecarlo/ellipse.hpp"

#include <cmath>
#include <numbers>

#include "simspace/montecarlo/statistics.hpp"

namespace simspace::montecarlo {

double sigma_probability(int n) { return std::erf(n / std::numbers::sqrt2); }

double sigma_chi_square(int n) { return -2.0 * std::log1p(-sigma_probability(n)); }

std::vector<Eigen::Vector2d> CovarianceEllipse::boundary(const EllipseLevel& level,
                                                         int points) const {
  std::vector<Eigen::Vector2d> out;
  const double c = std::cos(orientation_rad);
  const double s = std::sin(orientation_rad);
  for (int k = 0; k <= points; ++k) {
    const double t = 2.0 * std::numbers::pi * (k % points) / points;
    const double a = level.semi_major * std::cos(t);
    const double b = level.semi_minor * std::sin(t);
    out.push_back(mean + Eigen::Vector2d(c * a - s * b, s * a + c * b));
  }
  return out;
}

CovarianceEllipse covariance_ellipse(std::span<const double> x, std::span<const double> y) {
  std::vector<double> xs;
  std::vector<double> ys;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  }
  CovarianceEllipse e;
  for (int n = 1; n <= 3; ++n) {
    EllipseLevel& l = e.levels[static_cast<std::size_t>(n - 1)];
    l.sigma = n;
    l.probability = sigma_probability(n);
    l.chi_square = sigma_chi_square(n);
  }
  if (xs.size() < 3) return e;
  const Summary sx = summarise(xs);
  const Summary sy = summarise(ys);
  e.mean = {sx.mean, sy.mean};
  const double cxy = covariance(xs, ys, sx.mean, sy.mean);
  e.covariance << sx.sd * sx.sd, cxy, cxy, sy.sd * sy.sd;
  const double det = e.covariance.determinant();
  if (!(det > 0.0)) return e;
  e.count = xs.size();
  const double half_trace = 0.5 * (e.covariance(0, 0) + e.covariance(1, 1));
  const double half_diff = 0.5 * (e.covariance(0, 0) - e.covariance(1, 1));
  const double root = std::hypot(half_diff, cxy);
  const double lambda1 = half_trace + root;
  const double lambda2 = std::max(half_trace - root, 0.0);
  e.orientation_rad = 0.5 * std::atan2(2.0 * cxy, e.covariance(0, 0) - e.covariance(1, 1));
  const Eigen::Matrix2d inverse = e.covariance.inverse();
  std::vector<double> d2(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const Eigen::Vector2d dx(xs[i] - e.mean.x(), ys[i] - e.mean.y());
    d2[i] = dx.dot(inverse * dx);
  }
  for (EllipseLevel& l : e.levels) {
    l.semi_major = std::sqrt(l.chi_square * lambda1);
    l.semi_minor = std::sqrt(l.chi_square * lambda2);
    std::size_t inside = 0;
    for (double d : d2) inside += d <= l.chi_square ? 1 : 0;
    l.inside_fraction = static_cast<double>(inside) / static_cast<double>(xs.size());
  }
  return e;
}

}  // namespace simspace::montecarlo
