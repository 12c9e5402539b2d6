#include "simspace/io/range_safety_loader.hpp"

#include "simspace/io/input_ranges.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/range_safety_zones_loader.hpp"
#include "simspace/io/table_loader.hpp"

namespace simspace::io {
namespace {

/// One `debris:` map: {reference_area, drag_coefficient | drag: {mach, cd, method,
/// extrapolation}}.
safety::DebrisConfig read_debris(const ConfigNode& node, const std::string& part) {
  if (!node.is_map()) fail_at(node, "expected a map {reference_area, drag_coefficient | drag}");
  safety::DebrisConfig d;
  d.source = node.where().file;
  if (node.has("reference_area")) {
    d.reference_area_m2 = read_in(node, "reference_area", ranges::k_debris_area);
  }
  const ConfigNode* table = node.find("drag");
  const ConfigNode* constant = node.find("drag_coefficient");
  if (table != nullptr && constant != nullptr) {
    fail_at(*table, "give either drag_coefficient or a drag table {mach, cd}, not both");
  }
  if (constant != nullptr) d.drag_coefficient = read_in(*constant, ranges::k_drag_coefficient);
  if (node.has("casualty_area")) {
    d.casualty_area_m2 = read_in(node, "casualty_area", ranges::k_casualty_area);
  }
  if (table != nullptr) {
    d.drag_table = read_table1d(*table, ColumnSpec{"mach", Dim::dimensionless, &ranges::k_mach},
                                ColumnSpec{"cd", Dim::dimensionless, &ranges::k_drag_coefficient},
                                part + ".debris.drag", interp::Extrapolation::clamp);
  }
  return d;
}

/// The `debris:` of every entry of `parts` (a list of stages or items) that has one.
void read_parts_debris(const ConfigNode* parts, safety::RangeSafetyConfig& config) {
  if (parts == nullptr || !parts->is_sequence()) return;
  for (const ConfigNode& p : parts->items()) {
    if (!p.is_map()) continue;
    const ConfigNode* debris = p.find("debris");
    const ConfigNode* name = p.find("name");
    if (debris == nullptr || name == nullptr || !name->is_scalar()) continue;
    config.debris[name->as_string()] = read_debris(*debris, name->as_string());
  }
}

/// `iip: {vacuum: bool, drag: bool}`.
void read_iip(const ConfigNode& node, safety::RangeSafetyConfig& config) {
  if (!node.is_map()) fail_at(node, "expected a map {vacuum: true|false, drag: true|false}");
  config.iip_vacuum = node.get_or<bool>("vacuum", config.iip_vacuum);
  config.iip_drag = node.get_or<bool>("drag", config.iip_drag);
}

}  // namespace

safety::RangeSafetyConfig read_range_safety(const ConfigNode& root) {
  safety::RangeSafetyConfig config;
  if (const ConfigNode* vehicle = root.find("vehicle"); vehicle != nullptr && vehicle->is_map()) {
    read_parts_debris(vehicle->find("stages"), config);
    read_parts_debris(vehicle->find("items"), config);
  }
  const ConfigNode* section = root.find("range_safety");
  if (section == nullptr) return config;
  if (!section->is_map()) {
    fail_at(*section, "expected a map {iip, impacts, footprint, ground_track, corridors, "
                      "keep_out, drop_zones, population, failure}");
  }
  config.enabled = true;
  if (const ConfigNode* iip = section->find("iip")) read_iip(*iip, config);
  config.impacts = section->get_or<bool>("impacts", config.impacts);
  config.footprint = section->get_or<bool>("footprint", config.footprint);
  config.ground_track = section->get_or<bool>("ground_track", config.ground_track);
  read_zones(*section, root, config);
  return config;
}

}  // namespace simspace::io
