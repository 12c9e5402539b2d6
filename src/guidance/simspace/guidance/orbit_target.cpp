#include "simspace/guidance/orbit_target.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "simspace/core/error.hpp"

namespace simspace::guidance {

namespace {

/// InputError ("target") unless 0 < rp <= ra.
void require_apsides(double rp_m, double ra_m) {
  if (!(rp_m > 0.0) || !(ra_m >= rp_m)) {
    throw InputError("target", fmt::format("the apogee radius {:.1f} m must not be below the "
                                           "perigee radius {:.1f} m", ra_m, rp_m));
  }
}

}  // namespace

InsertionTarget insertion_on_orbit(double rp_m, double ra_m, double r_m, double mu_m3_s2) {
  // A relative slack of 1e-12 lets r = rp or r = ra through their own rounding.
  const double slack = 1e-12 * ra_m;
  require_apsides(rp_m, ra_m);
  if (r_m < rp_m - slack || r_m > ra_m + slack) {
    throw InputError("target.insertion_altitude",
                     fmt::format("the insertion radius {:.1f} m lies outside the orbit's "
                                 "[{:.1f}, {:.1f}] m", r_m, rp_m, ra_m));
  }
  const double a = 0.5 * (rp_m + ra_m);
  const double e = (ra_m - rp_m) / (ra_m + rp_m);
  InsertionTarget t;
  t.kind = InsertionTarget::Kind::state;
  t.speed_m_s = std::sqrt(mu_m3_s2 * (2.0 / r_m - 1.0 / a));
  const double h = std::sqrt(mu_m3_s2 * a * (1.0 - e * e));
  t.flight_path_rad = std::acos(std::clamp(h / (r_m * t.speed_m_s), -1.0, 1.0));
  return t;
}

InsertionTarget orbit_target(double rp_m, double ra_m, double mu_m3_s2) {
  require_apsides(rp_m, ra_m);
  InsertionTarget t;
  t.mu_m3_s2 = mu_m3_s2;
  t.energy_j_kg = -mu_m3_s2 / (rp_m + ra_m);
  t.angular_momentum_m2_s = std::sqrt(2.0 * mu_m3_s2 * rp_m * ra_m / (rp_m + ra_m));
  t.kind = ra_m == rp_m ? InsertionTarget::Kind::apsis : InsertionTarget::Kind::orbit;
  return t;
}

namespace {

/// The extreme value of the cubic Hermite interpolant of |r| over one step of length h from
/// (f0, d0) to (f1, d1), values and time derivatives, where its derivative changes sign
/// (an apsis inside the step). Error O(h^4) against the flight's own |r|.
double hermite_extreme(double f0, double d0, double f1, double d1, double h) {
  // f(s) = h00 f0 + h10 h d0 + h01 f1 + h11 h d1, s in [0, 1]; f'(s) = a s^2 + b s + c.
  const double a = 6.0 * f0 + 3.0 * h * d0 - 6.0 * f1 + 3.0 * h * d1;
  const double b = -6.0 * f0 - 4.0 * h * d0 + 6.0 * f1 - 2.0 * h * d1;
  const double c = h * d0;
  double s = 0.5;
  if (std::abs(a) < 1e-12 * (std::abs(b) + std::abs(c))) {
    s = -c / b;
  } else {
    const double disc = std::sqrt(std::max(0.0, b * b - 4.0 * a * c));
    const double s1 = (-b + disc) / (2.0 * a);
    const double s2 = (-b - disc) / (2.0 * a);
    s = (s1 >= 0.0 && s1 <= 1.0) ? s1 : s2;
  }
  s = std::clamp(s, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * f0 + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * f1 +
         (s3 - s2) * h * d1;
}

}  // namespace

std::pair<double, double> flown_apsides(const Vec3& r_m, const Vec3& v_m_s,
                                        const env::Gravity& gravity, double mu_m3_s2,
                                        double step_s) {
  const double r0 = r_m.norm();
  const double energy = 0.5 * v_m_s.squaredNorm() - mu_m3_s2 / r0;
  if (!(energy < 0.0)) return {r0, std::numeric_limits<double>::infinity()};
  const double a = -mu_m3_s2 / (2.0 * energy);
  const double period_s = 2.0 * std::numbers::pi * std::sqrt(a * a * a / mu_m3_s2);
  const int steps = static_cast<int>(std::ceil(period_s / step_s)) + 1;
  const double h = period_s / (steps - 1);
  Vec3 r = r_m;
  Vec3 v = v_m_s;
  double f = r0, d = r.dot(v) / r0;  // |r| and d|r|/dt
  double lo = r0, hi = r0;
  for (int k = 0; k < steps; ++k) {
    // Classical fourth-order Runge-Kutta-Nystrom step of r'' = g(r).
    const Vec3 a1 = gravity.acceleration(r);
    const Vec3 a2 = gravity.acceleration(r + 0.5 * h * v + h * h / 8.0 * a1);
    const Vec3 a3 = gravity.acceleration(r + 0.5 * h * v + h * h / 8.0 * a2);
    const Vec3 a4 = gravity.acceleration(r + h * v + 0.5 * h * h * a3);
    r += h * v + h * h / 6.0 * (a1 + a2 + a3);
    v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    const double f_next = r.norm();
    const double d_next = r.dot(v) / f_next;
    if (d < 0.0 && d_next >= 0.0) lo = std::min(lo, hermite_extreme(f, d, f_next, d_next, h));
    if (d > 0.0 && d_next <= 0.0) hi = std::max(hi, hermite_extreme(f, d, f_next, d_next, h));
    lo = std::min(lo, f_next);
    hi = std::max(hi, f_next);
    f = f_next;
    d = d_next;
  }
  return {lo, hi};
}

Vec3 plane_normal(double inclination_rad, double raan_rad) {
  const double si = std::sin(inclination_rad);
  return {si * std::sin(raan_rad), -si * std::cos(raan_rad), std::cos(inclination_rad)};
}

std::optional<Vec3> plane_through(const Vec3& r_m, const Vec3& v_m_s, double inclination_rad) {
  const Vec3 r = r_m.normalized();
  const double si = std::sin(inclination_rad);
  const double ci = std::cos(inclination_rad);
  constexpr double k_equatorial = 1e-9;
  if (std::abs(si) < k_equatorial) {
    if (std::abs(r.z()) > 1e-6) return std::nullopt;
    return Vec3(0.0, 0.0, ci > 0.0 ? 1.0 : -1.0);
  }
  // n(Omega) . r = si rho sin(Omega - phi) + ci z = 0, rho and phi of r's equatorial part.
  const double rho = std::hypot(r.x(), r.y());
  const double phi = std::atan2(r.y(), r.x());
  const double s = -ci * r.z() / (si * rho);
  if (!(std::abs(s) <= 1.0)) return std::nullopt;
  const Vec3 n1 = plane_normal(inclination_rad, phi + std::asin(s));
  const Vec3 n2 = plane_normal(inclination_rad, phi + std::numbers::pi - std::asin(s));
  const Vec3 h = r_m.cross(v_m_s);
  return h.dot(n1) >= h.dot(n2) ? n1 : n2;
}

}  // namespace simspace::guidance
