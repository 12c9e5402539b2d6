/// The C++ side of the Python module's overhead (bench/python_flight.py, docs/performance.md):
/// the SLV-3 mission flown as `simspace run` and simspace.Mission.run fly it (io::fly_mission:
/// the run and its range-safety pass), in 6-DOF as the file says and in 3-DOF. The mission is
/// built before the timed loop, as a loaded simspace.Mission is.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_flight.hpp"
#include "simspace/io/mission_loader.hpp"

namespace {

namespace io = simspace::io;

void fly_slv3(benchmark::State& state) {
  const std::filesystem::path file =
      std::filesystem::path(SIMSPACE_SOURCE_DIR) / "examples" / "slv3" / "mission.yaml";
  const std::string dof = "simulation.dof=" + std::string(state.range(0) == 6 ? "6" : "3");
  const io::MissionBuild build = io::build_mission_parts(io::load_config(file, {&dof, 1}));
  for (auto _ : state) {
    const io::MissionFlight flight = io::fly_mission(build);
    benchmark::DoNotOptimize(flight.result.final_time_s);
  }
}

BENCHMARK(fly_slv3)->Arg(6)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
