#pragma once
/// A two-stage vehicle with a cross-fed engine, for the tests of burning and jettison: the core
/// stage ("core", 1000 kg dry, no propellant of its own) carries "core_engine", fed from the
/// tank of the "booster" stage (500 kg dry, 3000 kg of propellant at (1, 2, 0) m), which has
/// its own "booster_engine". Both engines: 100 kN vacuum thrust, Isp 300 s, thrust point at
/// x = -5 m.

#include "simspace/vehicle/vehicle.hpp"

namespace simspace::testing {

inline vehicle::Vehicle cross_fed_vehicle() {
  vehicle::StageConfig core{"core", {1000.0, Vec3::Zero(), Mat3::Zero()},
                            {0.0, Vec3::Zero(), Mat3::Zero()}, {}};
  vehicle::LiquidMotorConfig engine;
  engine.name = "core_engine";
  engine.vacuum_thrust_N = 1.0e5;
  engine.vacuum_isp_s = 300.0;
  engine.thrust_point_body_m = Vec3(-5.0, 0.0, 0.0);
  engine.tank = "booster";  // fed from the booster (cross-feed)
  core.motors.emplace_back(engine);
  vehicle::StageConfig booster{"booster", {500.0, Vec3(1.0, 2.0, 0.0), Mat3::Zero()},
                               {3000.0, Vec3(1.0, 2.0, 0.0), Mat3::Zero()}, {}};
  vehicle::LiquidMotorConfig booster_engine = engine;
  booster_engine.name = "booster_engine";
  booster_engine.tank = "";
  booster.motors.emplace_back(booster_engine);
  vehicle::VehicleConfig config;
  config.stages = {core, booster};
  return vehicle::Vehicle(config);
}

}  // namespace simspace::testing
