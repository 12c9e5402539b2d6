// End conditions on osculating elements (docs/mission-format.md, "end"): a prograde burn from
// a circular orbit raises the apogee, the semi-major axis and the energy; each end fires where
// the element crosses its value, located on the dense output, and the recorded row agrees.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "free_space_mission.hpp"
#include "simspace/guidance/orbital_steering.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::sim {
namespace {

constexpr double k_mu = 3.986004418e14;
/// The event is located to 1e-9 s; at ~2 m/s^2 of thrust the apogee climbs ~4 km/s, so the
/// element at the event is its value within ~1e-5 m (rounding of the witness aside).
constexpr double k_located_m = 1e-3;

std::shared_ptr<MissionConfig> prograde_burn(EndCondition end) {
  auto veh = testing::make_vehicle(500.0, 1500.0, 4000.0, 320.0, Vec3(100.0, 400.0, 400.0));
  auto m = testing::free_space_mission(veh, Dof::three);
  m->environment.gravity = std::make_shared<env::InverseSquareGravity>(k_mu);
  m->environment.mu_m3_s2 = k_mu;
  m->environment.shape = math::Ellipsoid::sphere(6378137.0);
  m->initial.position = {0.0, 0.0, 2.0e6};
  const double r = 6378137.0 + 2.0e6;
  m->initial.velocity_ned_m_s = Vec3(0.0, std::sqrt(k_mu / r), 0.0);  // circular, eastward
  m->simulation.event_time_tol_s = 1e-9;
  PhaseConfig p = testing::phase("burn", "dopri5", 1.0, std::move(end));
  p.ignite = {"engine"};
  p.steering = std::make_shared<guidance::Prograde>(0.0);
  m->phases.push_back(p);
  return m;
}

EndCondition crossing(EndCondition::Kind kind, double value, const char* label) {
  EndCondition e;
  e.kind = kind;
  e.value = value;
  e.direction = ode::Direction::rising;
  e.label = label;
  return e;
}

TEST(OrbitalEnd, ApogeeAltitudeSemiMajorAxisAndEnergyEndsFireOnTheirValue) {
  const double r0 = 6378137.0 + 2.0e6;
  struct Case {
    EndCondition::Kind kind;
    double value;
    const char* column;
    double offset;  // column = element - offset
  } cases[] = {
      {EndCondition::Kind::apogee_altitude, 2.3e6, "apogee_altitude", 0.0},
      {EndCondition::Kind::semi_major_axis, r0 + 1.0e5, "orbit_a", 0.0},
  };
  for (const Case& c : cases) {
    const FlightModel model(prograde_burn(crossing(c.kind, c.value, "end.element")));
    const RunResult r = run_mission(model);
    ASSERT_EQ(r.reason, StopReason::completed) << r.message;
    const double at_event = r.events.back().sample.at(column_index(c.column));
    EXPECT_NEAR(at_event, c.value, k_located_m) << c.column;
    EXPECT_GT(r.final_time_s, 10.0) << "the burn must have raised the element first";
  }
  // The energy end: v^2/2 - mu/r from the recorded state.
  const double e_target = -k_mu / (2.0 * (r0 + 5.0e4));
  const FlightModel model(prograde_burn(
      crossing(EndCondition::Kind::specific_energy, e_target, "end.specific_energy")));
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const double a = r.events.back().sample.at(column_index("orbit_a"));
  EXPECT_NEAR(-k_mu / (2.0 * a), e_target, 1e-6 * std::abs(e_target));
}

TEST(OrbitalEnd, AnEccentricityEndFiresWhenTheBurnMakesTheOrbitEccentric) {
  const FlightModel model(
      prograde_burn(crossing(EndCondition::Kind::eccentricity, 0.01, "end.eccentricity")));
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  EXPECT_NEAR(r.events.back().sample.at(column_index("orbit_e")), 0.01, 1e-9);
}

}  // namespace
}  // namespace simspace::sim
