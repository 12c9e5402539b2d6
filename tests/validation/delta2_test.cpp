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

#include <cstdio>
#include <string>
#include <vector>

#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

struct DocumentedOrbit {
  double perigee_km, apogee_km, inclination_deg;
};
/// docs/examples.md, "Delta II": the starting mission (2,000 kg payload).
constexpr DocumentedOrbit k_documented_3dof{612.9, 629.3, 34.14};
constexpr DocumentedOrbit k_documented_6dof{606.4, 669.2, 34.13};
/// Perigee and apogee [km]: documented to 0.1 km; 0.5 km leaves room for another compiler's
/// rounding and stays well below the smallest slip above.
constexpr double k_orbit_regression_km = 0.5;
/// Inclination [deg]: documented to 0.01 deg.
constexpr double k_inclination_regression_deg = 0.01;

sim::RunResult fly(const std::vector<std::string>& overrides) {
  const sim::FlightModel model(
      io::load_mission(testing::source_dir() / "examples/delta2/mission.yaml", overrides));
  return sim::run_mission(model);
}

void expect_documented(const sim::RunResult& r, const DocumentedOrbit& doc, const char* label) {
  ASSERT_EQ(r.reason, sim::StopReason::completed) << r.message;
  const auto& row = r.events.back().sample;
  const double perigee_km = row.at(sim::column_index("perigee_altitude")) / 1e3;
  const double apogee_km = row.at(sim::column_index("apogee_altitude")) / 1e3;
  const double inclination_deg = row.at(sim::column_index("orbit_i"));
  std::printf("Delta II %s: %.2f x %.2f km, %.3f deg\n", label, perigee_km, apogee_km,
              inclination_deg);
  EXPECT_NEAR(perigee_km, doc.perigee_km, k_orbit_regression_km) << label;
  EXPECT_NEAR(apogee_km, doc.apogee_km, k_orbit_regression_km) << label;
  EXPECT_NEAR(inclination_deg, doc.inclination_deg, k_inclination_regression_deg) << label;
}

TEST(Delta2, ThreeDofOrbitIsTheDocumentedOne) {
  expect_documented(fly({"simulation.dof=3"}), k_documented_3dof, "3-DOF");
}

TEST(Delta2, SixDofOrbitIsTheDocumentedOne) {
  expect_documented(fly({}), k_documented_6dof, "6-DOF");
}

}  // namespace
}  // namespace simspace
