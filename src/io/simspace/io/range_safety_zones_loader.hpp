#pragma once
/// The zones, population grid and failure model of the mission file's `range_safety:` section
/// -> safety::RangeSafetyConfig (docs/range-safety.md, "Zones" and "Casualty expectation").

#include "simspace/io/config_node.hpp"
#include "simspace/safety/range_safety_config.hpp"

namespace simspace::io {

/// Reads `corridors`, `keep_out`, `drop_zones`, `population`, `failure` and
/// `footprint_sigmas` of `section` (the `range_safety:` map of the mission tree `root`) into
/// `config`. A corridor's site defaults to `launch.site`; a drop zone's part must be a stage or
/// item of the vehicle. Every bad value or polygon is an InputError at its file, line and key
/// (the offending vertex or grid row where there is one).
void read_zones(const ConfigNode& section, const ConfigNode& root,
                safety::RangeSafetyConfig& config);

}  // namespace simspace::io
