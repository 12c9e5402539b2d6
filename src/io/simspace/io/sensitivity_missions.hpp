#pragma once
/// The missions a whole-flight sensitivity run (sim/flight_sensitivity.hpp) needs, built
/// through parameter handles: the nominal mission at a design point and, per design key, the
/// mission with that key moved by +step and by -step.

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "simspace/io/mission_parameters.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/flight_sensitivity.hpp"

namespace simspace::io {

struct SensitivityMissions {
  std::unique_ptr<sim::FlightModel> nominal;
  std::vector<std::unique_ptr<sim::FlightModel>> moved;  ///< +step, -step per key
  /// One per key of the handles, pointing into `moved`; a key below phases[k] acts in phase k
  /// only (ParameterModels::only_phase).
  std::vector<sim::ParameterModels> parameters;
};

/// The nominal mission at `values_si` (one per key of `handles`) and the two moved missions
/// of each key (steps_si[i] > 0, SI). InputError as MissionParameters::apply, and for counts
/// that do not match the handles or a step that is not > 0. Leaves `handles` at values_si.
SensitivityMissions sensitivity_missions(MissionParameters& handles,
                                         std::span<const double> values_si,
                                         std::span<const double> steps_si);

/// The same for design values that `build` turns into a mission (a variable may drive several
/// keys); only_phase[i] >= 0 when variable i changes that phase alone, -1 otherwise.
SensitivityMissions sensitivity_missions(
    const std::function<std::shared_ptr<const sim::MissionConfig>(const std::vector<double>&)>&
        build,
    std::span<const double> values_si, std::span<const double> steps_si,
    std::span<const long> only_phase);

}  // namespace simspace::io
