/// Level 2 of the optimisation hierarchy on problems whose answer is known independently, and
/// the SLV-3-class maximum-payload example flown afterwards by the simulator
/// (examples/optimize/*.yaml, docs/optimization.md).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "optimize_testing.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/trajopt/mission_nlp.hpp"
#include "simspace_testing.hpp"

namespace simspace::testing {
namespace {

namespace fs = std::filesystem;
constexpr double k_deg = std::numbers::pi / 180.0;

struct FlatEarth {
  std::shared_ptr<io::MissionProblem> problem;
  trajopt::MissionNlpResult result;
};

FlatEarth solve_flat_earth(const std::string& name, const std::string& method = "") {
  FlatEarth f{load_optimize_problem(name), {}};
  trajopt::MissionNlpOptions o = f.problem->options;
  if (!method.empty()) o.method = method;
  f.result = trajopt::solve_mission_nlp(f.problem->nlp, o);
  return f;
}

// The linear tangent law's two parameters, optimised by the method of multipliers.
const FlatEarth& linear_tangent_by_multipliers() {
  static const FlatEarth f = solve_flat_earth("flat_earth_linear_tangent.yaml");
  return f;
}

TEST(OptimizeFlatEarth, LinearTangentMeetsTheEndConditions) {
  const FlatEarth& f = linear_tangent_by_multipliers();
  ASSERT_TRUE(f.result.converged) << f.result.message;
  // Tolerances of the problem file: 1 m in altitude, 1e-4 deg in flight-path angle.
  EXPECT_NEAR(final_value(f.result.run, "altitude"), 100e3, 1.0);
  EXPECT_NEAR(final_value(f.result.run, "gamma_inertial"), 0.0, 1e-4 * k_deg);
  std::printf("  linear tangent (multipliers): a = %.7f, b = %.8f 1/s, v = %.4f m/s, %d runs\n",
              f.result.values_si[0], f.result.values_si[1], f.result.best.objective,
              f.result.simulations);
}

TEST(OptimizeFlatEarth, NloptSlsqpAgreesWithTheMethodOfMultipliers) {
  const FlatEarth& m = linear_tangent_by_multipliers();
  const FlatEarth s = solve_flat_earth("flat_earth_linear_tangent.yaml", "nlopt:LD_SLSQP");
  ASSERT_TRUE(s.result.converged) << s.result.message;
  // Both stop within the constraint tolerances (1 m, 1e-4 deg) of the same optimum: the
  // parameters then agree to ~1e-5 relative and the speed to a few mm/s.
  constexpr double k_parameter_rel_tol = 1e-4;
  constexpr double k_speed_tol_m_s = 0.02;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.result.values_si[i], m.result.values_si[i],
                k_parameter_rel_tol * std::abs(m.result.values_si[i]))
        << m.problem->nlp.variables[i].name;
  }
  EXPECT_NEAR(s.result.best.objective, m.result.best.objective, k_speed_tol_m_s);
  // Each SLSQP iterate pays 2n + 1 = 5 runs for the objective's central-difference gradient;
  // the constraint Jacobians at the same points come from the evaluation cache (before they
  // did, the same solve took 81 runs). One history row per iterate.
  const auto iterates = static_cast<int>(s.result.iterations.size()) - 1;
  ASSERT_GE(iterates, 2);
  std::printf("  SLSQP: a = %.7f, b = %.8f 1/s, v = %.4f m/s, %d runs, %d iterates\n",
              s.result.values_si[0], s.result.values_si[1], s.result.best.objective,
              s.result.simulations, iterates);
  for (std::size_t k = 1; k + 1 < s.result.iterations.size(); ++k) {
    const int cost = s.result.iterations[k].simulations - s.result.iterations[k - 1].simulations;
    EXPECT_GE(cost, 5) << "iterate " << k;
  }
  // The step study's runs (7 per variable, once, before the first iterate) come on top.
  EXPECT_EQ(s.result.step_study_simulations, 14);
  EXPECT_LE(s.result.simulations - s.result.step_study_simulations, 6 * iterates + 1);
}

TEST(OptimizeFlatEarth, FreePitchProgrammeConvergesToTheLinearTangentLaw) {
  const FlatEarth& lt = linear_tangent_by_multipliers();
  const FlatEarth table = solve_flat_earth("flat_earth_pitch_table.yaml");
  ASSERT_TRUE(table.result.converged) << table.result.message;
  // Linear tangent steering is optimal for this problem, so the seven-node table can approach
  // its speed but not beat it (beyond the end-condition tolerances, worth ~0.05 m/s).
  constexpr double k_not_better_m_s = 0.05;
  // A piecewise-linear programme with 22 s between nodes loses a little (observed 0.35 m/s).
  constexpr double k_close_m_s = 1.0;
  EXPECT_LE(table.result.best.objective, lt.result.best.objective + k_not_better_m_s);
  EXPECT_GE(table.result.best.objective, lt.result.best.objective - k_close_m_s);
  // The nodes lie on the law: the optimal chords of a curve that turns by up to 1.7 deg/s
  // (near 100 s) depart from it by about a degree between 22 s nodes.
  constexpr double k_node_tol_deg = 2.0;
  const double a = lt.result.values_si[0];
  const double b = lt.result.values_si[1];
  const std::vector<double> times = {0, 22, 44, 66, 88, 110, 133};
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double law_deg = std::atan(a - b * times[i]) / k_deg;
    const double node_deg = table.result.values_si[i] / k_deg;
    worst = std::max(worst, std::abs(node_deg - law_deg));
    EXPECT_NEAR(node_deg, law_deg, k_node_tol_deg) << "node at " << times[i] << " s";
  }
  std::printf("  pitch table: v = %.4f m/s (linear tangent %.4f), worst node %.3f deg\n",
              table.result.best.objective, lt.result.best.objective, worst);
}

// ---- SLV-3-class maximum payload to a 400 km circular orbit --------------------------------

TEST(OptimizeSlv3, MaximumPayloadTo400KmUnderTheDynamicPressureLimit) {
  const auto p = load_optimize_problem("slv3_max_payload.yaml");
  const trajopt::MissionNlpResult r = trajopt::solve_mission_nlp(p->nlp, p->options);
  ASSERT_TRUE(r.converged) << r.message;
  // The problem's own tolerances: a within 0.2 km, e <= 3e-4 (+1e-5), q <= 100 kPa (+0.2).
  EXPECT_NEAR(final_value(r.run, "orbit_a"), 6778.137e3, 200.0);
  EXPECT_LE(final_value(r.run, "orbit_e"), 3e-4 + 1e-5);
  double q_max = 0.0;
  for (double q : r.run.trajectory.column("qbar")) q_max = std::max(q_max, q);
  EXPECT_LE(q_max, 100.2e3);
  // More payload than a feasible neighbour of the nominal mission could carry: the method of
  // multipliers stalls at 29.8-30.7 kg on this problem (docs/optimization.md), SLSQP finds
  // 34.2 kg. A regression below 33 kg is a failure of the solver, not of the vehicle.
  constexpr double k_min_payload_kg = 33.0;
  EXPECT_GE(r.best.objective, k_min_payload_kg);
  std::printf("  payload %.3f kg, a %.3f km, e %.2e, max q %.2f kPa, %d runs, %.2f s\n",
              r.best.objective, final_value(r.run, "orbit_a") / 1e3, final_value(r.run, "orbit_e"),
              q_max / 1e3, r.simulations, r.wall_time_s);

  // The optimised mission, as `simspace optimize` writes it, flown by the simulator.
  const fs::path dir = fs::temp_directory_path() / "simspace_optimize_slv3";
  fs::remove_all(dir);
  io::write_mission_optimisation(*p, r, dir);
  for (const char* f : {"mission.yaml", "history.csv", "summary.json", "trajectory.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const auto fly = [&](int dof) {
    std::vector<std::string> set;
    set.push_back(dof == 3 ? "simulation.dof=3" : "simulation.dof=6");
    const sim::FlightModel model(io::load_mission(dir / "mission.yaml", set));
    return sim::run_mission(model);
  };
  // 3-DOF at the mission's own rk4 0.01 s: the optimisation ran rk4 0.5 s, within ~1 km.
  const sim::RunResult three = fly(3);
  ASSERT_EQ(three.reason, sim::StopReason::completed) << three.message;
  constexpr double k_3dof_km = 4.0;
  EXPECT_NEAR(final_value(three, "perigee_altitude"), 400e3, k_3dof_km * 1e3);
  EXPECT_NEAR(final_value(three, "apogee_altitude"), 400e3, k_3dof_km * 1e3);
  // 6-DOF: the attitude follows its command through the torquer (wn 4 rad/s) with the rate
  // fed forward, the pitch-rate laws start from the 6-DOF attitude of each phase start and
  // the fourth stage flies on its spin alone. Observed 395.9 x 402.4 km; 8 km (2 % of the
  // altitude, twice the observed perigee miss) on each. Without the gravity turn's rate
  // feed-forward the orbit was 320 x 413 km.
  constexpr double k_6dof_km = 8.0;
  const sim::RunResult six = fly(6);
  ASSERT_EQ(six.reason, sim::StopReason::completed) << six.message;
  EXPECT_NEAR(final_value(six, "perigee_altitude"), 400e3, k_6dof_km * 1e3);
  EXPECT_NEAR(final_value(six, "apogee_altitude"), 400e3, k_6dof_km * 1e3);
  double q6 = 0.0;
  for (double q : six.trajectory.column("qbar")) q6 = std::max(q6, q);
  EXPECT_LE(q6, 100.2e3);
  std::printf("  flown: 3-DOF %.2f x %.2f km, 6-DOF %.2f x %.2f km (max q %.2f kPa)\n",
              final_value(three, "perigee_altitude") / 1e3,
              final_value(three, "apogee_altitude") / 1e3,
              final_value(six, "perigee_altitude") / 1e3, final_value(six, "apogee_altitude") / 1e3,
              q6 / 1e3);
  fs::remove_all(dir);
}

/// Two solves that must be the same bit for bit: the same runs, iterates (their values, run
/// counts and constraint values) and result.
void expect_the_same_solve(const trajopt::MissionNlpResult& a, const trajopt::MissionNlpResult& b) {
  EXPECT_EQ(a.simulations, b.simulations);
  ASSERT_EQ(a.iterations.size(), b.iterations.size());
  for (std::size_t k = 0; k < a.iterations.size(); ++k) {
    EXPECT_EQ(a.iterations[k].point.values_si, b.iterations[k].point.values_si) << k;
    EXPECT_EQ(a.iterations[k].simulations, b.iterations[k].simulations) << k;
    EXPECT_EQ(a.iterations[k].point.constraints, b.iterations[k].point.constraints) << k;
  }
  EXPECT_EQ(a.values_si, b.values_si);
}

// The runs of a gradient fly together on threads, each with its own copy of the mission; the
// cache answers the solver in its own order, so the solve is the same bit for bit.
TEST(OptimizeSlv3, ThreadsChangeNothingButTheWallTime) {
  const auto p = load_optimize_problem("slv3_max_payload.yaml");
  trajopt::MissionNlpOptions one = p->options;
  one.threads = 1;
  trajopt::MissionNlpOptions two = p->options;
  two.threads = 2;
  expect_the_same_solve(trajopt::solve_mission_nlp(p->nlp, one),
                        trajopt::solve_mission_nlp(p->nlp, two));
}

// Runs that differ from a cached one only from some phase on resume it at that phase's
// checkpoint (the kick, the stage-2 and stage-3 rates, the coast attitude); the solve is the
// same bit for bit as with whole runs.
TEST(OptimizeSlv3, ResumedRunsChangeNothingButTheCost) {
  const auto p = load_optimize_problem("slv3_max_payload.yaml");
  trajopt::MissionNlpOptions whole = p->options;
  whole.resume_runs = false;
  whole.threads = 1;
  trajopt::MissionNlpOptions resumed = p->options;
  resumed.threads = 1;
  const trajopt::MissionNlpResult a = trajopt::solve_mission_nlp(p->nlp, whole);
  const trajopt::MissionNlpResult b = trajopt::solve_mission_nlp(p->nlp, resumed);
  expect_the_same_solve(a, b);
  EXPECT_EQ(a.resumed_simulations, 0);
  // Four of the six variables act from a later phase: most difference runs resume.
  EXPECT_GT(b.resumed_simulations, b.simulations / 3);
  std::printf("  %d of %d runs resumed\n", b.resumed_simulations, b.simulations);
}

// The paper's method on the same problem: the method of multipliers (eq. 60) with the BFGS
// inner minimiser, from the same start, against SLSQP.
TEST(OptimizeSlv3, MethodOfMultipliersReachesTheSlsqpOptimum) {
  const auto p = load_optimize_problem("slv3_max_payload.yaml");
  trajopt::MissionNlpOptions slsqp = p->options;
  slsqp.method = "nlopt:LD_SLSQP";
  trajopt::MissionNlpOptions mom = p->options;
  mom.method = "multipliers";
  const trajopt::MissionNlpResult s = trajopt::solve_mission_nlp(p->nlp, slsqp);
  const trajopt::MissionNlpResult m = trajopt::solve_mission_nlp(p->nlp, mom);
  ASSERT_TRUE(s.converged) << s.message;
  // Converged includes a KKT residual below 1e-5: a stall (the 30.2 kg end point of the
  // earlier inner scheme, residual ~3e-3) is reported as not converged.
  ASSERT_TRUE(m.converged) << m.message;
  EXPECT_NEAR(final_value(m.run, "orbit_a"), 6778.137e3, 200.0);
  EXPECT_LE(final_value(m.run, "orbit_e"), 3e-4 + 1e-5);
  // Both stop anywhere within the constraint tolerances: the max-q limit's multiplier (0.905
  // per 10 kPa of scaled payload, scale 10 kg) makes its 0.2 kPa tolerance worth 0.18 kg of
  // payload; the a and e tolerances are worth < 1e-3 kg. 0.2 kg.
  constexpr double k_payload_agreement_kg = 0.2;
  EXPECT_NEAR(m.best.objective, s.best.objective, k_payload_agreement_kg);
  std::printf("  multipliers %.3f kg (%d runs, %zu outer), SLSQP %.3f kg (%d runs)\n",
              m.best.objective, m.simulations, m.iterations.size() - 1, s.best.objective,
              s.simulations);
}

TEST(OptimizeSlv3, FromTheSlsqpOptimumLeastSquaresMultipliersConvergeAtOnce) {
  // Level 3 starts from level 2's solution (paper §3.3 i). SLSQP gives no multipliers, so the
  // method of multipliers estimates them there by least squares (solver.initial_multipliers:
  // least_squares, §3.2 step i) instead of starting from zero. Measured from the SLSQP
  // optimum: 41 runs with them, 4,492 with zero multipliers (both within the tolerances).
  constexpr int k_max_runs_from_the_optimum = 100;
  const auto p = load_optimize_problem("slv3_max_payload.yaml");
  trajopt::MissionNlpOptions slsqp = p->options;
  slsqp.method = "nlopt:LD_SLSQP";
  const trajopt::MissionNlpResult s = trajopt::solve_mission_nlp(p->nlp, slsqp);
  ASSERT_TRUE(s.converged) << s.message;
  trajopt::MissionNlp from_optimum = p->nlp;
  for (std::size_t i = 0; i < from_optimum.variables.size(); ++i) {
    from_optimum.variables[i].initial = s.values_si[i];
  }
  trajopt::MissionNlpOptions mom = p->options;
  mom.method = "multipliers";
  mom.multipliers.least_squares_start = true;
  const trajopt::MissionNlpResult m = trajopt::solve_mission_nlp(from_optimum, mom);
  ASSERT_TRUE(m.converged) << m.message;
  constexpr double k_payload_agreement_kg = 0.2;  // as in MethodOfMultipliersReachesTheSlsqpOptimum
  EXPECT_NEAR(m.best.objective, s.best.objective, k_payload_agreement_kg);
  EXPECT_LE(m.simulations, k_max_runs_from_the_optimum);
  std::printf("  from the SLSQP optimum %.4f kg: multipliers with least-squares start %.4f kg "
              "in %d runs\n",
              s.best.objective, m.best.objective, m.simulations);
}

}  // namespace
}  // namespace simspace::testing
