/// A value that goes non-finite in flight is reported where it is produced: the variable, the
/// block that wrote it from finite inputs, the mission keys (with their file and line) that
/// configure that block, the phase and the time; not where a later block trips over it.

#include "simspace/sim/flight_diagnosis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "free_space_mission.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/vehicle/aerodynamics.hpp"

namespace simspace::sim {
namespace {

constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
/// The altitude above which the test models go wrong [m].
constexpr double k_bad_altitude_m = 50.0;

/// Sea-level air up to k_bad_altitude_m, then a temperature (and so a speed of sound) that is
/// NaN while the density stays: a table's interpolant gone below 0 K, say.
class BrokenAtmosphere final : public env::Atmosphere {
 public:
  BrokenAtmosphere() : Atmosphere(-1.0e3, 1.0e5, true) {}
  std::string_view name() const override { return "broken"; }

 private:
  env::AtmosphereSample do_at(double alt_m) const override {
    const double t_k = alt_m > k_bad_altitude_m ? k_nan : 288.15;
    return {t_k, 101325.0, 1.225, k_nan, 28.9644};
  }
};

/// A drag model whose force is NaN above Mach 0.25 (a DAVE-ML piecewise without otherwise).
class NanAboveMach final : public vehicle::AeroModel {
 public:
  NanAboveMach() : AeroModel("nan_above_mach") {}

 private:
  vehicle::AeroOutput do_evaluate(const vehicle::AeroInput& in) const override {
    vehicle::AeroOutput out;
    out.force_body_N = Vec3(in.mach > 0.25 ? k_nan : -10.0, 0.0, 0.0);
    return out;
  }
};

/// A body launched straight up at 200 m/s from sea level through `atmosphere` with the
/// aerodynamic model `aero`, one phase "climb", in 6-DOF; the keys of the models carry file
/// lines as the mission reader would give them.
std::shared_ptr<MissionConfig> climb(std::shared_ptr<const env::Atmosphere> atmosphere,
                                     std::shared_ptr<const vehicle::AeroModel> aero) {
  auto m = testing::free_space_mission(
      testing::make_vehicle(100.0, 0.0, 0.0, 0.0, Vec3(10.0, 50.0, 50.0)), Dof::six);
  m->initial.position = {0.0, 0.0, 0.0};
  m->initial.velocity_ned_m_s = Vec3(0.0, 0.0, -200.0);
  m->initial.euler_ned_rad = Vec3(0.0, 0.5 * std::numbers::pi, 0.0);
  m->environment.atmosphere = std::move(atmosphere);
  m->phases.push_back(testing::phase("climb", "rk4", 0.01, testing::at_phase_time(2.0)));
  m->phases[0].aero = std::move(aero);
  m->input_locations["environment.atmosphere"] = {"m.yaml", 6, "environment.atmosphere"};
  m->input_locations["phases[0].aerodynamics"] = {"m.yaml", 21, "phases[0].aerodynamics"};
  return m;
}

/// The run's message, which must be a numerical failure.
std::string failure_of(const std::shared_ptr<MissionConfig>& mission) {
  const FlightModel model(mission);
  const RunResult r = run_mission(model);
  EXPECT_EQ(r.reason, StopReason::numerical) << r.message;
  return r.message;
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(FlightDiagnosis, ANaNThatMakesALaterBlockThrowIsReportedWhereItWasProduced) {
  // The aerodynamic model refuses the NaN Mach number ("non-finite flight condition"); the
  // report follows the Mach number back to the speed of sound the atmosphere wrote.
  vehicle::BodyAxisAeroConfig drag;
  drag.name = "body";
  drag.reference_area_m2 = 1.0;
  drag.span_m = drag.chord_m = 1.0;
  drag.drag = vehicle::Coefficient(0.3);
  const std::string message =
      failure_of(climb(std::make_shared<BrokenAtmosphere>(),
                       std::make_shared<vehicle::BodyAxisAero>(std::move(drag))));
  expect_contains(message, "phase 'climb'");
  expect_contains(message, "flight variable 'speed_of_sound_m_s' written by block 'atmosphere'");
  expect_contains(message, "environment.atmosphere at m.yaml:6 (broken)");
  expect_contains(message, "it reached block 'aerodynamics', which failed");
  // The body crosses 50 m a quarter of a second after launch (200 m/s, a little slowed by
  // its drag; no gravity).
  const std::size_t at = message.find("at t = ");
  ASSERT_NE(at, std::string::npos) << message;
  const double t_s = std::stod(message.substr(at + 7));
  EXPECT_GT(t_s, 0.24);
  EXPECT_LT(t_s, 0.27);
}

TEST(FlightDiagnosis, ANaNOutputIsReportedWithItsBlockVariableKeysAndTime) {
  const std::string message =
      failure_of(climb(std::make_shared<env::ExponentialAtmosphere>(1.225, 8500.0),
                       std::make_shared<NanAboveMach>()));
  expect_contains(message, "phase 'climb'");
  expect_contains(message, "non-finite value nan in flight variable 'aero_force_body_n'[0]");
  expect_contains(message, "written by block 'aerodynamics'");
  expect_contains(message, "phases[0].aerodynamics at m.yaml:21");
  expect_contains(message, "model 'nan_above_mach'");
  expect_contains(message, "from finite inputs at t = ");
}

TEST(FlightDiagnosis, EachBlockNamesTheKeysThatConfigureIt) {
  auto m = climb(std::make_shared<BrokenAtmosphere>(), std::make_shared<NanAboveMach>());
  const flow::DiscreteState ds(*m->vehicle);
  EXPECT_EQ(block_input_keys(*m, 0, ds, "atmosphere"),
            "environment.atmosphere at m.yaml:6 (broken)");
  EXPECT_EQ(block_input_keys(*m, 0, ds, "gravity"), "environment.gravity");
  EXPECT_EQ(block_input_keys(*m, 0, ds, "guidance"), "phases[0].guidance");
  EXPECT_EQ(block_input_keys(*m, 0, ds, "air_data"), "");  // computed from the others only
}

}  // namespace
}  // namespace simspace::sim
