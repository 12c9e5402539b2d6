#include "simspace/io/config_node.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"

namespace simspace::io {
namespace {

constexpr double k_pi = 3.14159265358979323846;
/// A value converted with one unit factor is off from the hand value by at most a few roundings.
constexpr double k_rel_factor = 4.0 * std::numeric_limits<double>::epsilon();

// Line numbers below are those of this text (line 1 is "launch:").
constexpr const char* k_mission =
    "launch:\n"                          // 1
    "  azimuth: 140 deg\n"               // 2
    "  latitude: 13.72 deg\n"            // 3
    "  site: sriharikota\n"              // 4
    "simulation:\n"                      // 5
    "  dof: 6\n"                         // 6
    "  verbose: true\n"                  // 7
    "  integrator: rk4\n"                // 8
    "  weights: [1, 2.5, -3]\n"          // 9
    "  altitudes: [1 km, 3000 ft, 5]\n"  // 10
    "phases:\n"                          // 11
    "  - name: rise\n"                   // 12
    "    end: {time: 10 s}\n"            // 13
    "  - name: pitch\n"                  // 14
    "    end:\n"                         // 15
    "      altitude: 30000 ft\n"         // 16
    "metadata:\n"                        // 17
    "  author: someone\n"                // 18
    "  notes: [a, b]\n"                  // 19
    "empty:\n";                          // 20

ConfigNode mission() {
  return parse_config(k_mission, "inline.yaml");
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

TEST(ConfigNode, TypedAccessGivesSiValues) {
  const ConfigNode root = mission();
  const ConfigNode& launch = root.at("launch");
  EXPECT_NEAR(launch.quantity("azimuth", Dim::angle), 140.0 * k_pi / 180.0, k_rel_factor * 2.5);
  EXPECT_EQ(launch.at("site").as_string(), "sriharikota");
  EXPECT_EQ(root.at("simulation").at("dof").as_int(), 6);
  EXPECT_TRUE(root.at("simulation").at("verbose").as_bool());
  EXPECT_EQ(root.at("simulation").at("dof").as_double(), 6.0);
  EXPECT_EQ(root.at("simulation").one_of("integrator", {"rk4", "dopri5"}), "rk4");
  EXPECT_EQ(root.at("simulation").at("weights").as_vector_double(),
            (std::vector<double>{1.0, 2.5, -3.0}));
  const std::vector<double> alt =
      root.at("simulation").at("altitudes").quantity_vector(Dim::length);
  ASSERT_EQ(alt.size(), 3u);
  EXPECT_EQ(alt[0], 1000.0);
  EXPECT_NEAR(alt[1], 914.4, k_rel_factor * 914.4);
  EXPECT_EQ(alt[2], 5.0);
}

TEST(ConfigNode, EveryNodeKnowsFileLineAndKeyPath) {
  const ConfigNode root = mission();
  const ConfigNode& altitude = root.at("phases").element(1).at("end").at("altitude");
  EXPECT_EQ(altitude.where().file, "inline.yaml");
  EXPECT_EQ(altitude.where().line, 16);
  EXPECT_EQ(altitude.where().key, "phases[1].end.altitude");
  EXPECT_EQ(root.at("phases").element(0).at("end").at("time").where().line, 13);
  EXPECT_EQ(root.at("simulation").at("weights").element(2).where().key, "simulation.weights[2]");
}

TEST(ConfigNode, MissingKeyNamesParentLocationAndKey) {
  const ConfigNode root = mission();
  const InputError e = error_from([&] { root.at("launch").at("elevation"); });
  EXPECT_EQ(e.where().file, "inline.yaml");
  EXPECT_EQ(e.where().line, 1);  // the parent map "launch"
  EXPECT_EQ(e.where().key, "launch.elevation");
  EXPECT_EQ(e.message(), "missing key 'elevation' (keys present: azimuth, latitude, site)");
  EXPECT_STREQ(e.what(),
               "inline.yaml:1: launch.elevation: missing key 'elevation' (keys present: azimuth, "
               "latitude, site)");

  const InputError q = error_from([&] { root.at("launch").quantity("elevation", Dim::angle); });
  EXPECT_EQ(q.message(), "missing key 'elevation' (expected an angle (rad))");
}

TEST(ConfigNode, WrongTypesAreErrorsAtTheValue) {
  const ConfigNode root = mission();
  const ConfigNode& launch = root.at("launch");
  const InputError dim = error_from([&] { launch.quantity("azimuth", Dim::speed); });
  EXPECT_EQ(dim.where().line, 2);
  EXPECT_EQ(dim.where().key, "launch.azimuth");
  EXPECT_EQ(dim.message(), "expected a speed (m/s), got '140 deg' (an angle (rad))");
  EXPECT_EQ(error_from([&] { launch.at("site").as_double(); }).message(),
            "expected a finite number, got 'sriharikota'");
  EXPECT_EQ(error_from([&] { root.at("simulation").at("weights").element(1).as_int(); }).message(),
            "expected an integer, got '2.5'");
  EXPECT_EQ(error_from([&] { launch.at("site").as_bool(); }).message(),
            "expected true or false, got 'sriharikota'");
  EXPECT_EQ(error_from([&] { launch.as_string(); }).message(), "expected a string, got a map");
  EXPECT_EQ(error_from([&] { launch.at("site").at("x"); }).message(),
            "expected a map (looking up key 'x'), got 'sriharikota'");
  EXPECT_EQ(error_from([&] { root.at("phases").element(2); }).message(),
            "index 2 out of range (the sequence has 2 elements)");
  EXPECT_EQ(error_from([&] { launch.items(); }).message(), "expected a sequence, got a map");
}

TEST(ConfigNode, OneOfListsTheValidChoices) {
  const ConfigNode root = mission();
  const InputError e = error_from([&] {
    root.at("simulation").one_of("integrator", {"rkf45", "cowell"});
  });
  EXPECT_EQ(e.where().line, 8);
  EXPECT_EQ(e.message(), "unknown value 'rk4'; expected one of: rkf45, cowell");
}

TEST(ConfigNode, DefaultsApplyOnlyWhenAbsent) {
  const ConfigNode root = mission();
  const ConfigNode& sim = root.at("simulation");
  EXPECT_EQ(sim.get_or("dof", 3), 6);
  EXPECT_EQ(sim.get_or("stages", 3), 3);
  EXPECT_EQ(sim.get_or("tolerance", 1e-9), 1e-9);
  EXPECT_EQ(sim.get_or("integrator", "cowell"), "rk4");
  EXPECT_EQ(sim.get_or("interpolator", "akima"), "akima");
  EXPECT_EQ(sim.get_or("verbose", false), true);
  EXPECT_EQ(sim.quantity_or("step", Dim::time, 0.25), 0.25);
  EXPECT_NEAR(root.at("launch").quantity_or("azimuth", Dim::angle, 0.0), 140.0 * k_pi / 180.0,
              k_rel_factor * 2.5);
  EXPECT_THROW(root.at("launch").get_or("site", 1.0), InputError);  // present but not a number
}

TEST(ConfigNode, IterationFollowsFileOrder) {
  const ConfigNode root = mission();
  std::vector<std::string> keys;
  for (const ConfigNode& entry : root.at("launch").entries()) {
    keys.push_back(entry.name());
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"azimuth", "latitude", "site"}));
  std::vector<std::string> names;
  for (const ConfigNode& phase : root.at("phases").items()) {
    names.push_back(phase.at("name").as_string());
  }
  EXPECT_EQ(names, (std::vector<std::string>{"rise", "pitch"}));
}

TEST(ConfigNode, NullReadsAsEmpty) {
  const ConfigNode root = mission();
  const ConfigNode& empty = root.at("empty");
  EXPECT_TRUE(empty.is_null());
  EXPECT_EQ(empty.find("x"), nullptr);
  EXPECT_TRUE(empty.items().empty());
  EXPECT_EQ(error_from([&] { empty.as_double(); }).message(),
            "expected a number, got nothing (null)");
}

TEST(ConfigNode, UnusedListsUnreadKeysWithTheirLines) {
  const ConfigNode root = mission();
  root.at("launch").quantity("azimuth", Dim::angle);
  root.at("simulation").at("dof").as_int();
  root.ignore("metadata");
  root.at("empty");
  for (const ConfigNode& phase : root.at("phases").items()) {
    phase.at("name").as_string();
  }
  std::vector<std::string> keys;
  std::vector<int> lines;
  for (const SourceLocation& where : root.unused()) {
    keys.push_back(where.key);
    lines.push_back(where.line);
    EXPECT_EQ(where.file, "inline.yaml");
  }
  EXPECT_EQ(keys,
            (std::vector<std::string>{"launch.latitude", "launch.site", "simulation.verbose",
                                      "simulation.integrator", "simulation.weights",
                                      "simulation.altitudes", "phases[0].end", "phases[1].end"}));
  EXPECT_EQ(lines, (std::vector<int>{3, 4, 7, 8, 9, 10, 13, 15}));
}

TEST(ConfigNode, BlocksNobodyOpenedAreReportedOnce) {
  const ConfigNode root = parse_config("lanch:\n  azimuth: 3\n  latitude: 4\nok: 1\n", "t.yaml");
  root.at("ok").as_int();
  const std::vector<SourceLocation> unread = root.unused();
  ASSERT_EQ(unread.size(), 1u);
  EXPECT_EQ(unread[0].key, "lanch");
  EXPECT_EQ(unread[0].line, 1);
}

TEST(ConfigNode, RequireAllUsedNamesTheFirstTypo) {
  const ConfigNode root =
      parse_config("launch:\n  azimuth: 3 deg\n  azimth: 4\n  elev: 1\n", "t.yaml");
  root.at("launch").quantity("azimuth", Dim::angle);
  const InputError e = error_from([&] { root.require_all_used(); });
  EXPECT_EQ(e.where().file, "t.yaml");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().key, "launch.azimth");
  EXPECT_EQ(e.message(),
            "unknown key 'launch.azimth': no phase or model uses it (also unused: launch.elev)");
  root.at("launch").ignore("azimth");
  root.at("launch").at("elev").as_int();
  EXPECT_NO_THROW(root.require_all_used());
}

TEST(ConfigNode, ProbesDoNotCountAsReads) {
  const ConfigNode root = parse_config("a: 1\nb: 2\n", "t.yaml");
  EXPECT_TRUE(root.has("a"));
  EXPECT_FALSE(root.has("c"));
  root.at("b").as_int();
  ASSERT_EQ(root.unused().size(), 1u);
  EXPECT_EQ(root.unused()[0].key, "a");
  ASSERT_NE(root.find("a"), nullptr);
  EXPECT_TRUE(root.unused().empty());
}

TEST(ConfigNode, PathsResolveAgainstTheDefiningFile) {
  const ConfigNode root = parse_config("wind: tables/wind.csv\nabs: /tmp/x.csv\n", "dir/m.yaml");
  EXPECT_EQ(root.at("wind").as_path(), std::filesystem::path("dir/tables/wind.csv"));
  EXPECT_EQ(root.at("abs").as_path(), std::filesystem::path("/tmp/x.csv"));
}

TEST(ConfigNode, MergeReplacesScalarsAndMergesMaps) {
  ConfigNode base = parse_config("a: {x: 1, y: [1, 2]}\nb: 2\n", "base.yaml");
  base.merge(parse_config("a: {y: [3], z: 4}\nb: {c: 5}\n", "over.yaml"));
  EXPECT_EQ(base.at("a").at("x").where().file, "base.yaml");
  EXPECT_EQ(base.at("a").at("y").as_vector_double(), (std::vector<double>{3.0}));
  EXPECT_EQ(base.at("a").at("y").where().file, "over.yaml");
  EXPECT_EQ(base.at("a").at("z").as_int(), 4);
  EXPECT_EQ(base.at("b").at("c").as_int(), 5);
  EXPECT_EQ(base.at("b").name(), "b");
}

}  // namespace
}  // namespace simspace::io
