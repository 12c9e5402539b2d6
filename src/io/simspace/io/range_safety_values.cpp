#include "simspace/io/range_safety_values.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "simspace/core/error.hpp"
#include "simspace/safety/range_safety.hpp"

namespace simspace::io {
namespace {

constexpr std::string_view k_prefix = "range_safety.";
constexpr std::string_view k_margin_suffix = ".margin";
constexpr std::string_view k_casualties = "range_safety.expected_casualties";

constexpr sim::ColumnInfo k_margin_info{"range_safety.<zone>.margin", "m", "m", 1.0,
                                        "a range-safety zone's margin (positive: complied with)"};
constexpr sim::ColumnInfo k_casualties_info{k_casualties, "1", "1", 1.0,
                                            "the flight's expected casualties E_c"};

bool is_margin(std::string_view name) {
  return name.size() > k_prefix.size() + k_margin_suffix.size() &&
         name.substr(name.size() - k_margin_suffix.size()) == k_margin_suffix;
}

/// The zone of a margin's name.
std::string_view zone_of(std::string_view name) {
  return name.substr(k_prefix.size(), name.size() - k_prefix.size() - k_margin_suffix.size());
}

bool has_zone(const safety::Zones& zones, std::string_view name, bool* needs_impacts) {
  for (const auto& c : zones.corridors) {
    if (c.name == name) return true;
  }
  for (const auto& z : zones.keep_out) {
    if (z.name == name) return *needs_impacts = true;
  }
  for (const auto& z : zones.drop_zones) {
    if (z.name == name) return *needs_impacts = true;
  }
  return false;
}

std::string zone_names(const safety::Zones& zones) {
  std::vector<std::string> names;
  for (const auto& c : zones.corridors) names.push_back(c.name);
  for (const auto& z : zones.keep_out) names.push_back(z.name);
  for (const auto& z : zones.drop_zones) names.push_back(z.name);
  return names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

bool is_range_safety_value(std::string_view name) { return name.substr(0, k_prefix.size()) == k_prefix; }

const sim::ColumnInfo& range_safety_value_info(std::string_view name) {
  if (name == k_casualties) return k_casualties_info;
  if (is_range_safety_value(name) && is_margin(name)) return k_margin_info;
  throw InputError(std::string(name),
                   "a range-safety value is range_safety.<zone>.margin or "
                   "range_safety.expected_casualties");
}

void check_range_safety_value(std::string_view name, const safety::RangeSafetyConfig& config) {
  (void)range_safety_value_info(name);
  if (name == k_casualties) {
    if (!config.population) {
      throw InputError(std::string(name), "the mission's range_safety: section has no "
                                          "population grid to compute the casualties with");
    }
    return;
  }
  bool needs_impacts = false;
  if (!has_zone(config.zones, zone_of(name), &needs_impacts)) {
    throw InputError(std::string(name),
                     fmt::format("the mission has no range-safety zone '{}' (its zones: {})",
                                 zone_of(name), zone_names(config.zones)));
  }
}

safety::RangeSafetyConfig config_for_values(const safety::RangeSafetyConfig& config,
                                            const std::vector<std::string>& names) {
  safety::RangeSafetyConfig out = config;
  out.enabled = !names.empty();
  out.iip_vacuum = true;
  out.iip_drag = false;
  out.ground_track = false;
  out.impacts = false;
  out.footprint = false;
  for (const std::string& name : names) {
    bool needs_impacts = name == k_casualties;
    if (name != k_casualties) has_zone(config.zones, zone_of(name), &needs_impacts);
    out.impacts = out.impacts || needs_impacts;
    out.footprint = out.footprint || name == k_casualties;
  }
  if (std::find(names.begin(), names.end(), k_casualties) == names.end()) out.population.reset();
  return out;
}

void add_range_safety_values(const std::vector<std::string>& names,
                             const safety::RangeSafetyConfig& config,
                             const sim::MissionConfig& mission, sim::RunResult& result) {
  if (names.empty()) return;
  const safety::RangeSafetyResult rs = safety::analyse_run(mission, result, config);
  for (const std::string& name : names) {
    double value = std::numeric_limits<double>::quiet_NaN();
    if (name == k_casualties) {
      value = rs.casualties ? rs.casualties->total : value;
    } else {
      for (const auto& m : rs.zones.margins) {
        if (m.zone == zone_of(name)) value = m.margin_m;
      }
    }
    result.derived_values[name] = value;
  }
}

}  // namespace simspace::io
