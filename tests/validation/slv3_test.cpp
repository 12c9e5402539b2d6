// The SLV-3-class four-stage solid launcher (examples/slv3/, the README's default mission): the
// vehicle against the published totals, and the ascent to orbit in 6-DOF (ideal attitude torquer
// on stages 1-3, free spin-stabilised fourth stage) and in 3-DOF (attitude = guidance command),
// whose final orbits must agree.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "documented_orbit.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

namespace fs = std::filesystem;
constexpr double k_deg = constants::k_deg;

// ---- Published values (examples/slv3/README.md) -----------------------------------------------

/// Lift-off mass [kg]: "17 t" (ISRO [S1], Hindustan Times 1980 [S2]).
constexpr double k_liftoff_mass_kg = 17000.0;
/// Tolerance [kg]: the sources round to the tonne (anything in 16.5-17.5 t reads "17 t"); the
/// 17,610 kg of [S3] lies outside and is not used.
constexpr double k_liftoff_mass_tol_kg = 500.0;
/// Propellant of the four stages [kg]: "13 tonnes" [S2], rounded to the tonne likewise.
constexpr double k_propellant_kg = 13000.0;
constexpr double k_propellant_tol_kg = 500.0;
/// Burn times [s] (Wikipedia ASLV infobox [S4] for stages 1, 3, 4; the brief's ~40 s for stage 2).
constexpr double k_burn_s[4] = {49.0, 40.0, 45.0, 33.0};
/// Spin of the fourth stage at its ignition [deg/s]: 2 rev/s (mission.yaml, spin_up).
constexpr double k_spin_deg_s = 720.0;

// ---- Criteria and tolerances --------------------------------------------------------------

/// "Reaches orbit": perigee altitude above 200 km at fourth-stage burnout (the brief's goal; the
/// real RS-1 orbit was 305 x 919 km).
constexpr double k_min_perigee_m = 200e3;
/// 3-DOF against 6-DOF, final perigee [m]: observed 2.1 km (4.0 km before the gravity turn fed
/// its rate forward and the pitch-over ended at zero incidence). The 6-DOF attitude follows its
/// command through the torquer (wn 4 rad/s), its pitch-rate and hold laws start from the 6-DOF
/// attitude of each phase start, and the fourth stage flies on its spin alone; 15 km is about
/// 7 times the observed difference and 5 % of the perigee altitude.
constexpr double k_perigee_agreement_m = 15e3;
/// Final apogee [m]: observed 12.9 km (13.7 km before); a 1 m/s difference at injection moves
/// the apogee by ~3.5 km here, so 40 km allows ~11 m/s of the 3.2 km/s fourth-stage burn
/// (0.35 %).
constexpr double k_apogee_agreement_m = 40e3;
/// Inclination [deg]: observed 0.11 deg; 0.4 deg.
constexpr double k_inclination_agreement_deg = 0.4;
/// Staging instants [s]: a solid motor burns out at the last breakpoint of its curve, located
/// to simulation.event_tolerance (1e-6 s); 1e-5 s leaves a factor 10.
constexpr double k_event_time_s = 1e-5;
/// Spin at fourth-stage ignition [deg/s]: the roll loop (wn 12 rad/s, zeta 0.7) has settled to
/// exp(-0.7 * 12 * 5 s) ~ 1e-18 after the 5 s spin-up; 1 deg/s covers the output rounding.
constexpr double k_spin_tol_deg_s = 1.0;

/// Regression values: the final orbits docs/examples.md states (rk4 at 0.01 s)
/// (documented_orbit.hpp). Jet damping halved or doubled moves the 6-DOF apogee by 1.5-1.8 km.
constexpr testing::DocumentedOrbit k_documented_6dof{314.4, 886.9, 44.92};
constexpr testing::DocumentedOrbit k_documented_3dof{312.3, 899.8, 45.03};

fs::path mission_file() {
  return testing::source_dir() / "examples/slv3/mission.yaml";
}

/// Overrides that turn the 6-DOF mission into a 3-DOF one: the same file, with the control
/// laws read but unused (the attitude is the guidance command), as `simspace run --dof 3`.
std::vector<std::string> three_dof_overrides() { return {"simulation.dof=3"}; }

double column(const sim::EventRecord& e, std::string_view name) {
  return e.sample.at(sim::column_index(name));
}

const sim::EventRecord& event_of(const sim::RunResult& r, std::string_view phase) {
  for (const sim::EventRecord& e : r.events) {
    if (e.phase == phase) {
      return e;
    }
  }
  throw std::runtime_error("no event in phase " + std::string(phase));
}

sim::RunResult run(std::span<const std::string> overrides) {
  const sim::FlightModel model(io::load_mission(mission_file(), overrides));
  return sim::run_mission(model);
}

void print_orbit(const char* label, const sim::RunResult& r) {
  const sim::EventRecord& end = r.events.back();
  std::printf(
      "SLV-3 %s: injection t = %.2f s, altitude %.1f km, inertial speed %.1f m/s, orbit %.1f x "
      "%.1f km, inclination %.3f deg (%ld steps)\n",
      label, end.t_s, column(end, "altitude") / 1e3, column(end, "v_inertial"),
      column(end, "perigee_altitude") / 1e3, column(end, "apogee_altitude") / 1e3,
      column(end, "orbit_i") / k_deg, r.steps);
}

TEST(Slv3, LiftOffMassAndPropellantAreThePublishedOnes) {
  const auto mission = io::load_mission(mission_file());
  const vehicle::Vehicle& v = *mission->vehicle;
  ASSERT_EQ(v.stage_count(), 4u);
  const auto capacity = v.tank_capacity_kg();
  const double propellant_kg = std::accumulate(capacity.begin(), capacity.end(), 0.0);
  const double mass_kg = v.mass_properties(capacity, v.all_attached()).mass_kg;
  std::printf("SLV-3 lift-off mass %.0f kg, propellant %.0f kg\n", mass_kg, propellant_kg);
  EXPECT_NEAR(mass_kg, k_liftoff_mass_kg, k_liftoff_mass_tol_kg);
  EXPECT_NEAR(propellant_kg, k_propellant_kg, k_propellant_tol_kg);
  for (std::size_t s = 0; s < 4; ++s) {
    const vehicle::Motor& m = v.motor(s);
    ASSERT_NE(m.solid(), nullptr) << m.name();
    EXPECT_DOUBLE_EQ(m.solid()->burn_time_s(), k_burn_s[s]) << m.name();
  }
}

TEST(Slv3, SixDofReachesOrbitStagingOnBurnout) {
  const sim::RunResult r = run({});
  ASSERT_EQ(r.reason, sim::StopReason::completed) << r.message;
  print_orbit("6-DOF", r);
  EXPECT_GT(column(r.events.back(), "perigee_altitude"), k_min_perigee_m);

  // Each stage burns out at its curve's end after its ignition (the phase start).
  EXPECT_NEAR(event_of(r, "gravity_turn").t_s, k_burn_s[0], k_event_time_s);  // lit at t = 0
  EXPECT_NEAR(event_of(r, "stage2_pitch_programme").t_s,
              event_of(r, "stage1_separation").t_s + k_burn_s[1], k_event_time_s);
  EXPECT_NEAR(event_of(r, "stage3_burn").t_s, event_of(r, "stage2_separation").t_s + k_burn_s[2],
              k_event_time_s);
  EXPECT_NEAR(r.events.back().t_s, event_of(r, "spin_up").t_s + k_burn_s[3], k_event_time_s);
  // Spin-stabilised fourth stage: the roll rate at its ignition.
  EXPECT_NEAR(column(event_of(r, "spin_up"), "p"), k_spin_deg_s * k_deg, k_spin_tol_deg_s * k_deg);
}

TEST(Slv3, ThreeDofAndSixDofFinalOrbitsAgree) {
  const sim::RunResult six = run({});
  const std::vector<std::string> overrides = three_dof_overrides();
  const sim::RunResult three = run(overrides);
  ASSERT_EQ(six.reason, sim::StopReason::completed) << six.message;
  ASSERT_EQ(three.reason, sim::StopReason::completed) << three.message;
  print_orbit("6-DOF", six);
  print_orbit("3-DOF", three);
  const sim::EventRecord& a = six.events.back();
  const sim::EventRecord& b = three.events.back();
  EXPECT_GT(column(b, "perigee_altitude"), k_min_perigee_m);
  EXPECT_NEAR(column(a, "perigee_altitude"), column(b, "perigee_altitude"), k_perigee_agreement_m);
  EXPECT_NEAR(column(a, "apogee_altitude"), column(b, "apogee_altitude"), k_apogee_agreement_m);
  EXPECT_NEAR(column(a, "orbit_i"), column(b, "orbit_i"), k_inclination_agreement_deg * k_deg);
  testing::expect_documented_orbit(six, k_documented_6dof, "SLV-3 6-DOF");
  testing::expect_documented_orbit(three, k_documented_3dof, "SLV-3 3-DOF");
}

}  // namespace
}  // namespace simspace
