/// Cost of one evaluation of a DAVE-ML aerodynamic model compiled into a daveml::Program
/// against the same model written as simspace tables: NESC check-case 17's two-stage rocket,
/// examples/nesc/two_stage/vehicle_dml.yaml (twostage_aero.dml, read where it is in the shared
/// validation folder) and vehicle.yaml (the YAML transcription, a BodyAxisAero). Both models are
/// built before the timed loop; each iteration is one AeroModel::evaluate at a flight condition
/// that moves through the tables' range, so that every lookup searches its interval.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/vehicle_loader.hpp"
#include "simspace/vehicle/aerodynamics.hpp"

namespace {

namespace io = simspace::io;
namespace vehicle = simspace::vehicle;

/// The model `name` of the vehicle file `file` of examples/nesc/two_stage/.
std::shared_ptr<const vehicle::AeroModel> two_stage_aero(const std::string& file) {
  const auto path = std::filesystem::path(SIMSPACE_SOURCE_DIR) / "examples/nesc/two_stage" / file;
  const io::ConfigNode root = io::load_config(path);
  return io::read_vehicle(root.at("vehicle")).find_aero("two_stage_full");
}

void evaluate_loop(benchmark::State& state, const vehicle::AeroModel& model) {
  constexpr double k_deg = simspace::constants::k_deg;
  std::array<vehicle::AeroInput, 16> inputs;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    vehicle::AeroInput& in = inputs[k];
    in.alpha_rad = (-12.0 + 1.6 * static_cast<double>(k)) * k_deg;
    in.beta_rad = (7.0 - 0.9 * static_cast<double>(k)) * k_deg;
    in.alpha_total_rad = std::hypot(in.alpha_rad, in.beta_rad);
    in.airspeed_m_s = 300.0;
    in.qbar_pa = 2.0e4;
    in.mach = 0.9;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const vehicle::AeroOutput out = model.evaluate(inputs[k]);
    benchmark::DoNotOptimize(out);
    k = (k + 1) % inputs.size();
  }
}

void BM_AeroTwoStageYamlTables(benchmark::State& state) {
  const auto model = two_stage_aero("vehicle.yaml");
  evaluate_loop(state, *model);
}
BENCHMARK(BM_AeroTwoStageYamlTables);

void BM_AeroTwoStageDaveMl(benchmark::State& state) {
  const auto model = two_stage_aero("vehicle_dml.yaml");
  evaluate_loop(state, *model);
}
BENCHMARK(BM_AeroTwoStageDaveMl);

}  // namespace
