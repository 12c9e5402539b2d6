/// Events and discontinuities of a flight: a phase end that coincides with a burnout, a solid
/// motor burning its last gram, a Mach end condition that must not fire in vacuum, and a NaN
/// that must stop the run naming its variable and block.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "free_space_mission.hpp"
#include "simspace/env/table_atmosphere.hpp"
#include "simspace/env/wind.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::sim {
namespace {

/// The time of the first event called `name`, or NaN.
double event_time(const RunResult& r, const std::string& name) {
  for (const EventRecord& e : r.events) {
    if (e.name == name) return e.t_s;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(FlightEvents, APhaseEndingOnTimeEndsEvenWhenADepletionFallsOnThatInstant) {
  // 100 kg/s exactly (300 kN at Isp 300 s with an Isp gravity of 10 m/s^2), 1000 kg of
  // propellant: RK4 at 0.5 s empties the tank to exactly 0 at 10 s, so the depletion event is
  // located at 10 s, the instant the phase is scheduled to end.
  vehicle::StageConfig st;
  st.name = "stage";
  st.dry.mass_kg = 500.0;
  st.dry.inertia_cg_body_kg_m2 = Vec3(100, 1000, 1000).asDiagonal();
  st.propellant.mass_kg = 1000.0;
  vehicle::LiquidMotorConfig engine;
  engine.name = "engine";
  engine.vacuum_thrust_N = 300e3;
  engine.vacuum_isp_s = 300.0;
  engine.isp_gravity_m_s2 = 10.0;
  st.motors.emplace_back(engine);
  vehicle::VehicleConfig vc;
  vc.stages.push_back(st);
  for (Dof dof : {Dof::three, Dof::six}) {
    auto m = testing::free_space_mission(std::make_shared<vehicle::Vehicle>(vc), dof);
    PhaseConfig burn = testing::phase("burn", "rk4", 0.5, testing::at_phase_time(10.0));
    burn.ignite = {"engine"};
    burn.steering =
        std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
    PhaseConfig coast = testing::phase("coast", "rk4", 0.5, testing::at_phase_time(5.0));
    coast.steering = burn.steering;
    m->phases = {burn, coast};
    m->simulation.max_time_s = 100.0;
    const FlightModel model(m);
    const RunResult r = run_mission(model);
    ASSERT_EQ(r.reason, StopReason::completed) << r.message;
    constexpr double k_time_tol_s = 1e-9;
    EXPECT_NEAR(r.final_time_s, 15.0, k_time_tol_s);
    ASSERT_EQ(r.events.size(), 3u);  // the burnout, the end of the burn, the end of the coast
    EXPECT_EQ(r.events[0].name, "burnout(engine)");
    EXPECT_EQ(r.events[0].kind, EventKind::burnout);
    EXPECT_FALSE(r.events[0].ends_phase);
    EXPECT_EQ(r.events[0].motor, 0);
    EXPECT_NEAR(r.events[0].t_s, 10.0, k_time_tol_s);
    EXPECT_EQ(r.events[1].phase, "burn");
    EXPECT_EQ(r.events[1].kind, EventKind::end_condition);
    EXPECT_TRUE(r.events[1].ends_phase);
    EXPECT_NEAR(r.events[1].t_s, 10.0, k_time_tol_s);
    EXPECT_EQ(r.events[2].phase, "coast");
  }
}

/// A flat solid thrust curve of `burn_s` flown at RK4 steps of `step_s`, in free space.
RunResult flat_solid_burn(double burn_s, double step_s) {
  vehicle::StageConfig st;
  st.name = "stage";
  st.dry.mass_kg = 400.0;
  st.dry.inertia_cg_body_kg_m2 = Vec3(100, 1000, 1000).asDiagonal();
  st.propellant.mass_kg = 600.0;
  vehicle::SolidMotorConfig motor{
      "srm", interp::Table1D("thrust",
                             {interp::Axis{"time", "s", {0.0, burn_s}, interp::Extrapolation::error}},
                             {50e3, 50e3}, interp::Method::linear, "N")};
  motor.propellant_mass_kg = 600.0;
  st.motors.emplace_back(motor);
  vehicle::VehicleConfig vc;
  vc.stages.push_back(st);
  auto m = testing::free_space_mission(std::make_shared<vehicle::Vehicle>(vc), Dof::three);
  EndCondition burnout;
  burnout.kind = EndCondition::Kind::burnout;
  burnout.motor = "srm";
  burnout.label = "end.burnout";
  PhaseConfig p = testing::phase("burn", "rk4", step_s, burnout);
  p.ignite = {"srm"};
  p.steering = std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
  PhaseConfig coast = testing::phase("coast", "rk4", step_s, testing::at_phase_time(1.0));
  coast.steering = p.steering;
  m->phases = {p, coast};
  const FlightModel model(m);
  return run_mission(model);
}

TEST(FlightEvents, AFlatSolidCurveBurnsItsPropellantToTheGram) {
  // The step that ends on the burnout evaluates the motor at the burn time: it must still
  // thrust there. The flow is constant, which RK4 integrates exactly: the propellant left is
  // zero to rounding at any step (before the burn-time instant counted as burning, the last
  // stage of the last step saw no flow: 0.49 kg left at 0.1 s, 2.44 kg at 0.5 s, and 1.3e-3 of
  // the speed lost). The speed gained integrates thrust / m(t), on which RK4 has a truncation
  // error ~ (h mdot / m)^4: 8e-9 at 0.3 s.
  constexpr double k_propellant_tol_kg = 1e-3;  // "to the gram"
  constexpr double k_dv_rel_tol = 1e-7;
  for (double step : {0.1, 0.5, 0.3}) {
    const RunResult r = flat_solid_burn(10.25, step);
    ASSERT_EQ(r.reason, StopReason::completed) << r.message;
    EXPECT_NEAR(r.propellant_left_kg.at(0), 0.0, k_propellant_tol_kg) << "step " << step;
    // Isp g0 = impulse / propellant = 50 kN x 10.25 s / 600 kg; dv = Isp g0 ln(1000 / 400).
    const double dv = 50e3 * 10.25 / 600.0 * std::log(1000.0 / 400.0);
    const auto v = r.trajectory.column("v_inertial");
    EXPECT_NEAR((v.back() - v.front()) / dv, 1.0, k_dv_rel_tol) << "step " << step;
    EXPECT_NEAR(event_time(r, "end.burnout"), 10.25, 1e-9);
  }
}

/// An atmosphere of constant air from 0 to 20 km (linear table), vacuum above.
std::shared_ptr<env::TableAtmosphere> air_up_to_20_km() {
  return std::make_shared<env::TableAtmosphere>(
      std::vector<double>{0.0, 20e3}, std::vector<double>{250.0, 250.0},
      std::vector<double>{5e4, 5e4}, std::vector<double>{0.7, 0.7}, interp::Method::linear,
      /*vacuum_above_top=*/true);
}

TEST(FlightEvents, AMachEndConditionDoesNotFireWhenTheFlightLeavesTheAtmosphere) {
  // Climbing at 1000 m/s (Mach 3.2) from 15 km through the top of the air at 20 km: above it
  // the Mach number is undefined, not zero, so "Mach falls below 1" must not happen there.
  auto m = testing::free_space_mission(
      testing::make_vehicle(100.0, 0.0, 0.0, 0.0, Vec3(10, 10, 10)), Dof::three);
  m->environment.atmosphere = air_up_to_20_km();
  m->initial.position = {0.0, 0.0, 15e3};
  m->initial.velocity_ned_m_s = Vec3(0.0, 0.0, -1000.0);
  EndCondition subsonic;
  subsonic.kind = EndCondition::Kind::mach;
  subsonic.value = 1.0;
  subsonic.direction = ode::Direction::falling;
  subsonic.label = "end.mach";
  PhaseConfig p = testing::phase("climb", "rk4", 0.1, testing::at_phase_time(10.0));
  p.end.push_back(subsonic);
  p.steering = std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
  m->phases.push_back(p);
  const FlightModel model(m);
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  EXPECT_TRUE(std::isnan(event_time(r, "end.mach")));
  EXPECT_NEAR(r.final_time_s, 10.0, 1e-9);
  EXPECT_TRUE(std::isnan(r.trajectory.column("mach").back()));  // 25 km: vacuum
}

/// A wind that turns to NaN after 2 s: a model that fails mid-flight.
class FailingWind final : public env::Wind {
 public:
  Vec3 velocity_ned_m_s(double, double t_s) const override {
    return t_s < 2.0 ? Vec3(5.0, 0.0, 0.0) : Vec3::Constant(std::nan(""));
  }
};

TEST(FlightEvents, ANanMidFlightStopsTheRunNamingTheVariableAndTheBlock) {
  for (Dof dof : {Dof::three, Dof::six}) {
    auto m = testing::free_space_mission(
        testing::make_vehicle(100.0, 0.0, 0.0, 0.0, Vec3(10, 10, 10)), dof);
    m->environment.atmosphere = air_up_to_20_km();
    m->environment.wind = std::make_shared<FailingWind>();
    m->initial.position = {0.0, 0.0, 10e3};
    m->initial.velocity_ned_m_s = Vec3(100.0, 0.0, 0.0);
    PhaseConfig p = testing::phase("cruise", "rk4", 0.1, testing::at_phase_time(5.0));
    p.steering =
        std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
    m->phases.push_back(p);
    const FlightModel model(m);
    const RunResult r = run_mission(model);
    EXPECT_EQ(r.reason, StopReason::numerical);
    EXPECT_NE(r.message.find("'wind_ned_m_s"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("block 'wind'"), std::string::npos) << r.message;
    // The first evaluation at t >= 2 s is the last stage of the step from 1.9 s.
    EXPECT_NE(r.message.find("at t = 2 s"), std::string::npos) << r.message;
    EXPECT_LT(r.trajectory.column("t").back(), 2.0);
  }
}

TEST(FlightEvents, APhaseThatReachesItsStepLimitStopsTheRunNamingTheLimit) {
  // A coast of 10 s at 0.1 s needs 100 steps; a limit of 30 stops it at 3 s, with the count
  // and the limit's name in the message, as a run-time stop of the numerical kind.
  auto m = testing::free_space_mission(
      testing::make_vehicle(100.0, 0.0, 0.0, 0.0, Vec3(10, 10, 10)), Dof::three);
  m->simulation.max_steps_per_phase = 30;
  PhaseConfig p = testing::phase("coast", "rk4", 0.1, testing::at_phase_time(10.0));
  p.steering = std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
  m->phases.push_back(p);
  const RunResult r = run_mission(FlightModel(m));
  EXPECT_EQ(r.reason, StopReason::numerical);
  EXPECT_EQ(r.steps, 30);
  EXPECT_NEAR(r.final_time_s, 3.0, 1e-9);
  EXPECT_NE(r.message.find("step limit reached"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("30 integrator steps"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("k_max_steps_per_phase"), std::string::npos) << r.message;
  EXPECT_EQ(r.events.back().kind, EventKind::step_limit);
}

}  // namespace
}  // namespace simspace::sim
