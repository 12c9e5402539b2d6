#pragma once
/// Points and polygons on the earth's surface for range-safety zones: flight corridors,
/// keep-out zones and drop zones (docs/range-safety.md, "Zones").
///
/// Geometry is spherical, on the mean earth radius R1 = 6,371,008.8 m: a polygon's edges are
/// great-circle arcs between its vertices, and distances are great-circle distances. A
/// geodetic latitude is used as the spherical latitude; over a zone of a few hundred km this
/// moves an edge by less than 0.2 % of the distance to it (the ratio of the ellipsoid's radii
/// of curvature to R1 stays within 1 - f ... 1 + f, f = 1/298.257), which is far below the
/// dispersion of any impact point.

#include <optional>
#include <string>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/math/types.hpp"

namespace simspace::safety {

/// A point of the earth's surface.
struct GeoPoint {
  double lat_rad = 0.0;  ///< latitude [rad], [-pi/2, pi/2]
  double lon_rad = 0.0;  ///< longitude [rad], east positive
};

/// The unit vector from the earth's centre toward `p` (ECEF axes, spherical).
Vec3 unit_vector(const GeoPoint& p);

/// The point of a unit vector (any length > 0).
GeoPoint geo_point(const Vec3& u);

/// Great-circle distance [m] between two points on the sphere of radius `radius_m`
/// (haversine form: accurate at small and large separations alike).
double great_circle_distance_m(const GeoPoint& a, const GeoPoint& b,
                               double radius_m = constants::k_earth_mean_radius_m);

/// Initial bearing [rad] from `a` toward `b`, clockwise from north, in (-pi, pi].
double initial_bearing_rad(const GeoPoint& a, const GeoPoint& b);

/// The point at great-circle distance `distance_m` from `from` on the initial bearing
/// `bearing_rad` (clockwise from north), on the sphere of radius `radius_m`.
GeoPoint destination(const GeoPoint& from, double bearing_rad, double distance_m,
                     double radius_m = constants::k_earth_mean_radius_m);

/// What is wrong with a list of polygon vertices: the index of the offending vertex and why.
struct PolygonFault {
  std::size_t vertex = 0;
  std::string message;
};

/// A simple polygon on the sphere whose edges are great-circle arcs, given closed (its last
/// vertex repeats the first, as GeoJSON writes rings) with at least three distinct vertices,
/// contained in an open hemisphere.
///
/// Inside test: the gnomonic projection about the polygon's centre (the normalised sum of its
/// vertices' unit vectors) maps great circles to straight lines, so the even-odd ray test in
/// that plane is exact for edges that are arcs. Distance to the boundary: the least
/// great-circle distance to an edge arc, where the distance to the arc a-b is the cross-track
/// angle asin(p . n), n = (a x b) / |a x b|, when p's foot on the great circle falls between a
/// and b, else the distance to the nearer end.
class GeoPolygon {
 public:
  /// Checks `closed_vertices` (see check_polygon) and throws InputError naming the vertex
  /// ("[i]") when they do not make a polygon.
  explicit GeoPolygon(std::vector<GeoPoint> closed_vertices);

  /// The first fault of a vertex list, if any: fewer than 4 entries (3 distinct vertices and
  /// the closing one), a latitude outside [-90, 90] deg or a non-finite coordinate, a ring not
  /// closed, two consecutive vertices that coincide, a polygon not inside a hemisphere, or
  /// two edges that cross (the polygon is not simple).
  static std::optional<PolygonFault> check(const std::vector<GeoPoint>& closed_vertices);

  /// Whether `p` lies inside (points on the boundary count as inside).
  bool contains(const GeoPoint& p) const;
  /// Great-circle distance [m] from `p` to the nearest point of the boundary (R1 sphere).
  double distance_to_boundary_m(const GeoPoint& p) const;
  /// distance_to_boundary_m, positive inside and negative outside.
  double signed_distance_m(const GeoPoint& p) const;

  /// The vertices, closed (the last repeats the first).
  const std::vector<GeoPoint>& vertices() const { return vertices_; }

 private:
  std::vector<GeoPoint> vertices_;
  std::vector<Vec3> units_;  ///< unit vectors of the distinct vertices
  Vec3 centre_;              ///< unit vector of the projection's centre
  Vec3 east_, north_;        ///< the projection plane's axes
};

}  // namespace simspace::safety
