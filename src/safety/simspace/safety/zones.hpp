#pragma once
/// Range-safety zones and their check against a flight's instantaneous impact points (IIP) and
/// its parts' impacts (docs/range-safety.md, "Zones"):
///  - a flight corridor, an azimuth band from the launch site or a polygon, that the IIP must
///    stay inside while it is over land (up to a range from the site the user gives);
///  - keep-out zones (towns, neighbouring countries) that the IIP and every impact must stay
///    out of;
///  - drop zones in which a named part must land.
/// Each zone has a margin [m], the signed great-circle distance to its edge on the side that
/// complies (positive: complied with, by that much; negative: violated, by that much), which a
/// problem file can constrain (`range_safety.<zone>.margin`).

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "simspace/safety/geo_polygon.hpp"

namespace simspace::safety {

/// One instant of the IIP trace.
struct TraceSample {
  double t_s = 0.0;
  bool exists = false;  ///< false where the vehicle would not come down (in orbit)
  GeoPoint iip;
};

/// Where a part came down.
struct ImpactSite {
  std::string part;
  double t_s = 0.0;  ///< mission time of the impact
  GeoPoint point;
};

/// A flight corridor: an azimuth band [azimuth_min, azimuth_max] seen from `site` (clockwise
/// from north, narrower than 180 deg), or a polygon. It applies to the IIP samples whose
/// great-circle range from `site` lies in [from_range_m, until_range_m]: beyond the launch
/// area (where the IIP of a vertical rise wanders round the pad, west of it on a rotating
/// earth) and up to where the IIP leaves the land.
struct Corridor {
  std::string name;
  GeoPoint site;
  std::optional<GeoPolygon> polygon;
  double azimuth_min_rad = 0.0;
  double azimuth_max_rad = 0.0;
  double from_range_m = 0.0;
  double until_range_m = std::numeric_limits<double>::infinity();

  /// The signed distance [m] of `p` from the corridor's edge, positive inside. For the band:
  /// the cross-track distance asin(sin s sin d) R from each bounding ray (s the angular range
  /// of p from the site, d its bearing from the ray toward the band's inside), the least of
  /// the two; beyond 90 deg from a ray, the distance to the site.
  double margin_m(const GeoPoint& p) const;
  /// Whether the corridor applies to an IIP at `p` (its range from the site in the interval).
  bool applies_to(const GeoPoint& p) const;
};

/// A zone the IIP and every part's impact must stay out of.
struct KeepOutZone {
  std::string name;
  GeoPolygon polygon;
};

/// A zone in which the part `part` must land.
struct DropZone {
  std::string name;
  std::string part;
  GeoPolygon polygon;
};

/// The zones of a mission.
struct Zones {
  std::vector<Corridor> corridors;
  std::vector<KeepOutZone> keep_out;
  std::vector<DropZone> drop_zones;
  bool empty() const { return corridors.empty() && keep_out.empty() && drop_zones.empty(); }
};

/// One violation: a stretch of the IIP trace (or one impact) on the wrong side of a zone.
struct ZoneViolation {
  std::string zone;
  std::string kind;  ///< "corridor", "keep_out" or "drop_zone"
  std::string what;  ///< "iip" or the part's name
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double worst_m = 0.0;  ///< the most negative margin over the stretch (how far outside) [m]
};

/// The outcome of a zone check.
struct ZoneReport {
  struct Margin {
    std::string zone;
    std::string kind;
    double margin_m = 0.0;  ///< the least margin over what the zone checks; NaN if it checks
                            ///< nothing (a corridor the IIP never enters, a part not dropped)
  };
  std::vector<Margin> margins;  ///< one per zone, in the order corridors, keep-out, drop zones
  std::vector<ZoneViolation> violations;
};

/// Checks `zones` against the IIP `trace` (in time order) and the parts' `impacts`. A drop
/// zone whose part has no impact is a violation with a NaN margin.
ZoneReport check_zones(const Zones& zones, std::span<const TraceSample> trace,
                       std::span<const ImpactSite> impacts);

}  // namespace simspace::safety
