/// Problem files of the level-2 trajectory NLP (io/mission_problem.hpp) and the `set:` key of
/// mission files (io/config_loader.hpp): what is read, and bad input named by file, line, key.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;

fs::path flat_earth() {
  return testing::source_dir() / "examples" / "optimize" / "flat_earth_linear_tangent_mission.yaml";
}

/// A problem file in a scratch folder naming the flat-earth mission, with `body` appended.
fs::path write_problem(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / "simspace_mission_problem_test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream out(file);
  out << "mission: '" << flat_earth().string() << "'\n" << body;
  return file;
}

std::shared_ptr<MissionProblem> load(const fs::path& file) {
  const ConfigNode root = load_config(file);
  auto p = load_mission_problem(root, file);
  root.require_all_used();
  return p;
}

const std::string k_variables =
    "design_variables:\n"
    "  - {name: a, key: 'phases[0].guidance.linear_tangent.a', lower: 0, upper: 20}\n"
    "  - {name: b, key: 'phases[0].guidance.linear_tangent.b', upper: 0.2 Hz, lower: 0 Hz}\n";

TEST(MissionProblem, ReadsVariablesObjectiveAndConstraintsInSi) {
  const auto p = load(write_problem(
      "good", k_variables +
                  "objective: {maximise: v_inertial, at: end, scale: 1 km/s}\n"
                  "constraints:\n"
                  "  - {variable: altitude, at: burn, equals: 100 km, tolerance: 1 m}\n"
                  "  - {variable: gamma_inertial, at: end, min: -0.5 deg, tolerance: 0.01 deg}\n"
                  "  - {variable: axial_load_factor, max: 6, tolerance: 0.01}\n"
                  "solver: {method: multipliers, stationarity_tol: 2e-5, initial_inner_tol: 0.1,\n"
                  "         inner_tol_reduction: 0.5, structured_derivatives: false}\n"));
  // The method of multipliers' keys (docs/optimization.md), here all off their defaults.
  EXPECT_DOUBLE_EQ(p->options.multipliers.stationarity_tol, 2e-5);
  EXPECT_DOUBLE_EQ(p->options.multipliers.initial_inner_tol, 0.1);
  EXPECT_DOUBLE_EQ(p->options.multipliers.inner_tol_reduction, 0.5);
  EXPECT_FALSE(p->options.multipliers.structured_derivatives);
  ASSERT_EQ(p->nlp.variables.size(), 2u);
  // Initial values come from the mission when not given: a = 2.75, b = 0.0195 1/s.
  EXPECT_DOUBLE_EQ(p->nlp.variables[0].initial, 2.75);
  EXPECT_DOUBLE_EQ(p->nlp.variables[1].initial, 0.0195);
  EXPECT_DOUBLE_EQ(p->nlp.objective.scale, 1000.0);
  ASSERT_EQ(p->nlp.terminal.size(), 2u);
  EXPECT_EQ(p->nlp.terminal[0].value.at.kind, trajopt::RunInstant::Kind::phase_end);
  EXPECT_DOUBLE_EQ(p->nlp.terminal[0].target, 100e3);  // altitude column in m
  EXPECT_DOUBLE_EQ(p->nlp.terminal[0].scale, 1000.0);  // default: 1000 tolerances
  EXPECT_DOUBLE_EQ(p->nlp.terminal[1].target, -0.5 * constants::k_deg);  // gamma in rad
  EXPECT_DOUBLE_EQ(p->nlp.terminal[1].tolerance, 0.01 * constants::k_deg);
  ASSERT_EQ(p->nlp.path.size(), 1u);
  EXPECT_DOUBLE_EQ(p->nlp.path[0].limit, 6.0);
  // One evaluation flies the mission with the values written into its keys.
  const trajopt::MissionEvaluation e = trajopt::evaluate_mission(p->nlp, {2.75, 0.0195});
  EXPECT_EQ(e.stop, sim::StopReason::completed);
  EXPECT_GT(e.objective, 5000.0);
}

/// Loading `body` fails with InputError whose message contains `what`.
void expect_error(const std::string& name, const std::string& body, const std::string& what) {
  const fs::path file = write_problem(name, body);
  try {
    load(file);
    FAIL() << "no error for " << name;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".yaml"), std::string::npos) << e.what();
  }
}

TEST(MissionProblem, BadInputIsNamed) {
  const std::string obj = "objective: {maximise: v_inertial, at: end}\n";
  expect_error("unknown_column", k_variables + obj +
                                     "constraints: [{variable: altitud, at: end, equals: 1 km, "
                                     "tolerance: 1 m}]\n",
               "altitud");
  expect_error("equality_without_at",
               k_variables + obj + "constraints: [{variable: altitude, equals: 1 km, tolerance: 1 m}]\n",
               "needs at:");
  expect_error("unknown_phase", k_variables + "objective: {maximise: v_inertial, at: coast}\n",
               "coast");
  expect_error("missing_tolerance",
               k_variables + obj + "constraints: [{variable: altitude, at: end, equals: 1 km}]\n",
               "tolerance");
  expect_error("wrong_dimension",
               k_variables + obj +
                   "constraints: [{variable: altitude, at: end, equals: 3 kg, tolerance: 1 m}]\n",
               "length");
  expect_error("initial_outside_bounds",
               "design_variables: [{name: a, key: 'phases[0].guidance.linear_tangent.a', "
               "initial: 30, lower: 0, upper: 20}]\n" + obj,
               "outside");
  expect_error("key_the_mission_does_not_read",
               "design_variables: [{name: z, key: 'launch.elevation', initial: 1, lower: 0, "
               "upper: 2}]\n" + obj,
               "launch.elevation");
  expect_error("unknown_problem_key", k_variables + obj + "solvr: {method: multipliers}\n",
               "solvr");
  expect_error("inner_tol_reduction_above_one",
               k_variables + obj + "solver: {method: multipliers, inner_tol_reduction: 2}\n",
               "inner_tol_reduction");
}

TEST(MissionFileSet, AppliesKeyPathsAfterTheFileAndItsIncludes) {
  const fs::path dir = fs::temp_directory_path() / "simspace_set_test";
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << "a: {b: 1, c: [10, 20, 30]}\nd: 4\n";
  std::ofstream(dir / "top.yaml") << "include: [base.yaml]\n"
                                     "d: 5\n"
                                     "set:\n"
                                     "  a.c[1]: 25\n"
                                     "  d: 6\n"
                                     "  e.f: new\n";
  const ConfigNode root = load_config(dir / "top.yaml");
  EXPECT_EQ(root.at("a").at("b").as_int(), 1);
  EXPECT_EQ(root.at("a").at("c").element(1).as_int(), 25);
  EXPECT_EQ(root.at("d").as_int(), 6);  // set wins over the file's own key
  EXPECT_EQ(root.at("e").at("f").as_string(), "new");
  EXPECT_FALSE(root.has("set"));
  std::ofstream(dir / "bad.yaml") << "a: {c: [1]}\nset:\n  a.c[3]: 2\n";
  try {
    load_config(dir / "bad.yaml");
    FAIL() << "index out of range accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, (dir / "bad.yaml").string());
    EXPECT_EQ(e.where().line, 3);
  }
}

}  // namespace
}  // namespace simspace::io
