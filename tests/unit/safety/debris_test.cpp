// A part's drag: the table, the constant and the tumbling default.

#include "simspace/safety/debris.hpp"

#include <gtest/gtest.h>

#include "simspace/core/error.hpp"
#include "simspace/safety/drag_models.hpp"

namespace simspace::safety {
namespace {

TEST(Debris, TheTableWinsOverTheConstantAndTheDefaultIsTumbling) {
  DebrisConfig d;
  EXPECT_DOUBLE_EQ(d.drag_coefficient_at(2.0), k_tumbling_drag_coefficient);
  d.drag_coefficient = 0.7;
  EXPECT_DOUBLE_EQ(d.drag_coefficient_at(2.0), 0.7);
  d.drag_table =
      interp::Table1D("cd", {interp::Axis{"mach", "", {0.0, 2.0}, interp::Extrapolation::clamp}},
                      {0.8, 1.2}, interp::Method::linear);
  EXPECT_DOUBLE_EQ(d.drag_coefficient_at(1.0), 1.0);
  const DebrisDrag drag(d, 2.0, 1.2);
  EXPECT_DOUBLE_EQ(drag.drag_area_m2(AirState{1.0, 100.0, 300.0, 1e3}), 2.0 * 1.2 * 1.0);
  EXPECT_THROW(DebrisDrag(d, -1.0), InputError);
}

}  // namespace
}  // namespace simspace::safety
