/// Level 2 on a vehicle with strap-on boosters (examples/optimize/delta2_max_payload.yaml):
/// ground-lit boosters jettisoned in two groups at their own times, air-lit boosters, a core
/// burning to depletion, a second stage that burns twice, a free final time, and terminal
/// constraints on the orbital elements a, e, i and RAAN; the optimum flown afterwards in 3-DOF
/// and 6-DOF (docs/optimization.md).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "optimize_testing.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/mission_parameters.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/trajopt/mission_nlp.hpp"
#include "simspace_testing.hpp"

namespace simspace::testing {
namespace {

namespace fs = std::filesystem;

constexpr double k_r_eq_m = constants::wgs84::k_a_m;
constexpr double k_target_alt_m = 600e3;
constexpr double k_deg = constants::k_deg;
constexpr double k_target_i_deg = 35.0;
constexpr double k_target_raan_deg = 240.0;

/// Mission time at which a phase ended.
double phase_end_s(const sim::RunResult& run, const std::string& phase) {
  for (const sim::EventRecord& e : run.events) {
    if (e.phase == phase) return e.t_s;
  }
  ADD_FAILURE() << "no event for phase " << phase;
  return NAN;
}

TEST(OptimizeStrapOn, MaximumPayloadToOrbitalElementsWithTwoBurnsAndJettisonedBoosters) {
  const auto p = load_optimize_problem("delta2_max_payload.yaml");
  const trajopt::MissionNlpResult r = trajopt::solve_mission_nlp(p->nlp, p->options);
  ASSERT_TRUE(r.converged) << r.message;

  // The problem's own tolerances (delta2_max_payload.yaml).
  EXPECT_NEAR(final_value(r.run, "orbit_a"), k_r_eq_m + k_target_alt_m, 0.5e3);
  EXPECT_LE(final_value(r.run, "orbit_e"), 5e-4 + 1e-5);
  EXPECT_NEAR(final_value(r.run, "orbit_i"), k_target_i_deg * k_deg, 0.01 * k_deg);
  EXPECT_NEAR(final_value(r.run, "orbit_raan"), k_target_raan_deg * k_deg, 0.05 * k_deg);
  EXPECT_GE(final_value(r.run, "propellant"), 50.0 - 1.0);
  double q_max = 0.0;
  for (double q : r.run.trajectory.column("qbar")) q_max = std::max(q_max, q);
  EXPECT_LE(q_max, 50.2e3);

  // The starting mission (2,000 kg) reaches a 613 x 629 km orbit at 34.1 deg with 1.86 t of
  // second-stage propellant left: the optimum must carry more than it, and the reserve must
  // be what limits it (the last burn ends on time with the reserve left, not on depletion).
  constexpr double k_start_payload_kg = 2000.0;
  EXPECT_GT(r.best.objective, k_start_payload_kg + 1000.0);
  EXPECT_LT(final_value(r.run, "propellant"), 50.0 + 1.0);

  // The launch time (earth rotation angle at lift-off) moves the node one for one: the RAAN
  // constraint is met through it, so the angle must have moved from 0.
  const std::vector<double>& x = r.values_si;
  const auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < p->nlp.variables.size(); ++i) {
      if (p->nlp.variables[i].name == name) return i;
    }
    ADD_FAILURE() << name;
    return std::size_t{0};
  };
  EXPECT_GT(std::abs(x[index("launch_angle")]), 1.0 * k_deg);

  // Staging as the mission states it, in the optimised run: the ground-lit boosters burn out
  // together at the end of their curve (63.3 s), the air-lit three are lit 2.2 s later, the
  // groups go 0.5 s and 1.5 s after that, the air-lit three at their own burnout + 2 s.
  constexpr double k_event_s = 1e-5;  // solid burnouts and time ends are hit exactly
  EXPECT_NEAR(phase_end_s(r.run, "ground_lit_boost"), 63.3, k_event_s);
  EXPECT_NEAR(phase_end_s(r.run, "air_lit_ignition"), 66.0, k_event_s);
  EXPECT_NEAR(phase_end_s(r.run, "jettison_group_a"), 67.0, k_event_s);
  EXPECT_NEAR(phase_end_s(r.run, "air_lit_boost"), 65.5 + 63.3, k_event_s);
  std::printf(
      "  payload %.1f kg, a - R_eq %.2f km, e %.2e, i %.4f deg, RAAN %.3f deg, "
      "max q %.2f kPa, reserve %.1f kg, %d runs, %.2f s\n",
      r.best.objective, (final_value(r.run, "orbit_a") - k_r_eq_m) / 1e3,
      final_value(r.run, "orbit_e"), final_value(r.run, "orbit_i") / k_deg,
      final_value(r.run, "orbit_raan") / k_deg, q_max / 1e3, final_value(r.run, "propellant"),
      r.simulations, r.wall_time_s);

  // The written mission flown by the simulator at its own rk4 0.02 s.
  const fs::path dir = fs::temp_directory_path() / "simspace_optimize_delta2";
  fs::remove_all(dir);
  io::write_mission_optimisation(*p, r, dir);
  const auto fly = [&](int dof) {
    const std::vector<std::string> set = {dof == 3 ? "simulation.dof=3" : "simulation.dof=6"};
    const sim::FlightModel model(io::load_mission(dir / "mission.yaml", set));
    return sim::run_mission(model);
  };
  // Both flights must reach the target orbit within an altitude and an inclination tolerance.
  const auto expect_orbit = [&](const sim::RunResult& run, double alt_tol_km, double i_tol_deg) {
    ASSERT_EQ(run.reason, sim::StopReason::completed) << run.message;
    EXPECT_NEAR(final_value(run, "perigee_altitude"), k_target_alt_m, alt_tol_km * 1e3);
    EXPECT_NEAR(final_value(run, "apogee_altitude"), k_target_alt_m, alt_tol_km * 1e3);
    EXPECT_NEAR(final_value(run, "orbit_i"), k_target_i_deg * k_deg, i_tol_deg * k_deg);
  };
  // 3-DOF: the optimisation ran rk4 0.5 s; at 0.02 s the orbit moves by a few km (observed
  // 597.4 x 603.4 km, 35.000 deg). 10 km (3 times the observed miss), 0.02 deg.
  constexpr double k_3dof_km = 10.0;
  constexpr double k_3dof_deg = 0.02;
  const sim::RunResult three = fly(3);
  expect_orbit(three, k_3dof_km, k_3dof_deg);
  // 6-DOF: the attitude follows the commands through the torquer (wn 2 rad/s, 0.2 rad/s in
  // the coast), the pitch-rate and hold laws start from the 6-DOF attitude of each phase
  // start (observed 599.0 x 612.1 km, 34.995 deg). 25 km (twice the observed miss), 0.1 deg.
  constexpr double k_6dof_km = 25.0;
  constexpr double k_6dof_deg = 0.1;
  const sim::RunResult six = fly(6);
  expect_orbit(six, k_6dof_km, k_6dof_deg);
  std::printf("  flown: 3-DOF %.2f x %.2f km %.3f deg, 6-DOF %.2f x %.2f km %.3f deg\n",
              final_value(three, "perigee_altitude") / 1e3,
              final_value(three, "apogee_altitude") / 1e3, final_value(three, "orbit_i") / k_deg,
              final_value(six, "perigee_altitude") / 1e3, final_value(six, "apogee_altitude") / 1e3,
              final_value(six, "orbit_i") / k_deg);
  fs::remove_all(dir);
}

// The 35-variable steering-table problem (examples/optimize/delta2_steering_table.yaml): its
// starting table samples the attitude that the linear tangent law of the 11-variable optimum
// flies, every 26.25 s, so the first run must reach that optimum's orbit. The table is linear
// between nodes where the law is smooth: the chord error, ~(26 s)^2 / 8 times the attitude's
// second derivative (~1e-4 deg/s^2), ~0.01 deg over 420 s of burn, moves the orbit by ~1 km
// in a. Observed a 600.005 km above the equatorial radius, e 5.2e-4 (the optimum's 5.08e-4),
// i 35.000 deg: 1.5 km on a (the problem's 0.5 km and the chord's 1 km), e below 6e-4, and
// the problem's own 0.01 deg on i and 0.05 deg on the RAAN.
TEST(OptimizeStrapOn, SteeringTableStartFliesTheLinearTangentOptimum) {
  const auto p = load_optimize_problem("delta2_steering_table.yaml");
  ASSERT_EQ(p->nlp.variables.size(), 35U);
  std::vector<double> start;
  for (const trajopt::DesignVariable& v : p->nlp.variables) start.push_back(v.initial);
  const sim::RunResult run = p->nlp.simulate(start);
  ASSERT_EQ(run.reason, sim::StopReason::completed) << run.message;
  constexpr double k_a_tol_m = 1.5e3;
  constexpr double k_e_max = 6e-4;
  EXPECT_NEAR(final_value(run, "orbit_a"), k_r_eq_m + k_target_alt_m, k_a_tol_m);
  EXPECT_LE(final_value(run, "orbit_e"), k_e_max);
  EXPECT_NEAR(final_value(run, "orbit_i"), k_target_i_deg * k_deg, 0.01 * k_deg);
  EXPECT_NEAR(final_value(run, "orbit_raan"), k_target_raan_deg * k_deg, 0.05 * k_deg);
}

// A run resumed at a phase checkpoint is the whole run, bit for bit, when only that phase and
// later ones changed: the Delta II mission in 3-DOF and 6-DOF, the first second-stage burn's
// duration (phase 10) and the second burn's (phase 12) changed after a whole run.
TEST(ResumeMission, IsTheWholeRunWhenOnlyLaterPhasesChanged) {
  for (const char* dof : {"3", "6"}) {
    io::ConfigNode tree = io::load_config(source_dir() / "examples" / "delta2" / "mission.yaml");
    io::node_at_path(tree, "simulation.dof", {}).merge(io::ConfigNode::make_scalar(dof, {}));
    io::MissionParameters parameters(
        tree, {"phases[10].end.time_in_phase", "phases[12].end.time_in_phase"}, "test");
    sim::RunOptions keep;
    keep.keep_checkpoints = true;
    const std::vector<double> base_values = {260.0, 37.0};
    const sim::RunResult base = sim::run_mission(sim::FlightModel(parameters.apply(base_values)), keep);
    ASSERT_EQ(base.reason, sim::StopReason::completed) << base.message;
    ASSERT_EQ(base.checkpoints.size(), 13U);
    for (const auto& [values, phase] : {std::pair{std::vector<double>{261.5, 37.0}, 10UL},
                                        std::pair{std::vector<double>{260.0, 36.0}, 12UL}}) {
      const sim::FlightModel model(parameters.apply(values));
      const sim::RunResult whole = sim::run_mission(model, keep);
      const sim::RunResult resumed = sim::resume_mission(model, base, phase, keep);
      EXPECT_EQ(resumed.reason, whole.reason) << dof;
      EXPECT_TRUE(resumed.trajectory.rows == whole.trajectory.rows) << dof << "-DOF, phase " << phase;
      EXPECT_EQ(resumed.trajectory.phase_of_row, whole.trajectory.phase_of_row);
      ASSERT_EQ(resumed.events.size(), whole.events.size());
      for (std::size_t k = 0; k < whole.events.size(); ++k) {
        EXPECT_EQ(resumed.events[k].t_s, whole.events[k].t_s) << k;
        EXPECT_TRUE(resumed.events[k].sample == whole.events[k].sample) << k;
      }
      EXPECT_TRUE(resumed.final_state == whole.final_state) << dof;
      EXPECT_EQ(resumed.steps, whole.steps);
      EXPECT_EQ(resumed.rhs_evaluations, whole.rhs_evaluations);
      EXPECT_EQ(resumed.checkpoints.size(), whole.checkpoints.size());
    }
    EXPECT_THROW((void)sim::resume_mission(sim::FlightModel(parameters.apply(base_values)),
                                           sim::run_mission(sim::FlightModel(parameters.mission())),
                                           10),
                 InputError);  // a run without checkpoints cannot be resumed
  }
}

}  // namespace
}  // namespace simspace::testing
