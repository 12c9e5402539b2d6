#include "simspace/core/text.hpp"

#include <gtest/gtest.h>

namespace simspace {
namespace {

TEST(XmlEscaped, WritesTheFivePredefinedEntitiesAndNothingElse) {
  EXPECT_EQ(xml_escaped(R"(a<b & c>"d" 'e')"), "a&lt;b &amp; c&gt;&quot;d&quot; &apos;e&apos;");
  EXPECT_EQ(xml_escaped("stage1 impact, 51.9 km"), "stage1 impact, 51.9 km");
  EXPECT_EQ(xml_escaped(""), "");
}

}  // namespace
}  // namespace simspace
