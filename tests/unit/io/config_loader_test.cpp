#include "simspace/io/config_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

namespace fs = std::filesystem;

constexpr double k_pi = 3.14159265358979323846;
/// A value converted with one unit factor is off from the hand value by at most a few roundings.
constexpr double k_rel_factor = 4.0 * std::numeric_limits<double>::epsilon();

fs::path data(const std::string& name) {
  return simspace::testing::source_dir() / "tests/unit/io/data" / name;
}

/// The InputError `f` throws (fails the test if it throws none).
template <typename F>
InputError error_from(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", "none");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- Includes -------------------------------------------------------------------------------

TEST(LoadConfig, IncludesMergeInOrderThenTheIncludingFile) {
  const ConfigNode root = load_config(data("mission.yaml"));
  const ConfigNode& launch = root.at("launch");
  // mission.yaml overrides base.yaml's azimuth; the other launch keys survive from base.yaml.
  EXPECT_NEAR(launch.quantity("azimuth", Dim::angle), 140.0 * k_pi / 180.0, k_rel_factor * 2.5);
  EXPECT_EQ(launch.at("azimuth").where().file, data("mission.yaml").string());
  EXPECT_EQ(launch.at("azimuth").where().line, 3);
  EXPECT_EQ(launch.at("latitude").where().file, data("base.yaml").string());
  EXPECT_EQ(launch.at("latitude").where().line, 3);
  EXPECT_EQ(launch.at("site").as_string(), "sriharikota");

  // dof: base.yaml 6, then sub/extra.yaml 1, then overlay.yaml (which includes extra) 3.
  const ConfigNode& sim = root.at("simulation");
  EXPECT_EQ(sim.at("dof").as_int(), 3);
  EXPECT_EQ(sim.at("dof").where().file, data("overlay.yaml").string());
  EXPECT_EQ(sim.at("integrator").as_string(), "rk4");
  EXPECT_EQ(sim.at("integrator").where().file, data("sub/extra.yaml").string());
  EXPECT_EQ(sim.at("integrator").where().line, 4);
  EXPECT_EQ(sim.quantity("step", Dim::time), 0.1);

  // A sequence is replaced whole by the later definition, not merged element by element.
  const ConfigNode& phases = root.at("phases");
  ASSERT_EQ(phases.size(), 1u);
  EXPECT_EQ(phases.element(0).at("name").as_string(), "only_phase");
  EXPECT_EQ(phases.element(0).at("end").at("altitude").where().line, 6);
  EXPECT_FALSE(root.has("include"));
}

TEST(LoadConfig, ReachingAFileTwiceIsNotACycle) {
  const ConfigNode root = load_config(data("diamond_top.yaml"));
  EXPECT_EQ(root.at("leaf").as_int(), 3);
  EXPECT_EQ(root.at("mid").as_int(), 2);
  EXPECT_EQ(root.at("top").as_int(), 1);
}

TEST(LoadConfig, IncludeCycleIsAnError) {
  const InputError e = error_from([] { load_config(data("cycle_a.yaml")); });
  EXPECT_EQ(e.where().file, data("cycle_b.yaml").string());
  EXPECT_EQ(e.where().line, 1);
  EXPECT_TRUE(contains(e.message(), "include cycle: "));
  EXPECT_TRUE(contains(e.message(), "cycle_a.yaml -> ")) << e.message();
  EXPECT_TRUE(contains(e.message(), "cycle_b.yaml -> ")) << e.message();
}

TEST(LoadConfig, MissingIncludeNamesTheIncludingLine) {
  const InputError e = error_from([] { load_config(data("missing_include.yaml")); });
  EXPECT_EQ(e.where().file, data("missing_include.yaml").string());
  EXPECT_EQ(e.where().line, 2);
  EXPECT_TRUE(contains(e.message(), "cannot open file")) << e.message();
  EXPECT_TRUE(contains(e.message(), "not_there.yaml")) << e.message();
}

TEST(LoadConfig, DuplicateKeysNameBothLines) {
  const InputError e = error_from([] { load_config(data("duplicate.yaml")); });
  EXPECT_EQ(e.where().file, data("duplicate.yaml").string());
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().key, "launch.azimuth");
  EXPECT_EQ(e.message(), "duplicate key 'azimuth' (first defined on line 2, again on line 4)");
}

TEST(LoadConfig, SyntaxErrorsHaveFileAndLine) {
  const InputError e = error_from([] { load_config(data("syntax_error.yaml")); });
  EXPECT_EQ(e.where().file, data("syntax_error.yaml").string());
  EXPECT_GE(e.where().line, 2);  // yaml-cpp reports where it noticed, at or after the '['
  EXPECT_LE(e.where().line, 3);
  EXPECT_TRUE(contains(e.message(), "YAML syntax error")) << e.message();
}

TEST(LoadConfig, UnreadableFileAndBadTopLevel) {
  EXPECT_TRUE(
      contains(error_from([] { load_config(data("absent.yaml")); }).message(), "cannot open file"));
  EXPECT_EQ(error_from([] { parse_config("- a\n- b\n", "list.yaml"); }).message(),
            "expected a map of keys at the top level");
  EXPECT_EQ(parse_config("", "empty.yaml").size(), 0u);
}

TEST(LoadConfig, UnusedKeysPointIntoTheRightFile) {
  const ConfigNode root = load_config(data("mission.yaml"));
  root.at("launch").quantity("azimuth", Dim::angle);
  root.at("launch").quantity("latitude", Dim::angle);
  root.ignore("metadata");
  root.ignore("phases");
  root.ignore("simulation");
  const std::vector<SourceLocation> unread = root.unused();
  ASSERT_EQ(unread.size(), 1u);
  EXPECT_EQ(unread[0].key, "launch.site");
  EXPECT_EQ(unread[0].file, data("base.yaml").string());
  EXPECT_EQ(unread[0].line, 5);
}

// ---- Overrides ------------------------------------------------------------------------------

TEST(Overrides, SetReplacesAMapValueAndRecordsTheCommandLine) {
  const std::vector<std::string> sets{"launch.azimuth=150 deg", "simulation.dof=6"};
  const ConfigNode root = load_config(data("mission.yaml"), sets);
  const ConfigNode& azimuth = root.at("launch").at("azimuth");
  EXPECT_NEAR(azimuth.quantity(Dim::angle), 150.0 * k_pi / 180.0, k_rel_factor * 2.7);
  EXPECT_EQ(azimuth.where().file, "<command line>");
  EXPECT_EQ(azimuth.where().line, 0);
  EXPECT_EQ(azimuth.where().key, "launch.azimuth");
  EXPECT_EQ(root.at("simulation").at("dof").as_int(), 6);
  EXPECT_EQ(root.at("launch").at("latitude").where().file, data("base.yaml").string());
}

TEST(Overrides, LaterOverridesWin) {
  const std::vector<std::string> sets{"a=1", "a=2"};
  EXPECT_EQ(parse_config("a: 0\n", "t.yaml", sets).at("a").as_int(), 2);
}

TEST(Overrides, IndexIntoSequences) {
  ConfigNode root = load_config(data("base.yaml"));
  apply_override(root, "phases[1].end.time=12 s");
  apply_override(root, "phases[0].name = renamed");
  const ConfigNode& time = root.at("phases").element(1).at("end").at("time");
  EXPECT_EQ(time.quantity(Dim::time), 12.0);
  EXPECT_EQ(time.where().key, "phases[1].end.time");
  EXPECT_EQ(root.at("phases").element(0).at("name").as_string(), "renamed");
  EXPECT_EQ(root.at("phases").element(0).at("end").at("time").where().file,
            data("base.yaml").string());
}

TEST(Overrides, ValuesAreYaml) {
  ConfigNode root = parse_config("launch: {azimuth: 1, latitude: 2}\nlist: [1]\n", "t.yaml");
  apply_override(root, "list=[4, 5, 6]");
  apply_override(root, "launch={azimuth: 3 deg, site: kourou}");
  EXPECT_EQ(root.at("list").as_vector_double(), (std::vector<double>{4.0, 5.0, 6.0}));
  EXPECT_EQ(root.at("list").element(2).where().key, "list[2]");
  EXPECT_NEAR(root.at("launch").quantity("azimuth", Dim::angle), 3.0 * k_pi / 180.0,
              k_rel_factor * 0.06);
  EXPECT_EQ(root.at("launch").at("latitude").as_int(), 2);  // maps merge, as includes do
  EXPECT_EQ(root.at("launch").at("site").where().key, "launch.site");
  EXPECT_EQ(root.at("launch").at("site").where().file, "<command line>");
}

TEST(Overrides, NewKeysAreCreatedAndMustBeUsed) {
  ConfigNode root = parse_config("a: 1\n", "t.yaml");
  apply_override(root, "guidance.law.name=linear_tangent");
  root.at("a").as_int();
  const std::vector<SourceLocation> unread = root.unused();
  ASSERT_EQ(unread.size(), 1u);
  EXPECT_EQ(unread[0].file, "<command line>");
  EXPECT_EQ(unread[0].key, "guidance");
  EXPECT_EQ(root.at("guidance").at("law").at("name").as_string(), "linear_tangent");
}

TEST(Overrides, BadPathsAndIndicesAreErrors) {
  const std::string text = "a: {b: 1}\nseq: [1, 2]\n";
  const struct {
    std::string assignment;
    std::string message_part;
  } cases[] = {
      {"seq[2]=1", "index 2 out of range (the sequence has 2 elements)"},
      {"a[0]=1", "not a sequence"},
      {"a.b.c=1", "inside a value that is not a map"},
      {"seq.x=1", "inside a value that is not a map"},
      {"a..b=1", "malformed key path 'a..b'"},
      {"=1", "malformed key path ''"},
      {"[0]=1", "the top level is a map"},
      {"seq[x]=1", "no element named 'x'"},  // a name: the elements are not named maps
      {"seq[1=1", "integer index"},
      {"seq[-1]=1", "integer index"},
      {"seq]=1", "unexpected ']'"},
      {"a.=1", "empty key"},
      {"noequals", "expected key.path=value"},
      {"a=[1, 2", "YAML syntax error"},
  };
  for (const auto& c : cases) {
    ConfigNode root = parse_config(text, "t.yaml");
    const InputError e = error_from([&] { apply_override(root, c.assignment); });
    EXPECT_EQ(e.where().file, "<command line>") << c.assignment;
    EXPECT_TRUE(contains(e.message(), c.message_part))
        << "'" << c.assignment << "' gave: " << e.message();
  }
}

// ---- CSV ------------------------------------------------------------------------------------

TEST(Csv, HeaderUnitsConvertToSiAndCommentsAreSkipped) {
  const CsvTable table = load_csv(data("wind.csv"));
  EXPECT_EQ(table.file(), data("wind.csv").string());
  ASSERT_EQ(table.rows(), 2u);
  EXPECT_EQ(table.line(0), 3);
  EXPECT_EQ(table.line(1), 6);
  const std::span<const double> alt = table.values("altitude", Dim::length);
  EXPECT_EQ(alt[0], 0.0);
  EXPECT_NEAR(alt[1], 304.8, k_rel_factor * 304.8);
  const std::span<const double> speed = table.values("speed", Dim::speed);
  EXPECT_NEAR(speed[1], 20.5 * 0.3048, k_rel_factor * 6.25);
  EXPECT_NEAR(table.values("direction", Dim::angle)[1], k_pi, k_rel_factor * k_pi);
  EXPECT_EQ(table.column("gust factor").unit, "");
  EXPECT_EQ(table.values("gust factor", Dim::dimensionless)[1], 1.5);
  EXPECT_EQ(table.column("speed").unit, "ft/s");
  EXPECT_EQ(table.columns().size(), 4u);
}

TEST(Csv, WrongDimensionOrMissingColumnNamesTheHeader) {
  const CsvTable table = load_csv(data("wind.csv"));
  const InputError dim = error_from([&] { table.values("speed", Dim::length); });
  EXPECT_EQ(dim.where().line, 2);
  EXPECT_EQ(dim.where().key, "speed");
  EXPECT_EQ(dim.message(), "expected a length (m), got unit 'ft/s' (a speed (m/s))");
  const InputError missing = error_from([&] { table.column("mach"); });
  EXPECT_EQ(missing.message(),
            "missing column 'mach' (columns: altitude, speed, direction, gust factor)");
}

TEST(Csv, ErrorsCarryFileAndLine) {
  const struct {
    std::string text;
    int line;
    std::string message_part;
  } cases[] = {
      {"a [m], b\n1, 2\n3, x\n", 3, "expected a number, got 'x'"},
      {"a [m], b\n1, 2\n3\n", 3, "row has 1 values, the header has 2 columns"},
      {"a [m], b\n1, 2, 3\n", 2, "row has 3 values"},
      {"a [m], b\n1, \n", 2, "expected a number, got ''"},
      {"# only a comment\n", 0, "no header row"},
      {"a [furlong]\n1\n", 1, "unknown unit 'furlong'"},
      {"a [m\n1\n", 1, "expected 'name [unit]'"},
      {"a, a\n1, 2\n", 1, "duplicate column 'a'"},
      {"[m]\n1\n", 1, "empty column name"},
  };
  for (const auto& c : cases) {
    const InputError e = error_from([&] { parse_csv(c.text, "t.csv"); });
    EXPECT_EQ(e.where().file, "t.csv") << c.text;
    EXPECT_EQ(e.where().line, c.line) << c.text;
    EXPECT_TRUE(contains(e.message(), c.message_part)) << c.text << " gave: " << e.message();
  }
}

TEST(Csv, BadNumberNamesItsColumn) {
  const InputError e =
      error_from([] { parse_csv("alt [ft], speed [ft/s]\n1, 2\n3, 4q\n", "w.csv"); });
  EXPECT_STREQ(e.what(), "w.csv:3: speed: expected a number, got '4q'");
}

TEST(Csv, WindowsLineEndingsAndHeaderOnly) {
  const CsvTable table = parse_csv("t [s], m [kg]\r\n0, 100\r\n1, 90\r\n", "t.csv");
  EXPECT_EQ(table.values("m", Dim::mass)[1], 90.0);
  EXPECT_EQ(parse_csv("t [s]\n", "t.csv").rows(), 0u);
}

}  // namespace
}  // namespace simspace::io
