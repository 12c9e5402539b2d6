/// Cost of one evaluation of a DAVE-ML aerodynamic model compiled into a daveml::Program
/// against the same model written as simspace tables: NESC check-case 17's two-stage rocket,
/// examples/nesc/two_stage/vehicle_dml.yaml (twostage_aero.dml, read where it is in the shared
/// validation folder) and vehicle.yaml (the YAML transcription, a BodyAxisAero), and the NESC
/// brick (vehicles/brick_dml.yaml and brick.yaml). Both models are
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

/// The aerodynamic model `name` of the vehicle file examples/nesc/`file`.
std::shared_ptr<const vehicle::AeroModel> nesc_aero(const std::string& file,
                                                    const std::string& name) {
  const auto path = std::filesystem::path(SIMSPACE_SOURCE_DIR) / "examples/nesc" / file;
  const io::ConfigNode root = io::load_config(path);
  return io::read_vehicle(root.at("vehicle")).find_aero(name);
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
    in.omega_rel_body_rad_s = simspace::Vec3(0.2, -0.1 * static_cast<double>(k), 0.3);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const vehicle::AeroOutput out = model.evaluate(inputs[k]);
    benchmark::DoNotOptimize(out);
    k = (k + 1) % inputs.size();
  }
}

void BM_AeroTwoStageYamlTables(benchmark::State& state) {
  evaluate_loop(state, *nesc_aero("two_stage/vehicle.yaml", "two_stage_full"));
}
BENCHMARK(BM_AeroTwoStageYamlTables);

void BM_AeroTwoStageDaveMl(benchmark::State& state) {
  evaluate_loop(state, *nesc_aero("two_stage/vehicle_dml.yaml", "two_stage_full"));
}
BENCHMARK(BM_AeroTwoStageDaveMl);

/// The brick's rate damping: constants and the MathML of p b / 2V etc. (brick_aero.dml) against
/// BodyAxisAero's damping derivatives.
void BM_AeroBrickYaml(benchmark::State& state) {
  evaluate_loop(state, *nesc_aero("vehicles/brick.yaml", "brick_damping"));
}
BENCHMARK(BM_AeroBrickYaml);

void BM_AeroBrickDaveMl(benchmark::State& state) {
  evaluate_loop(state, *nesc_aero("vehicles/brick_dml.yaml", "brick_damping"));
}
BENCHMARK(BM_AeroBrickDaveMl);

}  // namespace
