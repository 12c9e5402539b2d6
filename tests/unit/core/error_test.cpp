#include "simspace/core/error.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "simspace/core/text.hpp"

namespace simspace {
namespace {

TEST(InputError, MessageNamesFileLineAndKey) {
  const InputError e(SourceLocation{"mission.yaml", 12, "phases[1].end.altitude"},
                     "expected a length, got 'abc'");
  EXPECT_STREQ(e.what(), "mission.yaml:12: phases[1].end.altitude: expected a length, got 'abc'");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.message(), "expected a length, got 'abc'");
}

TEST(InputError, KeyOnlyWhenBuiltInCode) {
  const InputError e("atmosphere", "unknown model 'foo'");
  EXPECT_STREQ(e.what(), "atmosphere: unknown model 'foo'");
}

TEST(InputError, AnOverlongKeyOrMessageIsCut) {
  const InputError e(SourceLocation{"f.yaml", 1, std::string(10'000, 'k')},
                     std::string(1'000'000, 'm'));
  EXPECT_LT(std::string(e.what()).size(), 5'000u);
  EXPECT_EQ(e.where().key.substr(e.where().key.size() - 3), "...");
  EXPECT_EQ(e.message().substr(e.message().size() - 3), "...");
}

TEST(Text, FindsTheFirstByteThatIsNotUtf8) {
  EXPECT_EQ(invalid_utf8_offset("plain ascii"), std::string_view::npos);
  EXPECT_EQ(invalid_utf8_offset("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\x80"),
            std::string_view::npos);
  EXPECT_EQ(invalid_utf8_offset("ab\xff"), 2u);
  EXPECT_EQ(invalid_utf8_offset("\xc3"), 0u);              // cut sequence
  EXPECT_EQ(invalid_utf8_offset("x\xc0\xaf"), 1u);         // overlong '/'
  EXPECT_EQ(invalid_utf8_offset("\xed\xa0\x80"), 0u);      // a UTF-16 surrogate
  EXPECT_EQ(invalid_utf8_offset("\xf4\x90\x80\x80"), 0u);  // above U+10FFFF
}

TEST(Text, QuotedValuesAreCutAndEscaped) {
  EXPECT_EQ(quoted_value("3 kg"), "'3 kg'");
  EXPECT_EQ(quoted_value(std::string_view("a\0b\tc\xff", 6)), "'a\\x00b\\tc\\xFF'");
  const std::string long_value(1000, 'x');
  EXPECT_EQ(quoted_value(long_value), "'" + std::string(k_max_echoed_chars, 'x') + "... (" +
                                          std::to_string(1000 - k_max_echoed_chars) +
                                          " more bytes)'");
  EXPECT_EQ(printable("\xc3\xa9t\xc3\xa9", 2), "\xc3\xa9t... (2 more bytes)");  // characters
}

}  // namespace
}  // namespace simspace
