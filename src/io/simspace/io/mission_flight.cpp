#include "simspace/io/mission_flight.hpp"

#include "simspace/sim/flight_model.hpp"

namespace simspace::io {

MissionFlight fly_mission(const MissionBuild& build, sim::RunOptions options) {
  const sim::FlightModel model(build.mission);
  const safety::RangeSafetyConfig& config = build.range_safety;
  options.keep_checkpoints = options.keep_checkpoints || (config.enabled && config.impacts);
  MissionFlight flight;
  flight.result = sim::run_mission(model, options);
  flight.safety = safety::analyse_run(*build.mission, flight.result, config);
  return flight;
}

}  // namespace simspace::io
