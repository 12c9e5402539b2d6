// daveml::Writer: a model written and read back computes what was written (constants, MathML,
// tables with their extrapolation and interpolation), numbers exactly.

#include "simspace/daveml/writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "simspace/daveml/document_reader.hpp"
#include "simspace/daveml/model.hpp"

namespace simspace::daveml {
namespace {

double value_of(const Model& m, const char* id, std::vector<std::pair<const char*, double>> in) {
  std::vector<std::pair<std::uint32_t, double>> slots;
  for (const auto& [name, v] : in) slots.emplace_back(m.find(name)->slot, v);
  return m.evaluate(slots)[m.find(id)->slot];
}

TEST(DaveMlWriter, WrittenModelReadsBackExactly) {
  Writer w("written & read", "a <test> model");
  constexpr double k_awkward = 0.1 + 0.2;  // not the decimal 0.3: needs all 17 digits
  w.constant("K", "nd", k_awkward);
  w.input("x", "rad");
  w.input("y", "m");
  w.calculation("sum", "nd", apply("plus", {ci("K"), apply("times", {cn(2.0), ci("x")})}));
  w.table("held", "nd", {WrittenAxis{"x", "rad", {0.0, 1.0, 2.0}, false, false}}, {1.0, 3.0, 2.0});
  w.table("steps", "nd",
          {WrittenAxis{"x", "rad", {0.0, 1.0}, true, false},
           WrittenAxis{"y", "m", {0.0, 10.0}, false, true}},
          {0.0, 1.0, 2.0, 3.0});
  const Model m = Model::compile(parse_document(w.xml(), "written.dml"));
  EXPECT_EQ(m.header().name, "written & read");
  EXPECT_EQ(value_of(m, "K", {{"x", 0.0}, {"y", 0.0}}), k_awkward);
  EXPECT_EQ(value_of(m, "sum", {{"x", 0.25}, {"y", 0.0}}), k_awkward + 0.5);
  EXPECT_DOUBLE_EQ(value_of(m, "held", {{"x", 0.5}, {"y", 0.0}}), 2.0);
  EXPECT_DOUBLE_EQ(value_of(m, "held", {{"x", 5.0}, {"y", 0.0}}), 2.0);  // neither: held
  // x extrapolates linearly (slope 2 per unit x at the y = 0 row), y steps (floor).
  EXPECT_DOUBLE_EQ(value_of(m, "steps", {{"x", 2.0}, {"y", 5.0}}), 4.0);
  EXPECT_DOUBLE_EQ(value_of(m, "steps", {{"x", 0.5}, {"y", 10.0}}), 2.0);
}

}  // namespace
}  // namespace simspace::daveml
