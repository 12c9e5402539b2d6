// NESC atmospheric check-case 17, the two-stage rocket to orbit (examples/nesc/two_stage/,
// transcribed from shared/validation/nesc/models/two-stage_package/*.dml and README.html).
//
// What is asserted: the transcription (mass properties at the four states the DML tabulates,
// lift-off to stage-2 burnout), the staging times that follow from propellant / mass flow
// (twostage_prop.dml: mdot = T / (Isp 9.8066)), and the masses at every event. The final orbit
// is printed. The mass properties follow the DML's straight lines between its states (mass
// tables). The state at the end of the coast is compared with NASA's published check-case
// time history (sim 06). The README's outcome, "an elliptical orbit with a perigee greater
// than 125 km", is reached neither by simspace nor by that reference run (see
// DISABLED_ReachesAnOrbitWithPerigeeAbove125Km below and docs/examples.md).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

namespace fs = std::filesystem;

// ---- The DML's numbers (twostage_inertia.dml, twostage_prop.dml) -----------------------------

constexpr double k_dml_g_m_s2 = 9.8066;  ///< the g of massDot = thrust / (isp * 9.8066)
constexpr double k_stage1_thrust_n = 17e6;
constexpr double k_stage1_isp_s = 360.0;
constexpr double k_stage1_propellant_kg = 314000.0 - 134000.0;  ///< Liftoff - S1Burnout mass
constexpr double k_stage2_thrust_n = 5e6;
constexpr double k_stage2_isp_s = 390.0;
constexpr double k_stage2_propellant_kg = 99000.0 - 19000.0;  ///< S2Ignite - S2Burnout mass
constexpr double k_coast_s = 96.79;                           ///< README.html, scenario
/// Station of the lift-off cg aft of the nose [m], the body origin of the example.
constexpr double k_origin_aft_m = 16.91879;

/// One tabulated state of twostage_inertia.dml.
struct DmlState {
  const char* name;
  double mass_kg, x_cg_aft_m, ixx_kg_m2, iyy_kg_m2;
};
constexpr DmlState k_liftoff{"Liftoff", 314000.0, 16.91879, 353250.0, 33501637.473461};
constexpr DmlState k_s1_burnout{"S1Burnout", 134000.0, 9.421642, 150750.0, 10886636.572139};
constexpr DmlState k_s2_ignite{"S2Ignite", 99000.0, 4.79798, 111375.0, 941063.762626};
constexpr DmlState k_s2_burnout{"S2Burnout", 19000.0, 3.947368, 21375.0, 212384.868421};

// ---- Tolerances -----------------------------------------------------------------------------

/// Mass properties against the DML states [relative]: the parts in vehicle.yaml are rounded to
/// 1e-6 m and 1e-6 kg m^2 (the DML's own precision, 6-7 significant digits); 1e-7 relative is
/// ten times what that rounding can produce in the recombined states.
constexpr double k_mass_properties_rel = 1e-7;
/// cg station [m]: the DML prints stations to 1e-6 m.
constexpr double k_station_m = 2e-6;
/// Event times [s]: burnout is located on the dense output to simulation.event_tolerance
/// (1e-6 s); 1e-5 s leaves a factor 10.
constexpr double k_event_time_s = 1e-5;
/// Masses at events [kg]: the propellant integrates exactly with rk4 for a constant flow, so
/// only the event location (1e-6 s x 4815 kg/s = 5e-3 kg) remains; 1e-2 kg bounds it.
constexpr double k_event_mass_kg = 1e-2;

// ---- NASA's check-case time history ---------------------------------------------------------
//
// Atmos_17_sim_06.csv of the NESC check-case data (NASA/TM-2015-218675), as published in
// github.com/nasa/simupy-flight, NESC_data/Atmospheric_checkcases/
// Atmos_17_TwoStageRocketToOrbit/ (0.1 s samples, US units). Values at the end of the coast,
// t = 134.17045 s, linearly extrapolated from its samples at 134.0 and 134.1 s (sim 06 stages
// between 134.1 and 134.2 s): altitudeMsl_ft 459549.1, |eiVelocity| 8895.94 ft/s.

/// sim 06 altitude above MSL at the end of the coast [m].
constexpr double k_sim06_coast_end_altitude_m = 140070.6;
/// sim 06 inertial speed at the end of the coast [m/s].
constexpr double k_sim06_coast_end_speed_m_s = 2711.48;
/// Altitude against sim 06 [m]. simspace is 350 m above it: the undamped stage-1 weathervane
/// oscillation leaves the burnout flight-path angle 0.07 deg steeper (sim 06's aerodynamic
/// forces are also 1 % larger than its own printed dynamic pressure times the DML's
/// coefficients; scaling ours by 1 % moves this altitude by -0.11 km). 500 m keeps that
/// margin; a 1 % error in stage-1 thrust moves it by 1 km, an aerodynamic sign error by far
/// more.
constexpr double k_coast_end_altitude_m = 500.0;
/// Inertial speed against sim 06 [m/s]. simspace is 0.9 m/s below it; 3 m/s is 1e-3 of the
/// speed, a tenth of what a 1 % error in stage-1 thrust or specific impulse makes (~30 m/s).
constexpr double k_coast_end_speed_m_s = 3.0;

fs::path mission_file() {
  return testing::source_dir() / "examples/nesc/two_stage/mission.yaml";
}

double column(const sim::EventRecord& e, std::string_view name) {
  return e.sample.at(sim::column_index(name));
}

void expect_state(const vehicle::Vehicle& v, std::vector<double> left_kg, bool staged,
                  const DmlState& want) {
  vehicle::AttachedSet attached = v.all_attached();
  if (staged) {
    attached.set_stage(v.stage_index("stage1"), false);
  }
  const vehicle::MassProperties mp = v.mass_properties(left_kg, attached);
  SCOPED_TRACE(want.name);
  EXPECT_NEAR(mp.mass_kg, want.mass_kg, k_mass_properties_rel * want.mass_kg);
  // Body x is forward from the lift-off cg; the DML's stations are aft of the nose.
  EXPECT_NEAR(mp.cg_body_m.x(), k_origin_aft_m - want.x_cg_aft_m, k_station_m);
  EXPECT_NEAR(mp.cg_body_m.y(), 0.0, k_station_m);
  EXPECT_NEAR(mp.cg_body_m.z(), 0.0, k_station_m);
  const Mat3& inertia = mp.inertia_cg_body_kg_m2;
  EXPECT_NEAR(inertia(0, 0), want.ixx_kg_m2, k_mass_properties_rel * want.iyy_kg_m2);
  EXPECT_NEAR(inertia(1, 1), want.iyy_kg_m2, k_mass_properties_rel * want.iyy_kg_m2);
  EXPECT_NEAR(inertia(2, 2), want.iyy_kg_m2, k_mass_properties_rel * want.iyy_kg_m2);
  EXPECT_NEAR(inertia(0, 2), 0.0, k_mass_properties_rel * want.iyy_kg_m2);
}

/// The DML's straight line between two states at fuel fraction `f` (1 = the first state).
DmlState between(const DmlState& full, const DmlState& empty, double f) {
  const auto lerp = [f](double a, double b) { return b + f * (a - b); };
  return {"between", lerp(full.mass_kg, empty.mass_kg), lerp(full.x_cg_aft_m, empty.x_cg_aft_m),
          lerp(full.ixx_kg_m2, empty.ixx_kg_m2), lerp(full.iyy_kg_m2, empty.iyy_kg_m2)};
}

TEST(NescTwoStage, MassPropertiesFollowTheDmlStraightLinesBetweenStates) {
  // stage1_mass_table.csv (1000 kg steps, lagrange3) recombined with stage 2 reproduces the
  // DML's linear interpolation; the k_mass_properties_rel / k_station_m tolerances hold there.
  const auto mission = io::load_mission(mission_file());
  const vehicle::Vehicle& v = *mission->vehicle;
  for (double f : {0.123, 0.5, 0.7771}) {
    expect_state(v, {f * k_stage1_propellant_kg, k_stage2_propellant_kg}, false,
                 between(k_liftoff, k_s1_burnout, f));
    expect_state(v, {0.0, f * k_stage2_propellant_kg}, true, between(k_s2_ignite, k_s2_burnout, f));
  }
}

TEST(NescTwoStage, MassPropertiesMatchTheFourDmlStates) {
  const auto mission = io::load_mission(mission_file());
  const vehicle::Vehicle& v = *mission->vehicle;
  ASSERT_EQ(v.stage_count(), 2u);
  expect_state(v, {k_stage1_propellant_kg, k_stage2_propellant_kg}, false, k_liftoff);
  expect_state(v, {0.0, k_stage2_propellant_kg}, false, k_s1_burnout);
  expect_state(v, {0.0, k_stage2_propellant_kg}, true, k_s2_ignite);
  expect_state(v, {0.0, 0.0}, true, k_s2_burnout);
}

/// The run, with its events by phase: stage-1 burnout, end of coast, stage-2 burnout.
struct TwoStageRun {
  sim::RunResult result;
  const sim::EventRecord* stage1_burnout = nullptr;
  const sim::EventRecord* coast_end = nullptr;
  const sim::EventRecord* stage2_burnout = nullptr;
};

TwoStageRun run_case() {
  const sim::FlightModel model(io::load_mission(mission_file()));
  TwoStageRun run{sim::run_mission(model)};
  for (const sim::EventRecord& e : run.result.events) {
    if (e.phase == "stage1_burn") run.stage1_burnout = &e;
    if (e.phase == "coast") run.coast_end = &e;
    if (e.phase == "stage2_burn") run.stage2_burnout = &e;
  }
  return run;
}

TEST(NescTwoStage, StagesOnDepletionAtPropellantOverMassFlow) {
  const TwoStageRun run = run_case();
  ASSERT_EQ(run.result.reason, sim::StopReason::completed) << run.result.message;
  ASSERT_NE(run.stage1_burnout, nullptr);
  ASSERT_NE(run.coast_end, nullptr);
  ASSERT_NE(run.stage2_burnout, nullptr);

  const double burn1_s = k_stage1_propellant_kg * k_stage1_isp_s * k_dml_g_m_s2 / k_stage1_thrust_n;
  const double burn2_s = k_stage2_propellant_kg * k_stage2_isp_s * k_dml_g_m_s2 / k_stage2_thrust_n;
  EXPECT_NEAR(run.stage1_burnout->t_s, burn1_s, k_event_time_s);                        // 37.3805
  EXPECT_NEAR(run.coast_end->t_s, burn1_s + k_coast_s, k_event_time_s);                 // 134.1705
  EXPECT_NEAR(run.stage2_burnout->t_s, burn1_s + k_coast_s + burn2_s, k_event_time_s);  // 195.3636

  EXPECT_NEAR(column(*run.stage1_burnout, "mass"), k_s1_burnout.mass_kg, k_event_mass_kg);
  EXPECT_NEAR(column(*run.coast_end, "mass"), k_s1_burnout.mass_kg, k_event_mass_kg);
  EXPECT_NEAR(column(*run.stage2_burnout, "mass"), k_s2_burnout.mass_kg, k_event_mass_kg);

  const sim::EventRecord& end = *run.stage2_burnout;
  constexpr double k_deg = constants::k_deg;
  std::printf(
      "NESC case 17 at stage-2 burnout, t = %.4f s: altitude %.1f km, inertial speed %.1f m/s, "
      "inertial flight-path angle %.3f deg, pitch %.3f deg\n"
      "  osculating orbit: perigee %.1f km, apogee %.1f km (altitudes above the equatorial "
      "radius), inclination %.4f deg\n",
      end.t_s, column(end, "altitude") / 1e3, column(end, "v_inertial"),
      column(end, "gamma_inertial") / k_deg, column(end, "pitch_ned") / k_deg,
      column(end, "perigee_altitude") / 1e3, column(end, "apogee_altitude") / 1e3,
      column(end, "orbit_i") / k_deg);
}

/// Through stage 1 and the coast the DML's physics are the same in every framework: the state
/// before staging agrees with NASA's reference run (sim 06) to 0.25 % in altitude and 0.04 %
/// in speed.
TEST(NescTwoStage, CoastEndStateMatchesTheNasaReferenceRun) {
  const TwoStageRun run = run_case();
  ASSERT_NE(run.coast_end, nullptr);
  EXPECT_NEAR(column(*run.coast_end, "altitude"), k_sim06_coast_end_altitude_m,
              k_coast_end_altitude_m);
  EXPECT_NEAR(column(*run.coast_end, "v_inertial"), k_sim06_coast_end_speed_m_s,
              k_coast_end_speed_m_s);
}

/// The README's criterion (README.html, "Hooking up the models": "the vehicle should be in an
/// elliptical orbit with a perigee greater than 125 km"). Disabled because it is not borne out
/// by NASA's own check-case data: sim 06 (see above) ends at t = 200 s at 234.5 km with an
/// osculating perigee of -671 km (apogee 6743 km), and sims 04/05, which agree with each other,
/// are 17 km higher still at 200 s. simspace, with the DML transcribed exactly (linear mass
/// properties through mass tables, no -dI/dt w term, no jet damping, moments moved from the
/// staging-dependent MRC), ends at perigee -1131 km, apogee 6960 km, 248.4 km at 200 s: inside
/// the reference envelope. The outcome of this undamped, unguided vehicle is set by its pitch
/// rate at atmospheric exit and swings by hundreds of km with a 1 % model change
/// (docs/examples.md, case 17).
TEST(NescTwoStage, DISABLED_ReachesAnOrbitWithPerigeeAbove125Km) {
  const TwoStageRun run = run_case();
  ASSERT_NE(run.stage2_burnout, nullptr);
  EXPECT_GT(column(*run.stage2_burnout, "perigee_altitude"), 125e3);
}

}  // namespace
}  // namespace simspace
