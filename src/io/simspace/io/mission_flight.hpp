#pragma once
/// A mission flown as `simspace run` flies it, for every front end (the program, the Python
/// module): the run, then its range-safety pass when the mission asks for one.

#include "simspace/io/mission_loader.hpp"
#include "simspace/safety/range_safety.hpp"
#include "simspace/sim/run.hpp"

namespace simspace::io {

/// A run and its range-safety pass (empty when the mission's `range_safety:` is off).
struct MissionFlight {
  sim::RunResult result;
  safety::RangeSafetyResult safety;
};

/// Flies `build`'s mission with `options` (keeping the phase checkpoints the range-safety pass
/// flies jettisoned parts from, when it needs them), then analyses it (safety::analyse_run).
MissionFlight fly_mission(const MissionBuild& build, sim::RunOptions options = {});

}  // namespace simspace::io
