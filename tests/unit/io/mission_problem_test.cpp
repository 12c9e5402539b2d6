/// Problem files of the level-2 trajectory NLP (io/mission_problem.hpp) and the `set:` key of
/// mission files (io/config_loader.hpp): what is read, and bad input named by file, line, key.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>
#include <vector>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;

fs::path flat_earth() {
  return testing::source_dir() / "examples" / "optimize" / "flat_earth_linear_tangent_mission.yaml";
}

/// A problem file in a scratch folder naming the flat-earth mission, with `body` appended.
fs::path write_problem(const std::string& name, const std::string& body) {
  const fs::path dir = simspace::testing::test_scratch_dir("simspace_mission_problem_test");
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

/// The InputError of loading the problem file `file` (fails the test if it loads).
InputError load_error(const fs::path& file) {
  try {
    load(file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << file;
  return InputError("", "none");
}

TEST(MissionProblem, UnknownSolverNamesAreNamedWhereTheyAreWritten) {
  const std::string obj = "objective: {maximise: v_inertial, at: end}\n";
  const struct {
    std::string solver;
    std::string key;
    std::string says;
  } cases[] = {
      {"solver: {method: slsqp}\n", "solver.method", "unknown method 'slsqp'"},
      {"solver: {method: 'nlopt:LD_SLSQPP'}\n", "solver.method", "LD_SLSQPP"},
      {"solver: {method: multipliers, minimiser: bgfs}\n", "solver.minimiser", "bgfs"},
      {"solver: {method: multipliers, minimiser: 'nlopt:GN_DIRECT'}\n", "solver.minimiser",
       "local NLopt algorithm"},
  };
  for (const auto& c : cases) {
    const fs::path file = write_problem("solver_names", k_variables + obj + c.solver);
    const InputError e = load_error(file);
    EXPECT_EQ(e.where().file, file.string()) << e.what();
    EXPECT_EQ(e.where().line, 6) << e.what();  // mission, 3 lines of variables, objective
    EXPECT_EQ(e.where().key, c.key) << e.what();
    EXPECT_NE(e.message().find(c.says), std::string::npos) << e.what();
  }
}

TEST(MissionProblem, AMissionFileThatCannotBeReadIsNamedAtTheMissionKey) {
  const fs::path dir = simspace::testing::test_scratch_dir("simspace_mission_problem_test");
  fs::create_directories(dir / "a_folder.yaml");
  for (const std::string mission : {"no_such_mission.yaml", "a_folder.yaml"}) {
    const fs::path file = dir / "missing_mission.yaml";
    std::ofstream(file) << "mission: " << mission << "\n" << k_variables;
    const InputError e = load_error(file);
    EXPECT_EQ(e.where().file, file.string()) << e.what();
    EXPECT_EQ(e.where().line, 1) << e.what();
    EXPECT_EQ(e.where().key, "mission") << e.what();
    EXPECT_NE(e.message().find(mission), std::string::npos) << e.what();
  }
}

// ---- A design variable driving several keys ------------------------------------------------

/// A flat-earth mission steered by a pitch table (angles in deg), its dry mass in t, written
/// into a scratch folder of its own (tests run in parallel); the problem file `name`.yaml
/// names it and has `variables`.
fs::path write_table_problem(const std::string& name, const std::string& variables) {
  const fs::path dir = fs::temp_directory_path() / "simspace_mission_problem_test" / name;
  fs::create_directories(dir);
  const fs::path common =
      testing::source_dir() / "examples" / "optimize" / "flat_earth_common.yaml";
  std::ofstream(dir / "table_mission.yaml")
      << "include: ['" << common.string() << "']\n"
      << "set: {\"vehicle.stages[0].dry.mass\": 1 t}\n"
      << "phases:\n"
      << "  - name: burn\n"
      << "    ignite: [engine]\n"
      << "    guidance:\n"
      << "      euler_angles:\n"
      << "        times: [0 s, 44 s, 88 s, 133 s]\n"
      << "        yaw: {values: [90, 90, 90, 90], unit: deg}\n"
      << "        pitch: [70 deg, 50 deg, 30 deg, 10 deg]\n"
      << "        ends: hold\n"
      << "    end: {burnout: engine}\n";
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "mission: table_mission.yaml\n"
                      << variables << "objective: {maximise: v_inertial, at: end}\n";
  return file;
}

/// The SI value of the mission key `key` as the parameters last wrote it.
double applied(const MissionProblem& p, const std::string& key) {
  ConfigNode tree = p.parameters->tree();
  return parse_quantity(node_at_path(tree, key, {}).as_string()).value_si;
}

/// Relative agreement of SI values that went through text at 17 significant digits, a unit
/// factor and back: two roundings of the division and one of the product, a few ulp.
constexpr double k_round_trip_rel_tol = 4.0 * std::numeric_limits<double>::epsilon();

const std::string k_pitch = "phases[0].guidance.euler_angles.pitch";

/// Agreement of a key's value with base + coefficient x offset: the values pass through text
/// at full precision, so only the round-off of that sum of ~1 rad terms (a few 1e-16) remains.
constexpr double k_key_tol_rad = 1e-15;

/// "[i]" (appended, not literal + std::string: GCC 12 warns falsely on that at -O3).
std::string fmt_index(int i) {
  std::string index = "[";
  index += std::to_string(i);
  index += "]";
  return index;
}

/// A scratch folder of the running test's own (tests run in parallel).
fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() / "simspace_mission_problem_test" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  return dir;
}

/// The optimised mission of `p` at `values` written as `simspace optimize` writes it, read
/// back by the mission loader: the text of each key's value after its `set:`.
class WrittenMission {
 public:
  WrittenMission(const MissionProblem& p, const std::vector<double>& values)
      : dir_(scratch_dir()),
        text_(optimised_mission_text(p, values, dir_)) {
    std::ofstream(dir_ / "optimised.yaml") << text_;
    tree_ = load_config(dir_ / "optimised.yaml");
  }
  std::string value(const std::string& key) {
    return node_at_path(tree_, key, {}).as_string();
  }
  const std::string& text() const { return text_; }

 private:
  fs::path dir_;
  std::string text_;
  ConfigNode tree_;
};

/// The unit of a quantity's text: what follows its last space.
std::string unit_of(const std::string& value) { return value.substr(value.rfind(' ') + 1); }

TEST(MissionProblemKeys, AnOffsetIsAddedToEveryKeyTimesItsCoefficient) {
  const auto p = load(write_table_problem(
      "offset", "design_variables:\n"
                "  - name: pitch_offset\n"
                "    keys: ['" + k_pitch + "[1]', {key: '" + k_pitch + "[2]', coefficient: 2},\n"
                "           {key: '" + k_pitch + "[3]', coefficient: -0.5}]\n"
                "    mode: offset\n"
                "    lower: -5 deg\n"
                "    upper: 5 deg\n"));
  ASSERT_EQ(p->nlp.variables.size(), 1u);
  EXPECT_EQ(p->nlp.variables[0].initial, 0.0);  // an offset starts from the mission as written
  const double offset = 1.5 * constants::k_deg;
  const trajopt::MissionEvaluation e = trajopt::evaluate_mission(p->nlp, {offset});
  EXPECT_EQ(e.stop, sim::StopReason::completed);
  EXPECT_NEAR(applied(*p, k_pitch + "[0]"), 70.0 * constants::k_deg, k_key_tol_rad);  // not driven
  EXPECT_NEAR(applied(*p, k_pitch + "[1]"), 51.5 * constants::k_deg, k_key_tol_rad);
  EXPECT_NEAR(applied(*p, k_pitch + "[2]"), 33.0 * constants::k_deg, k_key_tol_rad);
  EXPECT_NEAR(applied(*p, k_pitch + "[3]"), 9.25 * constants::k_deg, k_key_tol_rad);
  // The optimised mission sets every driven key, in the mission's unit (deg).
  WrittenMission written(*p, {offset});
  const std::vector<std::pair<int, double>> expected = {{1, 51.5}, {2, 33.0}, {3, 9.25}};
  for (const auto& [node, deg] : expected) {
    const std::string value = written.value(k_pitch + fmt_index(node));
    EXPECT_EQ(unit_of(value), "deg") << value;
    EXPECT_NEAR(parse_quantity(value).value_si, deg * constants::k_deg, k_key_tol_rad) << value;
  }
  EXPECT_EQ(written.text().find(k_pitch + "[0]"), std::string::npos) << written.text();
}

TEST(MissionProblemKeys, AValueIsWrittenIntoEveryKeyTimesItsCoefficient) {
  const auto p = load(write_table_problem(
      "value", "design_variables:\n"
               "  - {name: pitch_mid, keys: ['" + k_pitch + "[1]', '" + k_pitch + "[2]'],\n"
               "     initial: 40 deg, lower: 0 deg, upper: 90 deg}\n"));
  EXPECT_DOUBLE_EQ(p->nlp.variables[0].initial, 40.0 * constants::k_deg);
  (void)trajopt::evaluate_mission(p->nlp, {45.0 * constants::k_deg});
  EXPECT_NEAR(applied(*p, k_pitch + "[1]"), 45.0 * constants::k_deg, k_key_tol_rad);
  EXPECT_NEAR(applied(*p, k_pitch + "[2]"), 45.0 * constants::k_deg, k_key_tol_rad);
}

/// Loading the table problem with `variables` fails with InputError at `line` of the problem
/// file whose key contains `key`.
void expect_key_error(const std::string& name, const std::string& variables, int line,
                      const std::string& key) {
  const fs::path file = write_table_problem(name, variables);
  try {
    load(file);
    FAIL() << "no error for " << name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string()) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(e.where().key.find(key), std::string::npos) << e.what();
  }
}

TEST(MissionProblemKeys, BadKeysAreNamedByFileLineAndKey) {
  // Keys of different dimensions (an angle and a mass) cannot share one value.
  expect_key_error("mixed_units",
                   "design_variables:\n"
                   "  - name: mixed\n"
                   "    keys: ['" + k_pitch + "[1]',\n"
                   "           'vehicle.stages[0].dry.mass']\n"
                   "    mode: offset\n",
                   5, "keys[1]");
  expect_key_error("misspelt_coefficient",
                   "design_variables:\n"
                   "  - name: off\n"
                   "    keys: [{key: '" + k_pitch + "[1]', coeficient: 2}]\n"
                   "    mode: offset\n",
                   4, "coeficient");
  expect_key_error("unknown_mode",
                   "design_variables:\n"
                   "  - {name: off, keys: ['" + k_pitch + "[1]'], mode: offest}\n",
                   3, "mode");
  expect_key_error("key_and_keys",
                   "design_variables:\n"
                   "  - {name: off, key: '" + k_pitch + "[1]', keys: ['" + k_pitch + "[2]']}\n",
                   3, "keys");
  // Values that disagree give no initial value of their own.
  expect_key_error("values_disagree",
                   "design_variables:\n"
                   "  - {name: mid, keys: ['" + k_pitch + "[1]', '" + k_pitch + "[2]']}\n",
                   3, "initial");
  // A number of a list with one unit for all is not in SI, as the key's values are written.
  expect_key_error("common_unit_list",
                   "design_variables:\n"
                   "  - {name: yaw, key: 'phases[0].guidance.euler_angles.yaw.values[0]',\n"
                   "     lower: 80 deg, upper: 100 deg}\n",
                   3, "design_variables[0].key");
  // One key driven twice would take the value of whichever came last.
  expect_key_error("key_driven_twice",
                   "design_variables:\n"
                   "  - {name: a, key: '" + k_pitch + "[1]'}\n"
                   "  - {name: b, keys: ['" + k_pitch + "[2]', '" + k_pitch + "[1]'],\n"
                   "     initial: 40 deg}\n",
                   4, "keys[1]");
}

// ---- The optimised mission in the units of the mission file ---------------------------------

TEST(OptimisedMission, WritesEachKeyInTheUnitOfTheMissionFile) {
  const fs::path slv3 = testing::source_dir() / "examples" / "optimize" / "slv3_max_payload.yaml";
  const ConfigNode root = load_config(slv3);
  root.ignore("name");
  root.ignore("description");
  const auto p = load_mission_problem(root, slv3);
  root.require_all_used();
  // SI values off the file's round numbers: payload, kick, two pitch rates, coast yaw, pitch.
  const std::vector<double> values = {34.1789012345678, 9.35123456789 * constants::k_deg,
                                      -0.0123456789012345, -0.0045678901234567,
                                      2.37654321, -0.188888888};
  WrittenMission written(*p, values);
  const char* keys[] = {"vehicle.items[0].mass", "phases[1].guidance.pitch_kick.angle",
                        "phases[5].guidance.pitch_rate.rate", "phases[7].guidance.pitch_rate.rate",
                        "phases[8].guidance.hold_attitude.yaw",
                        "phases[8].guidance.hold_attitude.pitch"};
  const char* units[] = {"kg", "deg", "deg/s", "deg/s", "deg", "deg"};
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string value = written.value(keys[i]);
    SCOPED_TRACE(value);
    const Quantity q = parse_quantity(value);
    EXPECT_EQ(unit_of(value), units[i]);
    EXPECT_NEAR(q.value_si, values[i], k_round_trip_rel_tol * std::abs(values[i]));
  }
}

TEST(OptimisedMission, KeepsATonneInTonnes) {
  const auto p = load(write_table_problem(
      "tonnes", "design_variables:\n"
                "  - {name: dry, key: 'vehicle.stages[0].dry.mass',\n"
                "     lower: 0.9 t, upper: 1.1 t}\n"));
  const double dry_kg = 1012.3456789012345;
  WrittenMission written(*p, {dry_kg});
  const std::string value = written.value("vehicle.stages[0].dry.mass");
  EXPECT_EQ(unit_of(value), "t") << value;
  EXPECT_NEAR(parse_quantity(value).value_si, dry_kg, k_round_trip_rel_tol * dry_kg) << value;
}

TEST(MissionFileSet, AppliesKeyPathsAfterTheFileAndItsIncludes) {
  const fs::path dir = simspace::testing::test_scratch_dir("simspace_set_test");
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
