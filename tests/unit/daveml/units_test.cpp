// daveml units: the factors of the AIAA abbreviations to SI, and the spellings simspace writes.

#include "simspace/daveml/units.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "simspace/core/units.hpp"

namespace simspace::daveml {
namespace {

TEST(DaveMlUnits, KnownUnitsConvertToSi) {
  EXPECT_EQ(find_unit("ft")->factor, 0.3048);
  EXPECT_EQ(find_unit("ft")->si, "m");
  EXPECT_DOUBLE_EQ(find_unit("ft2")->factor, 0.3048 * 0.3048);
  EXPECT_EQ(find_unit("slugft2")->factor, units::k_slug_ft2_kg_m2);
  EXPECT_EQ(find_unit("slugft2")->si, "kg m^2");
  EXPECT_DOUBLE_EQ(find_unit("deg")->factor, std::numbers::pi / 180.0);
  EXPECT_EQ(find_unit("deg")->si, "rad");
  EXPECT_DOUBLE_EQ(find_unit("_deg")->factor, 180.0 / std::numbers::pi);  // per degree
  EXPECT_EQ(find_unit("nd")->si, "");
  EXPECT_EQ(find_unit("sec")->si, "s");
  EXPECT_EQ(find_unit("kg_s")->si, "kg/s");
}

TEST(DaveMlUnits, UnknownUnitsAreNotGuessed) {
  EXPECT_FALSE(find_unit("furlong").has_value());
  EXPECT_FALSE(find_unit("FT").has_value());  // the abbreviations are case-sensitive
  EXPECT_FALSE(find_unit("degF").has_value());
}

TEST(DaveMlUnits, WrittenSpellingsReadBackAsFactorOne) {
  for (const char* si : {"", "rad", "m", "m^2", "m/s", "kg", "kg m^2", "N", "s", "kg/s", "rad/s"}) {
    const auto spelling = dml_spelling(si);
    ASSERT_TRUE(spelling.has_value()) << si;
    EXPECT_EQ(find_unit(*spelling)->si, si);
    EXPECT_EQ(find_unit(*spelling)->factor, 1.0);
  }
}

}  // namespace
}  // namespace simspace::daveml
