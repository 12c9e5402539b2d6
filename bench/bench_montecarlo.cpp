/// Speed of Monte Carlo campaigns (docs/performance.md, "Monte Carlo"): one dispersed sample
/// of the speed campaigns of bench/montecarlo (draw, apply to the mission, fly, read the
/// outputs) in 3-DOF and 6-DOF on one thread, and the sampler's draw alone. The campaign
/// times themselves (10,000 samples, threads, MPI ranks) are measured with the program:
/// `simspace montecarlo bench/montecarlo/slv3_3dof.yaml -o DIR -q -j N` (summary.json).

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "simspace/campaign/campaign_loader.hpp"
#include "simspace/campaign/sample_flight.hpp"

namespace {

namespace campaign = simspace::campaign;

campaign::Campaign load(const std::string& name) {
  return campaign::load_campaign(std::filesystem::path(SIMSPACE_SOURCE_DIR) / "bench" /
                                 "montecarlo" / name);
}

void sample_flight(benchmark::State& state, const std::string& file) {
  const campaign::Campaign c = load(file);
  campaign::SampleFlight flight(c);
  std::uint64_t i = 0;
  int failed = 0;
  for (auto _ : state) {
    const campaign::SampleRecord r = flight.fly(i++);
    failed += r.status == campaign::SampleStatus::ok ? 0 : 1;
    benchmark::DoNotOptimize(r.outputs.data());
  }
  state.counters["not_ok"] = failed;
}

void sample_flight_3dof(benchmark::State& state) { sample_flight(state, "slv3_3dof.yaml"); }
void sample_flight_6dof(benchmark::State& state) { sample_flight(state, "slv3_6dof.yaml"); }

void sampler_draw(benchmark::State& state) {
  const campaign::Campaign c = load("slv3_3dof.yaml");
  std::vector<double> out(c.dispersions.size());
  std::uint64_t i = 0;
  for (auto _ : state) {
    c.sampler->draw(c.seed, i++, out);
    benchmark::DoNotOptimize(out.data());
  }
}

BENCHMARK(sample_flight_3dof)->Unit(benchmark::kMillisecond);
BENCHMARK(sample_flight_6dof)->Unit(benchmark::kMillisecond);
BENCHMARK(sampler_draw)->Unit(benchmark::kMicrosecond);

}  // namespace
