/// Cost of the range-safety pass over a flown trajectory: the vacuum instantaneous impact point
/// (IIP) of every row of the SLV-3 example's 3-DOF run (examples/slv3/mission.yaml: J2 gravity,
/// US76, WGS-84, rotating earth), the drag-included IIP of every row, and the ballistic flights
/// of the jettisoned parts with their footprints. The run is flown once before the timed loops;
/// the items processed are trajectory rows (or parts), so Google Benchmark reports the time per
/// row as 1 / items_per_second.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/safety/range_safety.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"

namespace {

namespace io = simspace::io;
namespace safety = simspace::safety;
namespace sim = simspace::sim;

/// The SLV-3 example flown in 3-DOF, with its checkpoints (for the parts' separation states).
struct FlownSlv3 {
  io::MissionBuild build;
  sim::RunResult result;
};

const FlownSlv3& slv3() {
  static const FlownSlv3 flown = [] {
    const auto file = std::filesystem::path(SIMSPACE_SOURCE_DIR) / "examples/slv3/mission.yaml";
    const std::string dof[] = {"simulation.dof=3"};
    FlownSlv3 f{io::build_mission_parts(io::load_config(file, dof)), {}};
    sim::RunOptions options;
    options.keep_checkpoints = true;
    f.result = sim::run_mission(sim::FlightModel(f.build.mission), options);
    return f;
  }();
  return flown;
}

safety::ImpactPredictor predictor_of(const sim::MissionConfig& m) {
  return safety::ImpactPredictor(safety::ballistic_environment(m.environment), m.launch.site);
}

void BM_VacuumIipPerRowSlv3(benchmark::State& state) {
  const FlownSlv3& f = slv3();
  const safety::ImpactPredictor predictor = predictor_of(*f.build.mission);
  for (auto _ : state) {
    auto trace = safety::vacuum_iip_trace(predictor, *f.build.mission, f.result.trajectory);
    benchmark::DoNotOptimize(trace);
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(f.result.trajectory.rows.size()));
}
BENCHMARK(BM_VacuumIipPerRowSlv3)->Unit(benchmark::kMicrosecond);

/// The vacuum flights alone (fly_to_ground from every row that can come down, each starting
/// with the step the previous one accepted first), reporting the acceleration evaluations and
/// steps per row.
void BM_VacuumFlightsPerRowSlv3(benchmark::State& state) {
  const FlownSlv3& f = slv3();
  const sim::MissionConfig& m = *f.build.mission;
  const safety::ImpactPredictor predictor = predictor_of(m);
  std::vector<safety::BallisticState> starts;
  for (const auto& row : f.result.trajectory.rows) {
    const safety::BallisticState s = safety::row_state(m, row);
    double period_s = 0.0;
    if (!predictor.cannot_impact(s, period_s)) starts.push_back(s);
  }
  long evaluations = 0, steps = 0;
  for (auto _ : state) {
    evaluations = steps = 0;
    safety::BallisticOptions options = predictor.options();
    for (const auto& s : starts) {
      const auto end = safety::fly_to_ground(predictor.environment(), s, 0.0, nullptr, options);
      options.first_step_s = end.first_step_s;  // as vacuum_iip_trace passes it on
      evaluations += end.evaluations;
      steps += end.steps;
      benchmark::DoNotOptimize(end);
    }
  }
  const double n = static_cast<double>(starts.size());
  state.counters["evaluations_per_row"] = static_cast<double>(evaluations) / n;
  state.counters["steps_per_row"] = static_cast<double>(steps) / n;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(starts.size()));
}
BENCHMARK(BM_VacuumFlightsPerRowSlv3)->Unit(benchmark::kMicrosecond);

void BM_DragIipPerRowSlv3(benchmark::State& state) {
  const FlownSlv3& f = slv3();
  const safety::ImpactPredictor predictor = predictor_of(*f.build.mission);
  for (auto _ : state) {
    auto trace = safety::drag_iip_trace(predictor, *f.build.mission, f.result.trajectory);
    benchmark::DoNotOptimize(trace);
  }
  state.SetItemsProcessed(state.iterations() *
                          static_cast<std::int64_t>(f.result.trajectory.rows.size()));
}
BENCHMARK(BM_DragIipPerRowSlv3)->Unit(benchmark::kMicrosecond);

void BM_JettisonedPartsWithFootprintSlv3(benchmark::State& state) {
  const FlownSlv3& f = slv3();
  const safety::ImpactPredictor predictor = predictor_of(*f.build.mission);
  std::size_t parts = 0;
  for (auto _ : state) {
    auto impacts =
        safety::fly_jettisoned_parts(predictor, *f.build.mission, f.result, f.build.range_safety);
    parts = impacts.size();
    benchmark::DoNotOptimize(impacts);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(parts));
}
BENCHMARK(BM_JettisonedPartsWithFootprintSlv3)->Unit(benchmark::kMicrosecond);

}  // namespace
