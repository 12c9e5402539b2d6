/// WindBlock: zero without a model, the model's NED wind at the altitude otherwise.

#include "simspace/dynamics/wind_block.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "block_fixture.hpp"
#include "simspace/env/wind.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;

// Sums and products of O(10) m/s: a few roundings.
constexpr double k_wind_tol_m_s = 1e-12;

TEST(WindBlock, ReadsTheAltitudeAndWritesTheNedWind) {
  FlightWorkspace f;
  f.expect_declares(WindBlock(f.v(), nullptr), "wind", {f.v().altitude}, {f.v().wind_ned});
}

TEST(WindBlock, ZeroWithoutAModel) {
  FlightWorkspace f;
  f.set(f.v().altitude, 3000.0);
  f.evaluate(WindBlock(f.v(), nullptr));
  expect_near(f.vec3(f.v().wind_ned), Vec3(0.0, 0.0, 0.0), 0.0);
}

TEST(WindBlock, AShearAtTheVehiclesAltitude) {
  // 0 m/s at 1 km to 20 m/s from the east (blowing west: NED (0, -20, 0)) at 3 km: at 2.5 km
  // three quarters of the way, (0, -15, 0).
  FlightWorkspace f;
  f.set(f.v().altitude, 2500.0);
  const auto shear = std::make_shared<env::LinearShearWind>(1000.0, 0.0, 0.0, 3000.0, 20.0,
                                                            0.5 * std::numbers::pi);
  f.evaluate(WindBlock(f.v(), shear));
  expect_near(f.vec3(f.v().wind_ned), Vec3(0.0, -15.0, 0.0), k_wind_tol_m_s);
}

}  // namespace
}  // namespace simspace::dynamics
