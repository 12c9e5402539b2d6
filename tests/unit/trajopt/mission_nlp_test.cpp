/// The trajectory NLP's outcome on a problem whose "simulation" is a formula: which of the
/// evaluated points it returns (the best one), and the run budget over the whole solve.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "simspace/sim/trajectory.hpp"
#include "simspace/trajopt/mission_nlp.hpp"

namespace simspace::trajopt {
namespace {

/// Tolerance of the problem's constraint on the radius: loose, so that many evaluated points
/// lie within it and the one a solver stops at is rarely the best of them.
constexpr double k_radius_tol = 1e-3;

/// One point the solver had flown, as the test itself judges it.
struct Flown {
  std::vector<double> values;
  double objective = 0.0;
  double violation = 0.0;  ///< abs(x0^2 + x1^2 - r^2)
};

/// min x0 + 2 x1 subject to x0^2 + x1^2 = r^2 on [lower, upper]^2: the "run" has one row whose
/// `mass` column is the objective and whose `altitude` column is the squared radius. Every
/// run is logged in `flown`.
MissionNlp circle_problem(std::vector<Flown>& flown, double lower, double upper,
                          double radius_sq = 1.0) {
  MissionNlp p;
  for (const char* name : {"x0", "x1"}) {
    DesignVariable v;
    v.name = name;
    v.lower = lower;
    v.upper = upper;
    v.initial = lower + 0.8 * (upper - lower);
    p.variables.push_back(v);
  }
  p.objective.value = RunValue{"mass", RunInstant{}};
  TerminalConstraint c;
  c.label = "radius";
  c.value = RunValue{"altitude", RunInstant{}};
  c.target = radius_sq;
  c.tolerance = k_radius_tol;
  c.scale = 1.0;
  p.terminal.push_back(c);
  p.simulate = [&flown, radius_sq](const std::vector<double>& x) {
    sim::RunResult run;
    std::vector<double> row(sim::trajectory_columns().size(), 0.0);
    const double objective = x[0] + 2.0 * x[1];
    const double r_sq = x[0] * x[0] + x[1] * x[1];
    row[sim::column_index("mass")] = objective;
    row[sim::column_index("altitude")] = r_sq;
    run.trajectory.rows.push_back(row);
    flown.push_back(Flown{x, objective, std::abs(r_sq - radius_sq)});
    return run;
  };
  return p;
}

/// The point the rule picks among `flown`: the smallest objective within the tolerance, or,
/// when none is, the smallest violation.
const Flown& best_of(const std::vector<Flown>& flown) {
  const Flown* best = nullptr;
  for (const Flown& f : flown) {
    if (f.violation > k_radius_tol) continue;
    if (best == nullptr || f.objective < best->objective) best = &f;
  }
  if (best != nullptr) return *best;
  for (const Flown& f : flown) {
    if (best == nullptr || f.violation < best->violation) best = &f;
  }
  return *best;
}

void expect_returns_the_best(const MissionNlpResult& r, const std::vector<Flown>& flown) {
  ASSERT_FALSE(flown.empty());
  const Flown& best = best_of(flown);
  ASSERT_EQ(r.values_si.size(), 2u);
  // The very point: its values are copied, not recomputed.
  EXPECT_EQ(r.values_si, best.values);
  EXPECT_EQ(r.best.values_si, best.values);
  EXPECT_EQ(r.best.objective, best.objective);
  ASSERT_FALSE(r.run.trajectory.rows.empty());
  EXPECT_EQ(r.run.trajectory.rows.back()[sim::column_index("mass")], best.objective);
}

TEST(MissionNlpBestPoint, AnUnfinishedSolveReturnsTheBestFeasiblePointItFlew) {
  // Stopped early: the method of multipliers after two outer iterations, SLSQP after a few
  // runs, each before its own stopping test is met.
  for (const std::string method : {"multipliers", "nlopt:LD_SLSQP"}) {
    SCOPED_TRACE(method);
    std::vector<Flown> flown;
    const MissionNlp p = circle_problem(flown, -2.0, 2.0);
    MissionNlpOptions o;
    o.method = method;
    o.multipliers.max_outer = 2;
    if (method != "multipliers") o.max_simulations = 12;
    const MissionNlpResult r = solve_mission_nlp(p, o);
    EXPECT_FALSE(r.converged);
    expect_returns_the_best(r, flown);
  }
}

TEST(MissionNlpBestPoint, AConvergedSolveReturnsItsOwnEndPoint) {
  // Points within the loose tolerance can beat the solution on the objective (by about the
  // tolerance times the multiplier, sqrt(5)/2); a converged solver's point is kept instead.
  for (const std::string method : {"multipliers", "nlopt:LD_SLSQP"}) {
    SCOPED_TRACE(method);
    std::vector<Flown> flown;
    const MissionNlp p = circle_problem(flown, -2.0, 2.0);
    MissionNlpOptions o;
    o.method = method;
    const MissionNlpResult r = solve_mission_nlp(p, o);
    ASSERT_TRUE(r.converged) << r.message;
    // The NLP sees x / 4 (the default scale: the bound range).
    constexpr double k_scale = 4.0;
    ASSERT_EQ(r.nlp.x.size(), 2);
    EXPECT_EQ(r.values_si, (std::vector<double>{r.nlp.x[0] * k_scale, r.nlp.x[1] * k_scale}));
    EXPECT_LE(r.best.max_violation, 1.0);
  }
}

TEST(MissionNlpBestPoint, WithoutAFeasiblePointTheLeastInfeasibleIsReturned) {
  // On [1.5, 3]^2 the radius is at least sqrt(4.5) > 1: no point meets x0^2 + x1^2 = 1.
  for (const std::string method : {"multipliers", "nlopt:LD_SLSQP"}) {
    SCOPED_TRACE(method);
    std::vector<Flown> flown;
    const MissionNlp p = circle_problem(flown, 1.5, 3.0);
    MissionNlpOptions o;
    o.method = method;
    const MissionNlpResult r = solve_mission_nlp(p, o);
    EXPECT_FALSE(r.converged);
    expect_returns_the_best(r, flown);
  }
}

TEST(MissionNlpRunBudget, BoundsTheRunsOfTheWholeSolve) {
  // Each method needs more runs than this for the circle problem (multipliers ~100 over
  // several outer iterations, SLSQP ~40 with its central differences).
  constexpr int k_budget = 15;
  for (const std::string method : {"multipliers", "nlopt:LD_SLSQP"}) {
    SCOPED_TRACE(method);
    std::vector<Flown> flown;
    const MissionNlp p = circle_problem(flown, -2.0, 2.0);
    MissionNlpOptions o;
    o.method = method;
    o.max_simulations = k_budget;
    const MissionNlpResult r = solve_mission_nlp(p, o);
    EXPECT_LE(static_cast<int>(flown.size()), k_budget);
    EXPECT_EQ(r.simulations, static_cast<int>(flown.size()));
    EXPECT_FALSE(r.converged);
    EXPECT_NE(r.message.find("budget"), std::string::npos) << r.message;
    expect_returns_the_best(r, flown);
  }
}

}  // namespace
}  // namespace simspace::trajopt
