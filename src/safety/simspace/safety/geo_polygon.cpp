#include "simspace/safety/geo_polygon.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::safety {
namespace {

constexpr double k_radius_m = constants::k_earth_mean_radius_m;
/// Two vertices closer than this angle [rad] (6 mm on the earth) are the same point.
constexpr double k_same_point_rad = 1e-9;
/// Every vertex must be this far inside the projection centre's hemisphere (cos of 89.9 deg).
constexpr double k_min_centre_cosine = 1.7e-3;

/// The angle [rad] between two unit vectors, accurate at every separation.
double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// The projection plane coordinates of u (gnomonic about `centre`).
Eigen::Vector2d project(const Vec3& u, const Vec3& centre, const Vec3& east, const Vec3& north) {
  const double d = u.dot(centre);
  return {u.dot(east) / d, u.dot(north) / d};
}

/// The unit vector of the polygon's centre: the normalised sum of its distinct vertices.
Vec3 centre_of(const std::vector<Vec3>& units) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& u : units) sum += u;
  return sum.norm() > 0.0 ? Vec3(sum.normalized()) : units.front();
}

/// Whether the plane segments p1-p2 and q1-q2 cross at a point interior to both.
bool segments_cross(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                    const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  const auto orient = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
  const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
  return d1 * d2 < 0.0 && d3 * d4 < 0.0;
}

/// The plane frame (east, north) of the gnomonic projection about `centre`.
std::pair<Vec3, Vec3> plane_axes(const Vec3& centre) {
  Vec3 east = Vec3::UnitZ().cross(centre);
  if (east.norm() < 1e-12) east = Vec3::UnitY();  // a centre at a pole
  east.normalize();
  return {east, centre.cross(east)};
}

std::optional<PolygonFault> check_vertices(const std::vector<GeoPoint>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i].lat_rad) || !std::isfinite(v[i].lon_rad)) {
      return PolygonFault{i, "a vertex's latitude and longitude must be finite"};
    }
    if (std::abs(v[i].lat_rad) > std::numbers::pi / 2) {
      return PolygonFault{i, fmt::format("latitude {:g} deg is outside [-90 deg, 90 deg]",
                                         v[i].lat_rad * 180.0 / std::numbers::pi)};
    }
  }
  if (v.size() >= 2 &&
      angle_between(unit_vector(v.front()), unit_vector(v.back())) > k_same_point_rad) {
    return PolygonFault{v.size() - 1,
                        "the polygon is open: its last vertex must repeat the first (as "
                        "GeoJSON closes a ring)"};
  }
  if (v.size() < 4) {
    return PolygonFault{v.empty() ? 0 : v.size() - 1,
                        fmt::format("a polygon needs at least 3 distinct vertices and the first "
                                    "repeated at the end to close it; got {} points",
                                    v.size())};
  }
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (angle_between(unit_vector(v[i - 1]), unit_vector(v[i])) <= k_same_point_rad) {
      return PolygonFault{i, fmt::format("vertex {} repeats vertex {}: an edge of zero length",
                                         i + 1, i)};
    }
  }
  return std::nullopt;
}

std::optional<PolygonFault> check_shape(const std::vector<GeoPoint>& v) {
  std::vector<Vec3> units;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) units.push_back(unit_vector(v[i]));
  const Vec3 centre = centre_of(units);
  for (std::size_t i = 0; i < units.size(); ++i) {
    if (units[i].dot(centre) < k_min_centre_cosine) {
      return PolygonFault{i, "the polygon is not inside a hemisphere: zones must be smaller "
                             "than half the earth"};
    }
  }
  const std::pair<Vec3, Vec3> axes = plane_axes(centre);
  const Vec3& east = axes.first;
  const Vec3& north = axes.second;
  const std::size_t n = units.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto p = [&](std::size_t k) { return project(units[k % n], centre, east, north); };
      if (segments_cross(p(i), p(i + 1), p(j), p(j + 1))) {
        return PolygonFault{j, fmt::format("edge {}-{} crosses edge {}-{}: the polygon is not "
                                           "simple",
                                           j + 1, j + 2, i + 1, i + 2)};
      }
    }
  }
  return std::nullopt;
}

}  // namespace

Vec3 unit_vector(const GeoPoint& p) {
  const double c = std::cos(p.lat_rad);
  return {c * std::cos(p.lon_rad), c * std::sin(p.lon_rad), std::sin(p.lat_rad)};
}

GeoPoint geo_point(const Vec3& u) {
  return {std::atan2(u.z(), std::hypot(u.x(), u.y())), std::atan2(u.y(), u.x())};
}

double great_circle_distance_m(const GeoPoint& a, const GeoPoint& b, double radius_m) {
  const double s_lat = std::sin(0.5 * (b.lat_rad - a.lat_rad));
  const double s_lon = std::sin(0.5 * (b.lon_rad - a.lon_rad));
  const double h = s_lat * s_lat + std::cos(a.lat_rad) * std::cos(b.lat_rad) * s_lon * s_lon;
  return 2.0 * radius_m * std::asin(std::min(1.0, std::sqrt(h)));
}

double initial_bearing_rad(const GeoPoint& a, const GeoPoint& b) {
  const double d_lon = b.lon_rad - a.lon_rad;
  const double y = std::sin(d_lon) * std::cos(b.lat_rad);
  const double x = std::cos(a.lat_rad) * std::sin(b.lat_rad) -
                   std::sin(a.lat_rad) * std::cos(b.lat_rad) * std::cos(d_lon);
  return std::atan2(y, x);
}

GeoPoint destination(const GeoPoint& from, double bearing_rad, double distance_m,
                     double radius_m) {
  const double d = distance_m / radius_m;
  const double s_lat = std::sin(from.lat_rad) * std::cos(d) +
                       std::cos(from.lat_rad) * std::sin(d) * std::cos(bearing_rad);
  const double lat = std::asin(std::clamp(s_lat, -1.0, 1.0));
  const double lon =
      from.lon_rad + std::atan2(std::sin(bearing_rad) * std::sin(d) * std::cos(from.lat_rad),
                                std::cos(d) - std::sin(from.lat_rad) * s_lat);
  return {lat, std::remainder(lon, 2.0 * std::numbers::pi)};
}

std::optional<PolygonFault> GeoPolygon::check(const std::vector<GeoPoint>& closed_vertices) {
  if (auto fault = check_vertices(closed_vertices)) return fault;
  return check_shape(closed_vertices);
}

GeoPolygon::GeoPolygon(std::vector<GeoPoint> closed_vertices)
    : vertices_(std::move(closed_vertices)) {
  if (const auto fault = check(vertices_)) {
    throw InputError(fmt::format("[{}]", fault->vertex), fault->message);
  }
  for (std::size_t i = 0; i + 1 < vertices_.size(); ++i) units_.push_back(unit_vector(vertices_[i]));
  centre_ = centre_of(units_);
  std::tie(east_, north_) = plane_axes(centre_);
}

bool GeoPolygon::contains(const GeoPoint& p) const {
  const Vec3 u = unit_vector(p);
  if (u.dot(centre_) <= 0.0) return false;
  if (distance_to_boundary_m(p) <= 1e-6) return true;
  const Eigen::Vector2d q = project(u, centre_, east_, north_);
  bool inside = false;
  const std::size_t n = units_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d a = project(units_[i], centre_, east_, north_);
    const Eigen::Vector2d b = project(units_[j], centre_, east_, north_);
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double GeoPolygon::distance_to_boundary_m(const GeoPoint& p) const {
  const Vec3 u = unit_vector(p);
  double least_rad = std::numeric_limits<double>::infinity();
  const std::size_t n = units_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = units_[i];
    const Vec3& b = units_[(i + 1) % n];
    const Vec3 normal = a.cross(b).normalized();
    const double s = u.dot(normal);
    const Vec3 foot = u - s * normal;
    double d_rad;
    if (a.cross(foot).dot(normal) >= 0.0 && foot.cross(b).dot(normal) >= 0.0 &&
        foot.squaredNorm() > 0.0) {
      d_rad = std::asin(std::min(1.0, std::abs(s)));
    } else {
      d_rad = std::min(angle_between(u, a), angle_between(u, b));
    }
    least_rad = std::min(least_rad, d_rad);
  }
  return least_rad * k_radius_m;
}

double GeoPolygon::signed_distance_m(const GeoPoint& p) const {
  const double d = distance_to_boundary_m(p);
  return contains(p) ? d : -d;
}

}  // namespace simspace::safety
