/// `solver.derivatives: sensitivities`: the objective's gradient and the constraints'
/// Jacobians of the example problems from one sensitivity run (trajopt/mission_derivatives.hpp)
/// against studied central differences of the problem's own functions, and a solve with them.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "optimize_testing.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/trajopt/mission_derivatives.hpp"
#include "simspace/trajopt/mission_nlp.hpp"
#include "studied_differences.hpp"

namespace simspace::trajopt {
namespace {

/// Agreement asked of the sensitivities against the studied differences.
constexpr double k_rel_tol = 1e-6;
/// Plus an allowance of 1e-6 of each function's own scale in the problem (its constraint's
/// scale; the objective's) per design scale: for derivatives that are nought in truth (the
/// launch time's on a, e and q, the same flight in the rotating frame), the rounding of
/// their terms' cancellation (terms of ~6e6 m per rad, differenced to ~1e-10).
constexpr double k_allowance = 1e-6;
constexpr double k_launch_time_allowance = 1e-4;

/// The example problem `name` with its derivatives by sensitivities; `exact_events`: its
/// runs' events located to 1e-12 s instead of the example's 1e-9 s, so that the differences
/// of whole runs that check the derivatives see no bracket noise.
std::shared_ptr<io::MissionProblem> with_sensitivities(const std::string& name,
                                                       bool exact_events = false) {
  auto file = testing::optimize_example(name);
  if (exact_events) {
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "simulation.event_tolerance: 1e-9 s";
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << name;
    text.replace(at, from.size(), "simulation.event_tolerance: 1e-12 s");
    const std::string mission = "mission: ";
    const std::size_t m = text.find("\n" + mission) + 1;
    text.insert(m + mission.size(), (testing::optimize_example("") .string()));
    const auto dir = testing::test_scratch_dir("simspace_optimize_sensitivities");
    file = dir / name;
    std::ofstream(file) << text;
  }
  const std::vector<std::string> set = {"solver.derivatives=sensitivities"};
  const io::ConfigNode root = io::load_config(file, set);
  root.ignore("name");
  root.ignore("description");
  auto p = io::load_mission_problem(root, file);
  root.require_all_used();
  return p;
}

/// (objective, terminal values, path functionals) at `values`, as the solver reads them.
VecX functions(const MissionNlp& nlp, const std::vector<double>& values) {
  const MissionEvaluation e = evaluate_mission(nlp, values);
  VecX out(1 + static_cast<Eigen::Index>(e.constraints.size()));
  out[0] = e.objective;
  for (std::size_t k = 0; k < e.constraints.size(); ++k) {
    out[static_cast<Eigen::Index>(k) + 1] = e.constraints[k];
  }
  return out;
}

void check_derivatives(const std::string& name) {
  const auto p = with_sensitivities(name, true);
  const MissionNlp& nlp = p->nlp;
  std::vector<double> x0;
  for (const DesignVariable& v : nlp.variables) x0.push_back(v.initial);
  const sim::SensitivityRunOptions request = sensitivity_request(nlp);
  const MissionDerivatives d =
      mission_derivatives(nlp, x0, nlp.fly_sensitivities(x0, request), request);
  const VecX f0 = functions(nlp, x0);
  // The same values as the plain run's (to the rounding of the two flights).
  EXPECT_NEAR(d.objective, f0[0], 1e-9 * std::max(1.0, std::abs(f0[0])));
  std::vector<double> scales = {nlp.objective.scale};
  for (const TerminalConstraint& c : nlp.terminal) scales.push_back(c.scale);
  for (std::size_t k = 0; k < nlp.path.size(); ++k) scales.push_back(1.0);  // T_s is scaled
  for (std::size_t i = 0; i < nlp.variables.size(); ++i) {
    const double scale = nlp.variables[i].scale > 0.0 ? nlp.variables[i].scale
                                                      : default_scale(nlp.variables[i]);
    std::vector<VecX> estimates;
    for (double f : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
      std::vector<double> hi = x0, lo = x0;
      hi[i] += f * scale;
      lo[i] -= f * scale;
      estimates.push_back((functions(nlp, hi) - functions(nlp, lo)) / (2.0 * f * scale));
    }
    for (Eigen::Index k = 0; k < f0.size(); ++k) {
      const double fd = testing::studied_component(estimates, k);
      const Eigen::Index j = static_cast<Eigen::Index>(i);
      const std::size_t nt = nlp.terminal.size();
      const double sens = k == 0 ? d.d_objective[j]
                          : static_cast<std::size_t>(k) <= nt
                              ? d.d_terminal(k - 1, j)
                              : d.d_path(k - 1 - static_cast<Eigen::Index>(nt), j);
      // The launch time (the earth's rotation angle at the epoch) leaves the flight the same
      // in the rotating frame: its derivatives of a, e and q are nought in truth, the
      // cancellation of terms of ~6e6 m per rad; on the path functional (a sum over a
      // sample per second of flight and their instants) that rounding reaches 2e-3 per rad
      // (3e-5 per degree).
      const double allowance = nlp.variables[i].name == "launch_angle" ? k_launch_time_allowance
                                                                       : k_allowance;
      EXPECT_NEAR(sens, fd,
                  k_rel_tol * std::abs(fd) +
                      allowance * scales[static_cast<std::size_t>(k)] / scale)
          << name << ": d(function " << k << ")/d(" << nlp.variables[i].name << ")";
    }
  }
}

TEST(OptimizeSensitivities, Slv3DerivativesMatchStudiedDifferencesOfTheProblem) {
  check_derivatives("slv3_max_payload.yaml");
}

TEST(OptimizeSensitivities, Delta2DerivativesMatchStudiedDifferencesOfTheProblem) {
  check_derivatives("delta2_max_payload.yaml");
}

TEST(OptimizeSensitivities, Slv3SolvedWithSensitivitiesReachesTheDifferencesOptimum) {
  const auto exact = with_sensitivities("slv3_max_payload.yaml");
  const auto differenced = testing::load_optimize_problem("slv3_max_payload.yaml");
  const MissionNlpResult a = solve_mission_nlp(exact->nlp, exact->options);
  const MissionNlpResult b = solve_mission_nlp(differenced->nlp, differenced->options);
  EXPECT_TRUE(a.converged) << a.message;
  EXPECT_TRUE(b.converged) << b.message;
  // Both within the problem's tolerances: the payloads within 1e-3 kg (a tolerance's worth).
  EXPECT_NEAR(a.best.objective, b.best.objective, 1e-3);
  EXPECT_LE(a.best.max_violation, 1.0);
  EXPECT_GT(a.sensitivity_runs, 0);
  EXPECT_LT(a.simulations, b.simulations / 4);  // no difference points
  std::printf("SLV-3: sensitivities %.6f kg in %d runs + %d sensitivity runs, %.2f s; "
              "differences %.6f kg in %d runs, %.2f s\n",
              a.best.objective, a.simulations, a.sensitivity_runs, a.wall_time_s,
              b.best.objective, b.simulations, b.wall_time_s);
}

TEST(OptimizeSensitivities, ADerivedValueIsRefusedAtItsKey) {
  const auto file = testing::optimize_example("slv3_keep_out.yaml");
  const std::vector<std::string> set = {"solver.derivatives=sensitivities"};
  const io::ConfigNode root = io::load_config(file, set);
  root.ignore("name");
  root.ignore("description");
  try {
    (void)io::load_mission_problem(root, file);
    FAIL() << "a range-safety value was accepted with sensitivities";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("derivatives"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("derived value"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simspace::trajopt
