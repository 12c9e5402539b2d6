/// The yaw moment of the incidence rate (C6 of eq. 16, with alpha_y' of eq. 15) in flight.
///
/// A body moving at constant velocity through air of constant density (no force: C_A = C_N =
/// 0, no gravity, no earth rotation) yawing at r: the air-relative velocity turns in body axes
/// at -r, so alpha_y' = -r exactly, and the C6 moment qSD (D/2V) C6 alpha_y' = -K r with
/// K = qSD^2 C6 / (2V) damps the rate: I_zz r' = -K r, r(t) = r0 exp(-K t / I_zz).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "free_space_mission.hpp"
#include "simspace/env/table_atmosphere.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/vehicle/aerodynamics.hpp"

namespace simspace::sim {
namespace {

TEST(IncidenceRate, C6MomentDampsAYawRateAsTheClosedForm) {
  constexpr double k_izz = 1000.0, k_speed = 300.0, k_rho = 1.2, k_c6 = 20.0, k_r0 = 0.2;
  auto m = testing::free_space_mission(
      testing::make_vehicle(100.0, 0.0, 0.0, 0.0, Vec3(k_izz, k_izz, k_izz)), Dof::six);
  m->environment.atmosphere = std::make_shared<env::TableAtmosphere>(
      std::vector<double>{0.0, 50e3}, std::vector<double>{288.0, 288.0},
      std::vector<double>{1e5, 1e5}, std::vector<double>{k_rho, k_rho});
  m->initial.position = {0.0, 0.0, 10e3};
  m->initial.velocity_ned_m_s = Vec3(k_speed, 0.0, 0.0);
  m->initial.omega_body_rad_s = Vec3(0.0, 0.0, k_r0);
  m->initial.omega_relative_to_earth = false;
  m->simulation.output_interval_s = 0.1;
  vehicle::RocketAeroConfig aero;
  aero.name = "c6_only";
  aero.reference_area_m2 = 1.0;
  aero.reference_diameter_m = 1.0;
  aero.c6_yaw_per_yaw_incidence_rate = k_c6;
  PhaseConfig p = testing::phase("glide", "dopri5", 0.01, testing::at_phase_time(2.0));
  p.aero = std::make_shared<vehicle::RocketAero>(aero);
  m->phases.push_back(p);
  const FlightModel model(m);
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const double k_per_izz = 0.5 * k_rho * k_speed * k_speed * k_c6 / (2.0 * k_speed) / k_izz;
  const auto t = r.trajectory.column("t");
  const auto yaw_rate = r.trajectory.column("r");
  const auto aero_mz = r.trajectory.column("aero_mz");
  constexpr double k_rate_tol_rad_s = 1e-9;  // dopri5 at 1e-10
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double expected = k_r0 * std::exp(-k_per_izz * t[i]);
    EXPECT_NEAR(yaw_rate[i], expected, k_rate_tol_rad_s) << "t = " << t[i];
    EXPECT_NEAR(aero_mz[i], -k_per_izz * k_izz * expected, k_izz * k_rate_tol_rad_s)
        << "t = " << t[i];
  }
  EXPECT_LT(yaw_rate.back(), 0.05 * k_r0);  // 1.8 /s over 2 s: 2.7 %
}

}  // namespace
}  // namespace simspace::sim
