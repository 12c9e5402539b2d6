#pragma once
/// Writers of the range-safety pass (docs/outputs.md, docs/range-safety.md): the IIP columns
/// of trajectory.csv, impacts.csv, the `impacts` array of summary.json, and the ground track
/// as GeoJSON (RFC 7946) and KML 2.2.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "simspace/safety/range_safety.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::io {

/// A column appended to trajectory.csv: one SI value per row, written in `written_unit`
/// (value / written_unit_si); NaN is written empty.
struct ExtraColumn {
  std::string name;
  std::string written_unit;
  double written_unit_si = 1.0;
  std::vector<double> values_si;
};

/// The IIP columns of `rs`: iip_vacuum_{latitude, longitude [deg], time_of_flight [s],
/// range [m]} and the same for iip_drag_, each only when computed.
std::vector<ExtraColumn> iip_columns(const safety::RangeSafetyResult& rs);

/// impacts.csv: one row per part (part, phase, separation time, impact time, latitude,
/// longitude, impact speed, flight-path angle, range from the launch site, mass, footprint
/// half-widths), units in the header as trajectory.csv; a part that does not land has empty
/// impact cells.
void write_impacts_csv(const safety::RangeSafetyResult& rs, std::ostream& out);

/// The `impacts` array of summary.json (the same fields, units in the key suffixes).
nlohmann::json impacts_json(const safety::RangeSafetyResult& rs);

/// The `range_safety` object of summary.json: each zone's margin [m], the violations (zone,
/// kind, iip or part, first and last time, worst margin) and, with a population grid, the
/// casualty expectation (per part, the failure term, the total and the 1e-4 limit).
nlohmann::json range_safety_json(const safety::RangeSafetyResult& rs);

/// One line per violation and for a casualty expectation above its limit, for stderr; empty
/// when the run complies.
std::vector<std::string> range_safety_findings(const safety::RangeSafetyResult& rs);

/// ground_track.geojson: a FeatureCollection of the ground track (LineString), the vacuum IIP
/// trace (a MultiLineString of the runs of rows where an impact exists) and one Point per
/// landed part, and a Polygon per zone (its kind and margin in the properties), positions
/// [longitude, latitude] in degrees on WGS-84 (RFC 7946 §3.1.1, §4).
nlohmann::json ground_track_geojson(const sim::MissionConfig& mission,
                                    const sim::Trajectory& trajectory,
                                    const safety::RangeSafetyResult& rs);

/// ground_track.kml: the same content as KML 2.2 (Placemarks with a LineString, a
/// MultiGeometry of LineStrings, Points and a Polygon per zone; coordinates "lon,lat,alt" in
/// degrees and metres, clamped to the ground), names escaped as XML text.
void write_ground_track_kml(const sim::MissionConfig& mission, const sim::Trajectory& trajectory,
                            const safety::RangeSafetyResult& rs, std::ostream& out);


}  // namespace simspace::io
