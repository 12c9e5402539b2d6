#pragma once
/// Range-safety values an optimisation problem can constrain or optimise (docs/optimization.md,
/// docs/range-safety.md): `range_safety.<zone>.margin` [m], a zone's margin (positive: complied
/// with), and `range_safety.expected_casualties` [-], the flight's E_c. Each is computed after a
/// run by the range-safety pass and handed to the optimiser as a derived value of the run
/// (sim::RunResult::derived_values).

#include <string>
#include <string_view>
#include <vector>

#include "simspace/safety/range_safety_config.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::io {

/// Whether `name` is a range-safety value's name (starts with "range_safety.").
bool is_range_safety_value(std::string_view name);

/// The column description of a range-safety value (its SI and written unit): metres for a
/// margin, 1 for the expected casualties. InputError for a name of neither form.
const sim::ColumnInfo& range_safety_value_info(std::string_view name);

/// Throws InputError (key `name`) unless `config` can compute `name`: a zone of that name for
/// a margin, a population grid for the expected casualties.
void check_range_safety_value(std::string_view name, const safety::RangeSafetyConfig& config);

/// The pass an optimiser's run needs for `names`: the vacuum IIP (the zones read it), the
/// parts' impacts when a keep-out or drop zone or the casualties need them, their footprints
/// only for the casualties; no drag IIP, no files.
safety::RangeSafetyConfig config_for_values(const safety::RangeSafetyConfig& config,
                                            const std::vector<std::string>& names);

/// Computes `names` on the finished run `result` of `mission` with the pass `config`
/// (config_for_values) into result.derived_values. A margin NaN (a zone that checks nothing)
/// is stored as NaN.
void add_range_safety_values(const std::vector<std::string>& names,
                             const safety::RangeSafetyConfig& config,
                             const sim::MissionConfig& mission, sim::RunResult& result);

}  // namespace simspace::io
