#include "simspace/math/geodetic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::math {
namespace {

constexpr double k_eps = std::numeric_limits<double>::epsilon();
/// Newton with bisection fallback: Newton alone needs 2-5 steps; bisection would need ~60 to
/// shrink a 1e15 m^2 bracket to rounding, so 200 is never reached in practice.
constexpr int k_max_foot_iterations = 200;

/// Latitude (>= 0) and altitude of a point (rho >= 0, z >= 0) in the first quadrant of the
/// meridian plane.
struct MeridianFoot {
  double lat_rad;
  double alt_m;
  double cos_lat;  ///< of lat_rad, from the normal's components (no trigonometric call)
  double sin_lat;
};

/// |(u, v)|: the plain square root of the sum of squares where that sum is a normal number
/// (always, for points at planetary distances), std::hypot (several times dearer, for its
/// scaling) where it would underflow or overflow, as for points near the centre.
double norm2(double u, double v) {
  const double sum = u * u + v * v;
  if (sum >= std::numeric_limits<double>::min() && sum <= std::numeric_limits<double>::max())
      [[likely]] {
    return std::sqrt(sum);
  }
  return std::hypot(u, v);
}

/// Foot point on the ellipse rho^2/a^2 + z^2/b^2 = 1 of a point strictly inside the first
/// quadrant (rho > 0, z > 0). Unknown s = t + b^2 > 0, where the foot point is
/// (a^2 rho / (t + a^2), b^2 z / (t + b^2)). The equation S(s) = 1 with
/// S = (a rho / (s + c2))^2 + (b z / s)^2, c2 = a^2 - b^2, is solved as G(s) = S^-1/2 - 1 = 0:
/// G increases with s and is exactly linear for a sphere, so Newton converges in a few steps.
MeridianFoot foot_first_quadrant(double rho, double z, double a, double b) {
  const double b2 = b * b;
  const double c2 = (a - b) * (a + b);
  const double a_rho = a * rho;
  const double b_z = b * z;
  // Bracket: the z term alone reaches 1 at s = b z (so G <= 0 there); at s = |(a rho, b z)|
  // both denominators are at least that, so S <= 1 and G >= 0.
  double lo = b_z;
  double hi = norm2(a_rho, b_z);
  // Start from the altitude along the geocentric ray: the ray meets the ellipse at distance
  // r_e = r a b / |(b rho, a z)|, and t ~ alt * r_e (exact at the poles and on the equator).
  const double r = norm2(rho, z);
  const double r_e = r * a * b / norm2(b * rho, a * z);
  double s = std::clamp((r - r_e) * r_e + b2, lo, hi);
  for (int iter = 0; iter < k_max_foot_iterations; ++iter) {
    const double u0 = a_rho / (s + c2);
    const double u1 = b_z / s;
    const double sum = u0 * u0 + u1 * u1;
    const double root_sum = std::sqrt(sum);
    const double g = 1.0 / root_sum - 1.0;
    if (g == 0.0) break;
    (g < 0.0 ? lo : hi) = s;
    const double dg = (u0 * u0 / (s + c2) + u1 * u1 / s) / (sum * root_sum);
    double next = s - g / dg;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - s) <= 4.0 * k_eps * next;
    s = next;
    if (done) break;
  }
  const double t = s - b2;
  const double n0 = rho / (s + c2);  // ellipse normal at the foot point, scaled: (x0/a^2, x1/b^2)
  const double n1 = z / s;
  const double n = norm2(n0, n1);
  return {std::atan2(n1, n0), t * n, n0 / n, n1 / n};
}

/// Foot point for any rho >= 0, z >= 0, with the axes handled exactly.
MeridianFoot foot_point(double rho, double z, double a, double b) {
  if (rho == 0.0) return {0.5 * constants::k_pi, z - b, 0.0, 1.0};  // the pole is nearest
  if (z == 0.0) {
    const double c2 = (a - b) * (a + b);
    // On the equatorial plane outside the evolute's cusp rho = c2 / a the equator is nearest;
    // inside it, the point x0 = a^2 rho / c2 on the ellipse (upper half chosen).
    if (rho * a >= c2) return {0.0, rho - a, 1.0, 0.0};
    const double x0 = a * a * rho / c2;
    const double x1 = b * std::sqrt(std::max(0.0, 1.0 - (x0 / a) * (x0 / a)));
    const double n0 = x0 / (a * a);
    const double n1 = x1 / (b * b);
    const double n = std::hypot(n0, n1);
    return {std::atan2(n1, n0), -std::hypot(x0 - rho, x1), n0 / n, n1 / n};
  }
  return foot_first_quadrant(rho, z, a, b);
}

void check_ellipsoid(double a_m, double f) {
  if (!(a_m > 0.0) || !std::isfinite(a_m)) {
    throw InputError("ellipsoid.a_m", "expected a finite radius > 0 m, got " + std::to_string(a_m));
  }
  if (!(f >= 0.0 && f < 1.0)) {
    throw InputError("ellipsoid.f", "expected a flattening in [0, 1), got " + std::to_string(f));
  }
}

/// 1 - e^2 sin^2 lat, the square of the W function of geodesy.
double w_squared(double lat_rad, const Ellipsoid& ell) {
  const double s = std::sin(lat_rad);
  return 1.0 - ell.e2() * s * s;
}

}  // namespace

Ellipsoid Ellipsoid::wgs84() {
  return {constants::wgs84::k_a_m, constants::wgs84::k_f};
}

Ellipsoid Ellipsoid::sphere(double radius_m) {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    throw InputError("ellipsoid.radius_m",
                     "expected a finite radius > 0 m, got " + std::to_string(radius_m));
  }
  return {radius_m, 0.0};
}

Ellipsoid Ellipsoid::from_a_f(double a_m, double f) {
  check_ellipsoid(a_m, f);
  return {a_m, f};
}

Vec3 ecef_from_geodetic(const Geodetic& g, const Ellipsoid& ell) {
  if (!(std::abs(g.lat_rad) <= 0.5 * constants::k_pi)) {
    throw InputError("lat_rad", "expected a geodetic latitude in [-pi/2, pi/2] rad, got " +
                                    std::to_string(g.lat_rad));
  }
  if (!std::isfinite(g.lon_rad) || !std::isfinite(g.alt_m)) {
    throw InputError("lon_rad/alt_m", "expected finite longitude and altitude");
  }
  const double sin_lat = std::sin(g.lat_rad);
  const double cos_lat = std::cos(g.lat_rad);
  const double n = prime_vertical_radius_m(g.lat_rad, ell);
  const double horizontal = (n + g.alt_m) * cos_lat;
  return {horizontal * std::cos(g.lon_rad), horizontal * std::sin(g.lon_rad),
          (n * (1.0 - ell.e2()) + g.alt_m) * sin_lat};
}

Geodetic geodetic_from_ecef(const Vec3& r_ecef_m, const Ellipsoid& ell) {
  return geodetic_frame_from_ecef(r_ecef_m, ell).position;
}

GeodeticFrame geodetic_frame_from_ecef(const Vec3& r_ecef_m, const Ellipsoid& ell) {
  const double rho = std::hypot(r_ecef_m.x(), r_ecef_m.y());
  double lon = (rho > 0.0) ? std::atan2(r_ecef_m.y(), r_ecef_m.x()) : 0.0;
  if (lon == -constants::k_pi) lon = constants::k_pi;  // keep (-pi, pi]
  GeodeticFrame out;
  out.cos_lon = rho > 0.0 ? r_ecef_m.x() / rho : 1.0;
  out.sin_lon = rho > 0.0 ? r_ecef_m.y() / rho : 0.0;
  const double z = r_ecef_m.z();
  if (ell.f == 0.0) {
    const double r = std::hypot(rho, z);
    out.position = {std::atan2(z, rho), lon, r - ell.a_m};
    out.cos_lat = r > 0.0 ? rho / r : 1.0;
    out.sin_lat = r > 0.0 ? z / r : 0.0;
    return out;
  }
  const MeridianFoot foot = foot_point(rho, std::abs(z), ell.a_m, ell.b_m());
  out.position = {std::copysign(foot.lat_rad, z), lon, foot.alt_m};
  out.cos_lat = foot.cos_lat;
  out.sin_lat = std::copysign(foot.sin_lat, z);
  return out;
}

double prime_vertical_radius_m(double lat_rad, const Ellipsoid& ell) {
  return ell.a_m / std::sqrt(w_squared(lat_rad, ell));
}

double meridian_radius_m(double lat_rad, const Ellipsoid& ell) {
  const double w2 = w_squared(lat_rad, ell);
  return ell.a_m * (1.0 - ell.e2()) / (w2 * std::sqrt(w2));
}

double geocentric_latitude_rad(const Vec3& r_ecef_m) {
  return std::atan2(r_ecef_m.z(), std::hypot(r_ecef_m.x(), r_ecef_m.y()));
}

double geocentric_latitude_of_surface_rad(double geodetic_lat_rad, const Ellipsoid& ell) {
  // Written with sin/cos rather than tan so that +-pi/2 maps to +-pi/2.
  return std::atan2((1.0 - ell.e2()) * std::sin(geodetic_lat_rad), std::cos(geodetic_lat_rad));
}

double surface_radius_m(double geodetic_lat_rad, const Ellipsoid& ell) {
  const double n = prime_vertical_radius_m(geodetic_lat_rad, ell);
  const double c = std::cos(geodetic_lat_rad);
  const double s = (1.0 - ell.e2()) * std::sin(geodetic_lat_rad);
  return n * std::hypot(c, s);
}

}  // namespace simspace::math
