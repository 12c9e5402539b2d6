/// Flies a mission file through simspace's public API, as a program linking the installed
/// package would: exit 0 when the mission completes into an orbit (perigee above the ground),
/// 1 otherwise. Usage: fly_mission MISSION.yaml

#include <cstdio>
#include <exception>
#include <memory>

#include "simspace/core/version.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fly_mission MISSION.yaml\n");
    return 2;
  }
  try {
    const simspace::sim::FlightModel model(simspace::io::load_mission(argv[1]));
    const simspace::sim::RunResult r = simspace::sim::run_mission(model);
    const double perigee_m =
        r.trajectory.rows.back()[simspace::sim::column_index("perigee_altitude")];
    std::printf("simspace %s: %s, perigee %.3f km\n", simspace::k_version, r.message.c_str(),
                perigee_m / 1000.0);
    return r.status == simspace::sim::RunStatus::completed && perigee_m > 0.0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fly_mission: %s\n", e.what());
    return 1;
  }
}
