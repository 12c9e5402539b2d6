#include "simspace/io/range_safety_zones_loader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

#include "simspace/io/input_ranges.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/table_loader.hpp"

namespace simspace::io {
namespace {

constexpr ColumnSpec k_lat_column{"latitude", Dim::angle, &ranges::k_latitude};
constexpr ColumnSpec k_lon_column{"longitude", Dim::angle, &ranges::k_longitude};

/// A polygon's vertices as written, with where each was written.
struct WrittenRing {
  std::vector<safety::GeoPoint> vertices;
  std::vector<SourceLocation> where;
};

/// `[[lat, lon], ...]` or a table `{latitude: [...], longitude: [...]}` / `{file: x.csv}`.
WrittenRing read_ring(const ConfigNode& node) {
  WrittenRing ring;
  if (node.is_map()) {
    const ColumnSpec specs[] = {k_lat_column, k_lon_column};
    const std::vector<Column> cols = read_columns(node, specs);
    for (std::size_t i = 0; i < cols[0].values_si.size(); ++i) {
      ring.vertices.push_back({cols[0].values_si[i], cols[1].values_si[i]});
      ring.where.push_back(cols[0].where[i]);
    }
    return ring;
  }
  if (!node.is_sequence()) {
    fail_at(node, "expected a polygon: a list of [latitude, longitude] pairs, or a table "
                  "{latitude, longitude} or {file: polygon.csv}");
  }
  for (const ConfigNode& pair : node.items()) {
    if (!pair.is_sequence() || pair.size() != 2) {
      fail_at(pair, "expected a vertex [latitude, longitude], e.g. [13.7 deg, 80.2 deg]");
    }
    ring.vertices.push_back({read_in(pair.element(0), ranges::k_latitude),
                             read_in(pair.element(1), ranges::k_longitude)});
    ring.where.push_back(pair.where());
  }
  return ring;
}

/// The polygon at `parent.polygon`, its faults reported at the offending vertex.
safety::GeoPolygon read_polygon(const ConfigNode& parent) {
  const ConfigNode& node = parent.at("polygon", "a list of [latitude, longitude] pairs");
  WrittenRing ring = read_ring(node);
  if (const auto fault = safety::GeoPolygon::check(ring.vertices)) {
    const SourceLocation at =
        fault->vertex < ring.where.size() ? ring.where[fault->vertex] : node.where();
    throw InputError(at, fault->message);
  }
  return safety::GeoPolygon(std::move(ring.vertices));
}

safety::GeoPoint read_site(const ConfigNode& node) {
  return {read_in(node, "latitude", ranges::k_latitude),
          read_in(node, "longitude", ranges::k_longitude)};
}

/// The zone's `name`, unique among all zones.
std::string read_zone_name(const ConfigNode& zone, std::set<std::string>& names) {
  if (!zone.is_map()) fail_at(zone, "expected a zone: a map with a name");
  const ConfigNode& name = zone.at("name", "the zone's name");
  const std::string text = name.as_string();
  if (!names.insert(text).second) fail_at(name, fmt::format("a second zone named '{}'", text));
  return text;
}

safety::Corridor read_corridor(const ConfigNode& c, const ConfigNode& root,
                               std::set<std::string>& names) {
  safety::Corridor out;
  out.name = read_zone_name(c, names);
  const ConfigNode* site = c.find("site");
  out.site = read_site(site != nullptr ? *site : root.at("launch").at("site"));
  const ConfigNode* band = c.find("azimuth");
  if ((band != nullptr) == c.has("polygon")) {
    fail_at(c, "a corridor is either an azimuth band {min, max} or a polygon: give one");
  }
  if (band != nullptr) {
    out.azimuth_min_rad = read_in(*band, "min", ranges::k_azimuth);
    out.azimuth_max_rad = read_in(*band, "max", ranges::k_azimuth);
    const double width = std::remainder(out.azimuth_max_rad - out.azimuth_min_rad, 2.0 * std::numbers::pi);
    if (!(width > 0.0 && width < std::numbers::pi)) {
      fail_at(band->at("max"), "an azimuth band runs clockwise from min to max and is narrower "
                               "than 180 deg");
    }
  } else {
    out.polygon = read_polygon(c);
  }
  out.from_range_m = read_in_or(c, "from_range", ranges::k_zone_range, 0.0);
  out.until_range_m = read_in_or(c, "until_range", ranges::k_zone_range, out.until_range_m);
  if (!(out.until_range_m > out.from_range_m)) {
    fail_at(c.has("until_range") ? c.at("until_range") : c.at("from_range"),
            "until_range must be larger than from_range");
  }
  return out;
}

/// The names of the vehicle's stages and items.
std::set<std::string> part_names(const ConfigNode& root) {
  std::set<std::string> out;
  const ConfigNode& vehicle = root.at("vehicle");
  for (const char* list : {"stages", "items"}) {
    const ConfigNode* parts = vehicle.find(list);
    for (std::size_t i = 0; parts != nullptr && i < parts->size(); ++i) {
      if (const ConfigNode* n = parts->element(i).find("name")) out.insert(n->as_string());
    }
  }
  return out;
}

safety::DropZone read_drop_zone(const ConfigNode& z, const std::set<std::string>& parts,
                                std::set<std::string>& names) {
  safety::DropZone out{read_zone_name(z, names), "", read_polygon(z)};
  const ConfigNode& part = z.at("part", "the stage or item that must land in the zone");
  out.part = part.as_string();
  if (parts.count(out.part) == 0) {
    fail_at(part, fmt::format("no stage or item is called '{}' (the vehicle has: {})", out.part,
                              fmt::join(parts, ", ")));
  }
  return out;
}

const ConfigNode* list_at(const ConfigNode& section, std::string_view key) {
  const ConfigNode* list = section.find(key);
  if (list != nullptr && !list->is_sequence()) fail_at(*list, "expected a list of zones");
  return list;
}

void read_zone_lists(const ConfigNode& section, const ConfigNode& root, safety::Zones& zones) {
  std::set<std::string> names;
  if (const ConfigNode* list = list_at(section, "corridors")) {
    for (const ConfigNode& c : list->items()) zones.corridors.push_back(read_corridor(c, root, names));
  }
  if (const ConfigNode* list = list_at(section, "keep_out")) {
    for (const ConfigNode& z : list->items()) {
      std::string name = read_zone_name(z, names);
      zones.keep_out.push_back({std::move(name), read_polygon(z)});
    }
  }
  if (const ConfigNode* list = list_at(section, "drop_zones")) {
    const std::set<std::string> parts = part_names(root);
    for (const ConfigNode& z : list->items()) zones.drop_zones.push_back(read_drop_zone(z, parts, names));
  }
}

/// `population: {file: grid.csv}` (or inline columns): latitude, longitude, density.
safety::PopulationGrid read_population(const ConfigNode& node) {
  const ColumnSpec specs[] = {k_lat_column, k_lon_column,
                              {"density", Dim::dimensionless / Dim::area,
                               &ranges::k_population_density}};
  const std::vector<Column> cols = read_columns(node, specs);
  std::vector<safety::PopulationPoint> points;
  for (std::size_t i = 0; i < cols[0].values_si.size(); ++i) {
    points.push_back({{cols[0].values_si[i], cols[1].values_si[i]}, cols[2].values_si[i]});
  }
  if (const auto fault = safety::PopulationGrid::check(points)) {
    const ConfigNode* file = node.find("file");
    const SourceLocation at = fault->point < points.size() ? cols[0].where[fault->point]
                              : file != nullptr            ? file->where()
                                                           : node.where();
    throw InputError(at, fault->message);
  }
  return safety::PopulationGrid(points);
}

/// `failure: {probability, debris_area | casualty_area, sigma}`.
safety::FailureModel read_failure(const ConfigNode& node) {
  if (!node.is_map()) fail_at(node, "expected a map {probability, debris_area, sigma}");
  safety::FailureModel f;
  f.probability = read_in(node, "probability", ranges::k_probability);
  if (node.has("debris_area") == node.has("casualty_area")) {
    fail_at(node, "give the vehicle's debris either as debris_area (its projected area) or as "
                  "casualty_area, one of the two");
  }
  f.casualty_area_m2 =
      node.has("casualty_area")
          ? read_in(node, "casualty_area", ranges::k_casualty_area)
          : safety::casualty_area_m2(read_in(node, "debris_area", ranges::k_debris_area));
  f.sigma_m = read_in_or(node, "sigma", ranges::k_dispersion_sigma, 0.0);
  return f;
}

}  // namespace

void read_zones(const ConfigNode& section, const ConfigNode& root,
                safety::RangeSafetyConfig& config) {
  read_zone_lists(section, root, config.zones);
  if (const ConfigNode* p = section.find("population")) config.population = read_population(*p);
  if (const ConfigNode* f = section.find("failure")) {
    if (!section.has("population")) {
      fail_at(*f, "the failure term of the casualty expectation needs a population grid "
                  "(range_safety.population)");
    }
    config.failure = read_failure(*f);
  }
  config.footprint_sigmas =
      read_in_or(section, "footprint_sigmas", ranges::k_footprint_sigmas, config.footprint_sigmas);
}

}  // namespace simspace::io
