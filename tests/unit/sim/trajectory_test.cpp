#include "simspace/sim/trajectory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace_testing.hpp"

namespace simspace::sim {
namespace {

TEST(Trajectory, ColumnNamesAreUniqueAndFound) {
  std::set<std::string> names;
  for (const auto& c : trajectory_columns()) {
    EXPECT_TRUE(names.insert(std::string(c.name)).second) << c.name;
    EXPECT_EQ(trajectory_columns()[column_index(c.name)].name, c.name);
    EXPECT_FALSE(c.unit.empty()) << c.name;
  }
  EXPECT_THROW(column_index("altitud"), InputError);
}

TEST(Trajectory, ValuesAreStoredInSiAndOnlyAnglesAreWrittenInOtherUnits) {
  // Stored units are SI (angles in rad); written units differ only for angles (deg), and the
  // written value is the stored one divided by the written unit's SI value.
  for (const auto& c : trajectory_columns()) {
    EXPECT_EQ(c.unit.find("deg"), std::string_view::npos) << c.name << " stored in " << c.unit;
    if (c.unit == c.written_unit) {
      EXPECT_EQ(c.written_unit_si, 1.0) << c.name;
      continue;
    }
    const bool angle = c.unit.find("rad") != std::string_view::npos;
    const bool load_factor = c.unit == "1" && c.written_unit == "g0";  // a ratio, as g0 multiples
    EXPECT_TRUE(angle || load_factor) << c.name << ": " << c.unit << " -> " << c.written_unit;
    EXPECT_EQ(c.written_unit_si, angle ? constants::k_deg : 1.0) << c.name;
  }
  const ColumnInfo& gamma = trajectory_columns()[column_index("gamma_inertial")];
  EXPECT_EQ(gamma.unit, "rad");
  EXPECT_EQ(gamma.written_unit, "deg");
  EXPECT_DOUBLE_EQ(gamma.written(constants::k_pi / 4.0), 45.0);
  EXPECT_EQ(trajectory_columns()[column_index("q")].written_unit, "deg/s");
  EXPECT_EQ(trajectory_columns()[column_index("q_alpha")].unit, "Pa rad");
  EXPECT_EQ(trajectory_columns()[column_index("altitude")].written(1234.5), 1234.5);
}

TEST(Trajectory, EveryColumnIsDocumented) {
  std::ifstream in(simspace::testing::source_dir() / "docs" / "outputs.md");
  ASSERT_TRUE(in) << "docs/outputs.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  for (const auto& c : trajectory_columns()) {
    const std::string row = "| `" + std::string(c.name) + "` | " + std::string(c.unit) + " | " +
                            std::string(c.written_unit) + " |";
    EXPECT_NE(doc.find(row), std::string::npos) << "docs/outputs.md lacks the row " << row;
  }
}

}  // namespace
}  // namespace simspace::sim
