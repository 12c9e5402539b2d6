/// Speed of `simspace design` (docs/design.md) on its two examples: the whole job, levels 1-3.
/// Counters: the 6-DOF runs of level 3, the lift-off mass and payload written, and whether the
/// design met its requirements. One iteration each: a job is tens of seconds.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "simspace/design/design_job.hpp"
#include "simspace/design/requirements.hpp"

namespace {

namespace fs = std::filesystem;
namespace design = simspace::design;

void design_example(benchmark::State& state, const std::string& name) {
  const design::DesignRequirements req =
      design::read_requirements(fs::path(SIMSPACE_SOURCE_DIR) / "examples" / "design" / (name + ".yaml"));
  const fs::path dir = fs::temp_directory_path() / ("simspace_bench_design_" + name);
  design::DesignResult r;
  for (auto _ : state) {
    fs::remove_all(dir);
    r = design::run_design(req, dir, [](const std::string&) {});
  }
  double liftoff = 0.0, payload = 0.0;
  for (const design::LevelRecord& rec : r.records) {
    if (rec.step == "trajectory" && rec.cycle == r.final_cycle) {
      liftoff = rec.liftoff_mass_kg;
      payload = rec.payload_kg;
    }
  }
  state.counters["six_dof_runs"] = r.six_dof_runs;
  state.counters["liftoff_kg"] = liftoff;
  state.counters["payload_kg"] = payload;
  state.counters["met"] = r.met ? 1 : 0;
}

void BM_Design_Slv3Class(benchmark::State& state) { design_example(state, "slv3_class"); }
BENCHMARK(BM_Design_Slv3Class)->Unit(benchmark::kSecond)->Iterations(1);

void BM_Design_TwoStageLiquid(benchmark::State& state) { design_example(state, "two_stage_liquid"); }
BENCHMARK(BM_Design_TwoStageLiquid)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
