/// AirDataBlock: the velocity relative to the air v - w (eq. 9), the airspeed |v - w|
/// (eq. 10), Mach V / a and the dynamic pressure rho V^2 / 2, from a hand-made wind.

#include "simspace/dynamics/air_data_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;

// A square root and a few products of O(1e4) numbers: a few roundings, relative.
constexpr double k_rounding_rel = 1e-14;

/// Ground velocity (100, 50, -20) m/s NED, wind (10, -30, 0): the air-relative velocity is
/// (90, 80, -20), V^2 = 8100 + 6400 + 400 = 14900.
FlightWorkspace with_wind(double density_kg_m3, double speed_of_sound_m_s) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.v_ned, Vec3(100.0, 50.0, -20.0));
  f.set(v.wind_ned, Vec3(10.0, -30.0, 0.0));
  f.set(v.density, density_kg_m3);
  f.set(v.speed_of_sound, speed_of_sound_m_s);
  f.evaluate(AirDataBlock(v));
  return f;
}

TEST(AirDataBlock, ReadsVelocityWindAndAirAndWritesTheAirData) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(AirDataBlock(v), "air_data", {v.v_ned, v.wind_ned, v.density, v.speed_of_sound},
                    {v.v_air_ned, v.airspeed, v.mach, v.qbar});
}

TEST(AirDataBlock, AirspeedMachAndDynamicPressureByHand) {
  const FlightWorkspace f = with_wind(0.8, 300.0);
  const FlightVariables& v = f.v();
  expect_near(f.vec3(v.v_air_ned), Vec3(90.0, 80.0, -20.0), 0.0, "v_air_ned");
  const double speed = std::sqrt(14900.0);
  EXPECT_NEAR(f.scalar(v.airspeed), speed, k_rounding_rel * speed);
  EXPECT_NEAR(f.scalar(v.mach), speed / 300.0, k_rounding_rel);
  // qbar = rho V^2 / 2 = 0.4 * 14900.
  EXPECT_NEAR(f.scalar(v.qbar), 5960.0, k_rounding_rel * 5960.0);
}

TEST(AirDataBlock, InVacuumTheMachNumberIsUndefinedAndTheDynamicPressureZero) {
  const FlightWorkspace f = with_wind(0.0, std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(f.scalar(f.v().mach)));
  EXPECT_EQ(f.scalar(f.v().qbar), 0.0);
  EXPECT_NEAR(f.scalar(f.v().airspeed), std::sqrt(14900.0), k_rounding_rel * 200.0);
}

}  // namespace
}  // namespace simspace::dynamics
