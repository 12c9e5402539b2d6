// The Delta II 7920-class example (examples/delta2/): nine strap-on boosters (six lit on the
// ground, jettisoned in two groups, three lit in the air), a liquid core to depletion, a
// restartable second stage with two burns, flown with its hand-made steering in 3-DOF and 6-DOF.
//
// The final orbits are regression values: docs/examples.md states them as this code computes
// them; they are not a reference produced by others (the example's own sources are in
// examples/delta2/README.md). They guard the flight core against slips that keep the vehicle in
// orbit: jet damping halved moves the 6-DOF apogee by ~4 km, a lost impulse of the boosters by
// tens of km.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "documented_orbit.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

using testing::DocumentedOrbit;

/// docs/examples.md, "Delta II": the starting mission (2,000 kg payload).
constexpr DocumentedOrbit k_documented_3dof{612.9, 629.3, 34.14};
constexpr DocumentedOrbit k_documented_6dof{606.4, 669.2, 34.13};

sim::RunResult fly(const std::vector<std::string>& overrides) {
  const sim::FlightModel model(
      io::load_mission(testing::source_dir() / "examples/delta2/mission.yaml", overrides));
  return sim::run_mission(model);
}

TEST(Delta2, ThreeDofOrbitIsTheDocumentedOne) {
  testing::expect_documented_orbit(fly({"simulation.dof=3"}), k_documented_3dof, "Delta II 3-DOF");
}

TEST(Delta2, SixDofOrbitIsTheDocumentedOne) {
  testing::expect_documented_orbit(fly({}), k_documented_6dof, "Delta II 6-DOF");
}

}  // namespace
}  // namespace simspace
