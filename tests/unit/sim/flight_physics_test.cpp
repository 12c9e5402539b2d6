/// Physics checks of the flight simulator against closed-form results: Tsiolkovsky's rocket
/// equation, conservation in a coast, torque-free precession, and jet damping.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "simspace/core/constants.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "free_space_mission.hpp"

namespace simspace::sim {
namespace {

using constants::k_g0_m_s2;

using testing::at_phase_time;
using testing::free_space_mission;
using testing::make_vehicle;
using testing::phase;

TEST(FlightPhysics, VacuumBurnMatchesTsiolkovsky) {
  const double dry = 1000.0, prop = 3000.0, thrust = 60e3, isp = 300.0;
  for (Dof dof : {Dof::three, Dof::six}) {
    auto m = free_space_mission(make_vehicle(dry, prop, thrust, isp, Vec3(500, 4000, 4000)), dof);
    EndCondition burnout;
    burnout.kind = EndCondition::Kind::burnout;
    burnout.motor = "engine";
    burnout.label = "end.burnout";
    PhaseConfig p = phase("burn", "rk4", 0.05, burnout);
    p.ignite = {"engine"};
    p.steering = std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
    m->phases.push_back(p);
    m->simulation.event_time_tol_s = 1e-9;
    const FlightModel model(m);
    const RunResult r = run_mission(model);
    ASSERT_EQ(r.reason, StopReason::completed) << r.message;
    const double dv_expected = isp * k_g0_m_s2 * std::log((dry + prop) / dry);
    const auto v = r.trajectory.column("v_inertial");
    const auto t = r.trajectory.column("t");
    const double v0 = v.front();
    // The initial inertial speed is the earth's rotation at the start point (zero here), and
    // the thrust stays along body x, fixed in inertial space: the speed change is the delta-v.
    // RK4 at 0.05 s with the burnout located to 1e-9 s (60 m/s^2 x 1e-9 s is 2e-11 of the
    // delta-v): measured errors 6.6e-7, 2.2e-8, 1.2e-9 at 0.5, 0.25, 0.1 s, below 1e-9 here.
    constexpr double k_dv_rel_tol = 1e-9;
    EXPECT_NEAR((v.back() - v0) / dv_expected, 1.0, k_dv_rel_tol);
    const double burn_time = prop / (thrust / (isp * k_g0_m_s2));
    constexpr double k_event_tol_s = 1e-7;  // event location (1e-9 s) plus propellant error
    EXPECT_NEAR(t.back(), burn_time, k_event_tol_s);
    EXPECT_NEAR(r.trajectory.column("mass").back(), dry, 1e-6);
  }
}

TEST(FlightPhysics, CoastConservesEnergyAndAngularMomentum) {
  auto m = std::make_shared<MissionConfig>();
  m->name = "coast";
  const double mu = constants::wgs84::k_gm_m3_s2;
  m->environment.gravity = std::make_shared<env::InverseSquareGravity>(mu);
  m->environment.shape = math::Ellipsoid::sphere(6378137.0);
  m->environment.rotation_rate_rad_s = 0.0;
  m->vehicle = make_vehicle(100.0, 0.0, 0.0, 0.0, Vec3(10, 10, 10));
  m->initial.position = {0.0, 0.0, 500e3};
  const double r0 = 6378137.0 + 500e3;
  m->initial.velocity_ned_m_s = Vec3(std::sqrt(mu / r0) * 0.4, std::sqrt(mu / r0) * 0.95, 0.0);
  m->simulation.dof = Dof::three;
  m->simulation.output_interval_s = 60.0;
  m->simulation.stop_at_ground_impact = false;
  PhaseConfig p = phase("coast", "dopri5", 10.0, at_phase_time(6000.0));
  p.steering = std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
  m->phases.push_back(p);
  const FlightModel model(m);
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const auto x = r.trajectory.column("eci_x"), y = r.trajectory.column("eci_y"),
             z = r.trajectory.column("eci_z"), v = r.trajectory.column("v_inertial");
  auto energy = [&](std::size_t i) {
    return 0.5 * v[i] * v[i] - mu / std::sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  };
  const double e0 = energy(0);
  double worst = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(energy(i) / e0 - 1));
  // dopri5 at rel/abs tolerance 1e-10 over ~1 orbit: energy drift ~ tolerance x steps.
  constexpr double k_energy_rel_tol = 1e-8;
  EXPECT_LT(worst, k_energy_rel_tol);
  // Angular momentum: the orbital plane stays put (inclination and node constant).
  const auto inc = r.trajectory.column("orbit_i");  // rad
  constexpr double k_inclination_tol_rad = 1e-8 * constants::k_deg;
  for (double i : inc) EXPECT_NEAR(i, inc.front(), k_inclination_tol_rad);
}

TEST(FlightPhysics, TorqueFreeAxisymmetricBodyPrecessesAtTheAnalyticRate) {
  // Euler's equations for Ixx = Ia, Iyy = Izz = It and no torque: the transverse rate turns in
  // body axes at lambda = (Ia - It) / It * p (Goldstein, Classical Mechanics, §5.6).
  const double ia = 2.0, it = 10.0, p0 = 3.0, wt = 0.2;
  auto m = free_space_mission(make_vehicle(50.0, 0.0, 0.0, 0.0, Vec3(ia, it, it)), Dof::six);
  m->initial.omega_body_rad_s = Vec3(p0, wt, 0.0);
  m->initial.omega_relative_to_earth = false;
  m->simulation.output_interval_s = 0.5;
  m->phases.push_back(phase("spin", "dopri5", 0.01, at_phase_time(20.0)));
  const FlightModel model(m);
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const auto t = r.trajectory.column("t"), q = r.trajectory.column("q"),
             rr = r.trajectory.column("r"), p = r.trajectory.column("p");
  const double lambda = (ia - it) / it * p0;
  // Rates in rad/s; dopri5 at 1e-10 tolerance.
  constexpr double k_rate_tol_rad_s = 1e-6 * constants::k_deg;
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(p[i], p0, k_rate_tol_rad_s);
    EXPECT_NEAR(q[i], wt * std::cos(lambda * t[i]), k_rate_tol_rad_s) << "t = " << t[i];
    EXPECT_NEAR(rr[i], wt * std::sin(lambda * t[i]), k_rate_tol_rad_s) << "t = " << t[i];
  }
}

TEST(FlightPhysics, JetDampingReducesBodyRates) {
  auto rate_after_burn = [](bool jet_damping) {
    auto m = free_space_mission(make_vehicle(1000.0, 3000.0, 60e3, 300.0, Vec3(500, 4000, 4000)),
                                Dof::six);
    m->initial.omega_body_rad_s = Vec3(0.0, 0.1, 0.0);
    m->initial.omega_relative_to_earth = false;
    PhaseConfig p = phase("burn", "dopri5", 0.1, at_phase_time(60.0));
    p.ignite = {"engine"};
    p.jet_damping = jet_damping;
    m->phases.push_back(p);
    const FlightModel model(m);
    const RunResult r = run_mission(model);
    EXPECT_EQ(r.reason, StopReason::completed) << r.message;
    return r.trajectory.column("q").back();
  };
  const double with = rate_after_burn(true);
  const double without = rate_after_burn(false);
  // Without jet damping the pitch rate still changes (the inertia shrinks: I w' = -I' w
  // spins it up); with it, the exhaust carries angular momentum away (Thomson 1961, §7.8).
  EXPECT_LT(std::abs(with), std::abs(without));
  EXPECT_LT(std::abs(with), 0.1);  // rad/s: the initial rate
}

}  // namespace
}  // namespace simspace::sim

namespace simspace::sim {
namespace {

/// Pitch [rad] reached after `t_s` of a thrusting free-space burn steered by thrust-vector
/// control toward a pitch 10 deg below the initial attitude, with a gimbal rate limit.
double pitch_after_tvc_burn(double gimbal_rate_max_rad_s, double t_s) {
  auto m = free_space_mission(make_vehicle(1000.0, 3000.0, 60e3, 300.0, Vec3(500, 40000, 40000)),
                              Dof::six);
  m->initial.euler_ned_rad = Vec3(0.0, 0.0, 0.0);
  m->initial.omega_relative_to_earth = false;
  PhaseConfig p = phase("burn", "dopri5", 0.01, at_phase_time(t_s));
  p.ignite = {"engine"};
  p.steering = std::make_shared<guidance::HoldAttitude>(
      guidance::HoldAttitude::launch_inertial(0.0, -10.0 * constants::k_deg, 0.0));
  guidance::ThrustVectorControlConfig tvc;
  tvc.pd.kp_Nm_per_rad = Vec3(0.0, 4.0e4, 4.0e4);
  tvc.pd.kd_Nm_s_per_rad = Vec3(0.0, 2.0e4, 2.0e4);
  tvc.gimbal_max_rad = 1.0 * constants::k_deg;
  tvc.gimbal_rate_max_rad_s = gimbal_rate_max_rad_s;
  p.control = std::make_shared<guidance::ThrustVectorControl>(tvc);
  m->phases.push_back(p);
  const FlightModel model(m);
  const RunResult r = run_mission(model);
  EXPECT_EQ(r.reason, StopReason::completed) << r.message;
  return r.trajectory.column("pitch_launch").back();
}

TEST(FlightPhysics, ThrustVectorControlTurnsTheVehicleWithinItsGimbalRateLimit) {
  // The command is 10 deg away, so the PD law saturates the 1 deg gimbal. Free gimbal: the
  // moment T l sin(1 deg) = 5.2 kN m on I = 4e4 kg m^2 gives 0.13 rad/s^2, 0.94 deg in 0.5 s.
  // At 0.1 deg/s the gimbal ramps (delta = rate t), the moment grows as t and the pitch as t^3:
  // 0.016 deg in 0.5 s. Before the actuator was a state, a finite rate limit froze the gimbal.
  const double free = pitch_after_tvc_burn(std::numeric_limits<double>::infinity(), 0.5);
  const double limited = pitch_after_tvc_burn(0.1 * constants::k_deg, 0.5);
  constexpr double k_deg = constants::k_deg;
  EXPECT_NEAR(free, -0.94 * k_deg, 0.1 * k_deg);  // the 20 ms actuator lag and the cg motion: ~5 %
  EXPECT_LT(limited, -0.005 * k_deg);
  EXPECT_GT(limited, -0.03 * k_deg);
}

}  // namespace
}  // namespace simspace::sim
