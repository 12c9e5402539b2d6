#pragma once
/// Campaign files for the tests: the fast campaign of tests/fixtures/montecarlo, and campaign
/// texts written to a temporary folder (their mission given by its absolute path).

#include <filesystem>
#include <fstream>
#include <string>

#include "simspace_testing.hpp"

namespace simspace::campaign::testing {

inline std::filesystem::path fast_campaign() {
  return std::filesystem::path(SIMSPACE_SOURCE_DIR) / "tests/fixtures/montecarlo/fast_campaign.yaml";
}

inline std::string slv3_mission() {
  return (std::filesystem::path(SIMSPACE_SOURCE_DIR) / "examples/slv3/mission.yaml").string();
}

/// The head of a campaign on the SLV-3 mission in fast 3-DOF, without impacts; the caller
/// appends `dispersions:` and `outputs:`.
inline std::string campaign_head(int samples) {
  return "mission: \"" + slv3_mission() + "\"\nsamples: " + std::to_string(samples) +
         "\nseed: 7\nimpacts: false\nruns:\n  dof: 3\n  set:\n"
         "    simulation.integrator: {method: dopri5, step: 0.1 s, abs_tol: 1e-6, rel_tol: 1e-6}\n"
         "    simulation.output: {interval: 100 s}\n";
}

/// Writes `text` to a file named `name` in the running test's own temporary folder; returns
/// its path.
inline std::filesystem::path write_campaign(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = simspace::testing::test_scratch_dir("simspace_campaign_tests");
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

}  // namespace simspace::campaign::testing
