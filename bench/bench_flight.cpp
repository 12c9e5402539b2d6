/// Speed of the flight simulator on the SLV-3-class mission (examples/slv3/mission.yaml): whole
/// ascents to orbit in 6-DOF and 3-DOF with fixed-step rk4 and adaptive dopri5, and one
/// right-hand-side evaluation (FlightSystem::derivatives) in flight. The mission is loaded and
/// the FlightModel built before the timed loop; each iteration is one sim::run_mission. The
/// counters put accuracy next to speed: right-hand-side evaluations and steps per run, and the
/// final perigee and apogee altitudes [km] (the rk4 0.01 s runs are the reference).

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace {

using simspace::VecX;
namespace io = simspace::io;
namespace sim = simspace::sim;

/// The SLV-3 mission file; SIMSPACE_SOURCE_DIR comes from bench/CMakeLists.txt.
std::filesystem::path mission_file() {
  return std::filesystem::path(SIMSPACE_SOURCE_DIR) / "examples" / "slv3" / "mission.yaml";
}

std::shared_ptr<const sim::MissionConfig> load(const std::vector<std::string>& overrides) {
  return io::load_mission(mission_file(), overrides);
}

/// Overrides of each benchmarked configuration. The dopri5 tolerances are the loosest found
/// to keep perigee and apogee within ~1 km of the rk4 0.01 s run (docs/performance.md).
const std::vector<std::string> k_6dof_rk4 = {};
const std::vector<std::string> k_6dof_dopri5 = {
    "simulation.integrator={method: dopri5, step: 0.01 s, abs_tol: 1e-4, rel_tol: 1e-4}"};
const std::vector<std::string> k_3dof_rk4 = {"simulation.dof=3"};
const std::vector<std::string> k_3dof_rk4_coarse = {
    "simulation.dof=3", "simulation.integrator={method: rk4, step: 0.1 s}"};
const std::vector<std::string> k_3dof_dopri5 = {
    "simulation.dof=3",
    "simulation.integrator={method: dopri5, step: 0.1 s, abs_tol: 1e-6, rel_tol: 1e-6}"};
/// The dopri5 runs with output rows every 100 s instead of 1 s: each row costs one evaluation
/// and the orbital elements, which at 1 s rivals the integration itself.
const std::vector<std::string> k_6dof_dopri5_sparse = {k_6dof_dopri5[0],
                                                       "simulation.output={interval: 100 s}"};
const std::vector<std::string> k_3dof_dopri5_sparse = {k_3dof_dopri5[0], k_3dof_dopri5[1],
                                                       "simulation.output={interval: 100 s}"};

/// Times whole runs of the mission with `overrides` and reports the run's counters.
void run_mission_bench(benchmark::State& state, const std::vector<std::string>& overrides) {
  const sim::FlightModel model(load(overrides));
  sim::RunResult r;
  for (auto _ : state) {
    r = sim::run_mission(model);
    benchmark::DoNotOptimize(r.final_state.data());
  }
  if (r.reason != sim::StopReason::completed) {
    state.SkipWithError(("run did not complete: " + r.message).c_str());
    return;
  }
  const auto& last = r.trajectory.rows.back();
  state.counters["rhs"] = static_cast<double>(r.rhs_evaluations);
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["perigee_km"] = last[sim::column_index("perigee_altitude")] / 1000.0;
  state.counters["apogee_km"] = last[sim::column_index("apogee_altitude")] / 1000.0;
  state.counters["time_per_rhs"] = benchmark::Counter(
      static_cast<double>(r.rhs_evaluations),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(run_mission_bench, slv3_6dof_rk4_10ms, k_6dof_rk4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_mission_bench, slv3_6dof_dopri5, k_6dof_dopri5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_mission_bench, slv3_3dof_rk4_10ms, k_3dof_rk4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_mission_bench, slv3_3dof_rk4_100ms, k_3dof_rk4_coarse)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_mission_bench, slv3_3dof_dopri5, k_3dof_dopri5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_mission_bench, slv3_6dof_dopri5_output_100s, k_6dof_dopri5_sparse)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_mission_bench, slv3_3dof_dopri5_output_100s, k_3dof_dopri5_sparse)
    ->Unit(benchmark::kMillisecond);

/// Mission time of the flight state the derivative benchmark evaluates at: in the gravity
/// turn, near max q (32 s), stage 1 burning, full aerodynamics.
constexpr double k_eval_time_s = 30.0;

/// One FlightSystem::derivatives call at k_eval_time_s in the gravity turn (phase 3). The state
/// is the one the mission reaches there (a run stopped by max_time). Successive calls alternate
/// between two times 1 ms apart, so no call can reuse the previous evaluation.
void derivatives_bench(benchmark::State& state, const std::vector<std::string>& overrides) {
  std::vector<std::string> stop = overrides;
  stop.push_back("simulation.max_time=" + std::to_string(k_eval_time_s) + " s");
  const sim::FlightModel to_eval_time(load(stop));
  const sim::RunResult r = sim::run_mission(to_eval_time);
  if (r.reason != sim::StopReason::max_time || r.trajectory.phase_of_row.back() != 2) {
    state.SkipWithError("the run to the evaluation time did not stop in the gravity turn");
    return;
  }
  const sim::FlightModel model(load(overrides));
  const sim::MissionConfig& m = model.mission();
  const auto& veh = *m.vehicle;
  sim::DiscreteState ds(veh);
  ds.begin_phase(2, r.events.at(1).t_s, simspace::Mat3::Identity());
  ds.ignite(veh.motor_index("stage1_motor"), 0.0);
  const sim::PhaseComputation phase(model, m.phases[2], ds);
  sim::FlightSystem system(model);
  system.set_phase(&phase, r.events.at(1).t_s);  // the end of pitch_over
  const VecX x = r.final_state;
  VecX dxdt = VecX::Zero(system.dimension());
  double t = k_eval_time_s;
  for (auto _ : state) {
    system.derivatives(t, x, dxdt);
    benchmark::DoNotOptimize(dxdt.data());
    t = t == k_eval_time_s ? k_eval_time_s + 1e-3 : k_eval_time_s;
  }
  if (!dxdt.allFinite()) state.SkipWithError("non-finite derivatives");
}

BENCHMARK_CAPTURE(derivatives_bench, slv3_6dof, k_6dof_rk4);
BENCHMARK_CAPTURE(derivatives_bench, slv3_3dof, k_3dof_rk4);

}  // namespace
