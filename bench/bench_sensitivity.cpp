/// The cost of a flight's derivatives: one whole-flight sensitivity run (sim/flight_sensitivity.
/// hpp) against the forward differences it replaces (n + 1 runs), on the SLV-3 mission of the
/// optimisation example (3-DOF, rk4 0.5 s, coast 5 s) with its six design variables. Counter
/// `runs_equivalent`: the sensitivity run's time over one plain run's.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_parameters.hpp"
#include "simspace/io/sensitivity_missions.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/flight_sensitivity.hpp"
#include "simspace/sim/run.hpp"

namespace {

namespace io = simspace::io;
namespace sim = simspace::sim;

struct Slv3 {
  std::unique_ptr<io::MissionParameters> parameters;
  io::SensitivityMissions missions;
};

Slv3 slv3() {
  const std::vector<std::string> keys = {
      "vehicle.items[0].mass", "phases[1].guidance.pitch_kick.angle",
      "phases[5].guidance.pitch_rate.rate", "phases[7].guidance.pitch_rate.rate",
      "phases[8].guidance.hold_attitude.yaw", "phases[8].guidance.hold_attitude.pitch"};
  const std::vector<double> scales = {10.0, 0.0174533, 0.001745, 0.001745, 0.0174533, 0.0174533};
  const std::vector<std::string> settings = {
      "simulation.dof=3", "simulation.integrator={method: rk4, step: 0.5 s}",
      "simulation.event_tolerance=1e-9 s", "phases[8].integrator={step: 5 s}"};
  Slv3 s;
  s.parameters = std::make_unique<io::MissionParameters>(
      io::load_config(std::filesystem::path(SIMSPACE_SOURCE_DIR) /
                          "examples/optimize/slv3_400km_mission.yaml",
                      settings),
      keys, "bench");
  std::vector<double> values, steps;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    values.push_back(s.parameters->value_si(i));
    steps.push_back(1e-5 * scales[i]);
  }
  s.missions = io::sensitivity_missions(*s.parameters, values, steps);
  return s;
}

void BM_Slv3_PlainRun(benchmark::State& state) {
  const Slv3 s = slv3();
  for (auto _ : state) benchmark::DoNotOptimize(sim::run_mission(*s.missions.nominal));
}
BENCHMARK(BM_Slv3_PlainRun)->Unit(benchmark::kMillisecond);

/// The forward differences of one gradient: the nominal run and one run per variable.
void BM_Slv3_ForwardDifferenceRuns(benchmark::State& state) {
  const Slv3 s = slv3();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::run_mission(*s.missions.nominal));
    for (const sim::ParameterModels& p : s.missions.parameters) {
      benchmark::DoNotOptimize(sim::run_mission(*p.plus));
    }
  }
  state.counters["runs"] = static_cast<double>(1 + s.missions.parameters.size());
}
BENCHMARK(BM_Slv3_ForwardDifferenceRuns)->Unit(benchmark::kMillisecond);

/// One run with the derivatives of every state and instant in the six variables.
void BM_Slv3_SensitivityRun(benchmark::State& state) {
  const Slv3 s = slv3();
  long evaluations = 0;
  for (auto _ : state) {
    const sim::SensitivityRunResult r = sim::fly_sensitivities(*s.missions.nominal, s.missions.parameters);
    evaluations = r.tangent_evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["tangent_evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_Slv3_SensitivityRun)->Unit(benchmark::kMillisecond);

}  // namespace
