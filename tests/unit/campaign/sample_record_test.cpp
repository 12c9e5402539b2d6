#include "simspace/campaign/sample_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace simspace::campaign {
namespace {

TEST(SampleRecord, ARowReadsBackBitForBit) {
  SampleRecord r;
  r.index = 123456789;
  r.inputs = {0.1, 1.0 / 3.0, -2.5e-300};
  r.outputs = {std::nextafter(7800.0, 9000.0), std::numeric_limits<double>::quiet_NaN()};
  r.status = SampleStatus::failed;
  r.message = "a \"quoted\", two-line\nmessage";
  const std::string line = csv_line(r);
  ASSERT_EQ(line.back(), '\n');
  const auto back = parse_csv_line(std::string_view(line).substr(0, line.size() - 1), 3, 2);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->index, r.index);
  EXPECT_EQ(back->inputs, r.inputs);
  EXPECT_EQ(back->outputs[0], r.outputs[0]);
  EXPECT_TRUE(std::isnan(back->outputs[1]));
  EXPECT_EQ(back->status, SampleStatus::failed);
  EXPECT_EQ(back->message, "a 'quoted', two-line message");
}

TEST(SampleRecord, ATornOrForeignRowDoesNotParse) {
  SampleRecord r;
  r.inputs = {1.0};
  r.outputs = {2.0};
  const std::string line = csv_line(r);
  EXPECT_FALSE(parse_csv_line(line.substr(0, line.size() / 2), 1, 1).has_value());
  EXPECT_FALSE(parse_csv_line(std::string_view(line).substr(0, line.size() - 1), 2, 1).has_value());
  EXPECT_FALSE(parse_csv_line("x,1,2,ok,\"\"", 1, 1).has_value());
  EXPECT_FALSE(parse_csv_line("0,1,2,fine,\"\"", 1, 1).has_value());
}

}  // namespace
}  // namespace simspace::campaign
