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
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/flight_sensitivity.hpp"
#include "simspace/sim/run.hpp"

namespace {

namespace io = simspace::io;
namespace sim = simspace::sim;
using simspace::VecX;

struct Slv3 {
  std::unique_ptr<io::MissionParameters> parameters;
  std::vector<std::unique_ptr<sim::FlightModel>> models;  // nominal, then +/- per variable
  std::vector<sim::ParameterModels> moved;
};

std::unique_ptr<sim::FlightModel> model_at(io::MissionParameters& p, const VecX& v) {
  return std::make_unique<sim::FlightModel>(
      p.apply(std::span<const double>(v.data(), static_cast<std::size_t>(v.size()))));
}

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
  VecX v(static_cast<Eigen::Index>(keys.size()));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = s.parameters->value_si(i);
  }
  s.models.push_back(model_at(*s.parameters, v));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    const double step = 1e-5 * scales[i];
    VecX w = v;
    w[j] += step;
    s.models.push_back(model_at(*s.parameters, w));
    w[j] -= 2.0 * step;
    s.models.push_back(model_at(*s.parameters, w));
    sim::ParameterModels pm;
    pm.plus = s.models[s.models.size() - 2].get();
    pm.minus = s.models.back().get();
    pm.step = step;
    const long phase = s.parameters->phase_of(i);
    if (phase >= 0) pm.only_phase = static_cast<std::size_t>(phase);
    s.moved.push_back(pm);
  }
  return s;
}

void BM_Slv3_PlainRun(benchmark::State& state) {
  const Slv3 s = slv3();
  for (auto _ : state) benchmark::DoNotOptimize(sim::run_mission(*s.models[0]));
}
BENCHMARK(BM_Slv3_PlainRun)->Unit(benchmark::kMillisecond);

/// The forward differences of one gradient: the nominal run and one run per variable.
void BM_Slv3_ForwardDifferenceRuns(benchmark::State& state) {
  const Slv3 s = slv3();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::run_mission(*s.models[0]));
    for (std::size_t j = 0; j < s.moved.size(); ++j) {
      benchmark::DoNotOptimize(sim::run_mission(*s.moved[j].plus));
    }
  }
  state.counters["runs"] = static_cast<double>(1 + s.moved.size());
}
BENCHMARK(BM_Slv3_ForwardDifferenceRuns)->Unit(benchmark::kMillisecond);

/// One run with the derivatives of every state and instant in the six variables.
void BM_Slv3_SensitivityRun(benchmark::State& state) {
  const Slv3 s = slv3();
  long evaluations = 0;
  for (auto _ : state) {
    const sim::SensitivityRunResult r = sim::fly_sensitivities(*s.models[0], s.moved);
    evaluations = r.tangent_evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["tangent_evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_Slv3_SensitivityRun)->Unit(benchmark::kMillisecond);

}  // namespace
