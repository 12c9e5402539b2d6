#pragma once
/// The mission file's `range_safety:` section and the vehicle file's `debris:` keys of stages
/// and items -> safety::RangeSafetyConfig (docs/range-safety.md, docs/mission-format.md,
/// docs/vehicle.md).

#include "simspace/io/config_node.hpp"
#include "simspace/safety/range_safety_config.hpp"

namespace simspace::io {

/// Reads `range_safety:` (absent: enabled = false) and every `debris:` of
/// `vehicle.stages[i]` and `vehicle.items[i]` of the mission tree `root`, marking the keys
/// read. Bad values throw InputError with file, line and key; a key nobody reads is reported
/// by the mission's require_all_used.
safety::RangeSafetyConfig read_range_safety(const ConfigNode& root);

}  // namespace simspace::io
