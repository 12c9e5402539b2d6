#pragma once
/// Reference ellipsoids and geodetic <-> earth-centred earth-fixed (ECEF) conversions.
///
/// ECEF: origin at the earth's centre, z along the rotation axis (north), x through latitude 0,
/// longitude 0, y completing a right-handed frame. Geodetic latitude is the angle between the
/// equatorial plane and the ellipsoid normal through the point; altitude is the signed distance
/// from the ellipsoid along that normal (negative inside). Geocentric latitude is the angle
/// between the equatorial plane and the line from the centre (SIMSPACE II eq. 37 uses it, with a
/// spherical earth).

#include "simspace/math/types.hpp"

namespace simspace::math {

/// An oblate ellipsoid of revolution about the ECEF z axis.
struct Ellipsoid {
  double a_m = 0.0;  ///< equatorial radius (semi-major axis) [m], > 0
  double f = 0.0;    ///< flattening (a - b) / a [-], 0 <= f < 1 (0: a sphere)

  /// WGS-84 (NIMA TR8350.2): a = 6378137 m, 1/f = 298.257223563.
  static Ellipsoid wgs84();
  /// A sphere of the given radius [m] (f = 0); throws InputError("ellipsoid.radius_m") if
  /// radius_m is not finite and > 0.
  static Ellipsoid sphere(double radius_m);
  /// An ellipsoid from a and f, checked: throws InputError("ellipsoid.a_m" or "ellipsoid.f")
  /// unless a_m is finite and > 0 and 0 <= f < 1.
  static Ellipsoid from_a_f(double a_m, double f);

  /// Polar radius (semi-minor axis) b = a (1 - f) [m].
  double b_m() const { return a_m * (1.0 - f); }
  /// First eccentricity squared e^2 = f (2 - f) [-].
  double e2() const { return f * (2.0 - f); }
};

/// Geodetic coordinates on an ellipsoid.
struct Geodetic {
  double lat_rad = 0.0;  ///< geodetic latitude [rad], [-pi/2, pi/2], positive north
  double lon_rad = 0.0;  ///< longitude [rad], (-pi, pi], positive east of Greenwich
  double alt_m = 0.0;    ///< altitude above the ellipsoid along its normal [m]
};

/// ECEF position [m] of geodetic coordinates (e.g. Torge & Mueller, Geodesy, eq. 4.24):
/// x = (N + h) cos lat cos lon, y = (N + h) cos lat sin lon, z = (N (1 - e^2) + h) sin lat.
/// Throws InputError("lat_rad") if |lat| > pi/2 or a coordinate is not finite.
Vec3 ecef_from_geodetic(const Geodetic& g, const Ellipsoid& ell);

/// Geodetic coordinates of an ECEF position [m], for any point, including the poles, the
/// equatorial plane and the centre region (inside the evolute, |alt| > ~6300 km below the
/// surface, where several normals pass through a point, the nearest foot point is returned;
/// the centre itself gives lat = +pi/2, alt = -b).
///
/// Method: the foot point on the meridian ellipse is the root t of
/// (a rho / (t + a^2))^2 + (b z / (t + b^2))^2 = 1 on t > -b^2 (D. Eberly, "Distance from a
/// point to an ellipse, an ellipsoid, or a hyperellipsoid", Geometric Tools, 2013), found by a
/// bracketed Newton iteration on a nearly linear transform of that equation; then
/// lat = atan2(z (t + a^2), rho (t + b^2)) and alt = t |(rho / (t + a^2), z / (t + b^2))|, with
/// no cancellation. Accurate to ~1e-15 rad in latitude and ~1e-8 m in altitude from -10 km to
/// 1e8 m. For a sphere (f = 0) the exact spherical formulas are used (its centre gives lat 0).
/// Longitude is 0 on the z axis.
Geodetic geodetic_from_ecef(const Vec3& r_ecef_m, const Ellipsoid& ell);

/// Geodetic coordinates with the sines and cosines of latitude and longitude, as the local
/// frames need them: from the foot point's normal and the position's components, without a
/// trigonometric call (each equal to sin/cos of the angle to rounding).
struct GeodeticFrame {
  Geodetic position;
  double sin_lat = 0.0, cos_lat = 1.0, sin_lon = 0.0, cos_lon = 1.0;
};
/// geodetic_from_ecef with the sines and cosines of GeodeticFrame.
GeodeticFrame geodetic_frame_from_ecef(const Vec3& r_ecef_m, const Ellipsoid& ell);

/// Prime-vertical radius of curvature N = a / sqrt(1 - e^2 sin^2 lat) [m] at geodetic latitude.
double prime_vertical_radius_m(double lat_rad, const Ellipsoid& ell);
/// Meridian radius of curvature M = a (1 - e^2) / (1 - e^2 sin^2 lat)^(3/2) [m].
double meridian_radius_m(double lat_rad, const Ellipsoid& ell);

/// Geocentric latitude [rad] of an ECEF point: atan2(z, sqrt(x^2 + y^2)); 0 at the centre.
double geocentric_latitude_rad(const Vec3& r_ecef_m);
/// Geocentric latitude [rad] of the surface point at a geodetic latitude:
/// tan(lat_c) = (1 - e^2) tan(lat).
double geocentric_latitude_of_surface_rad(double geodetic_lat_rad, const Ellipsoid& ell);
/// Distance from the centre [m] of the surface point at a geodetic latitude:
/// N sqrt(cos^2 lat + (1 - e^2)^2 sin^2 lat).
double surface_radius_m(double geodetic_lat_rad, const Ellipsoid& ell);

}  // namespace simspace::math
