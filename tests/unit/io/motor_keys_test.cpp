// Dispersion and sizing keys of the vehicle and environment: a solid motor given by a
// normalised thrust shape and its vacuum Isp (the curve scaled to g0 Isp m_p, stretched to
// burn_time), thrust_scale on both kinds of motor, the aerodynamic axial and normal scales and
// the environment's density scale.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/io/vehicle_loader.hpp"

namespace simspace::io {
namespace {

constexpr double k_g0 = constants::k_g0_m_s2;

io::VehicleModels models_of(const std::string& motor, const std::string& aero = "") {
  const std::string text =
      "vehicle:\n"
      "  stages:\n"
      "    - name: s\n"
      "      dry: {mass: 100 kg, inertia: {xx: 1 kg*m^2, yy: 1 kg*m^2, zz: 1 kg*m^2}}\n"
      "      propellant: {mass: 1000 kg}\n"
      "      motors:\n"
      "        - " + motor + "\n" +
      (aero.empty() ? std::string() : "  aerodynamics:\n    - " + aero + "\n");
  return read_vehicle(parse_config(text, "v.yaml").at("vehicle"));
}

vehicle::Vehicle vehicle_of(const std::string& motor) {
  const std::string text =
      "vehicle:\n"
      "  stages:\n"
      "    - name: s\n"
      "      dry: {mass: 100 kg, inertia: {xx: 1 kg*m^2, yy: 1 kg*m^2, zz: 1 kg*m^2}}\n"
      "      propellant: {mass: 1000 kg}\n"
      "      motors:\n"
      "        - " + motor + "\n";
  const ConfigNode root = parse_config(text, "v.yaml");
  return *read_vehicle(root.at("vehicle")).vehicle;
}

TEST(MotorKeys, AThrustShapeIsScaledToItsIspAndStretchedToItsBurnTime) {
  // A trapezoid of unit height over 0..10 (integral 9), stretched to 60 s: integral 54 s;
  // the curve's impulse must be g0 Isp m_p (vacuum, no nozzle term).
  const vehicle::Vehicle v = vehicle_of(
      "{name: m, type: solid, vacuum_isp: 250 s, burn_time: 60 s,"
      " thrust_shape: {time: [0 s, 1 s, 9 s, 10 s], value: [0, 1, 1, 0]}}");
  const vehicle::SolidMotor& m = *v.motor(0).solid();
  EXPECT_DOUBLE_EQ(m.burn_time_s(), 60.0);
  EXPECT_NEAR(m.vacuum_total_impulse_Ns(), k_g0 * 250.0 * 1000.0, 1e-6);
  EXPECT_NEAR(m.vacuum_isp_s(), 250.0, 1e-9);
  // Peak thrust: I / 54 s on the flat part.
  EXPECT_NEAR(m.evaluate(30.0, 0.0, 1000.0).thrust_N, k_g0 * 250.0 * 1000.0 / 54.0, 1e-6);
}

TEST(MotorKeys, ThePressureTermIsTakenOutOfTheDesignCurve) {
  // With a design pressure and exit area the vacuum impulse is I_des + P_des A_e t_b.
  const vehicle::Vehicle v = vehicle_of(
      "{name: m, type: solid, vacuum_isp: 280 s, design_pressure: 101325 Pa,"
      " nozzle_exit_area: 0.5 m^2, thrust_shape: {time: [0 s, 50 s], value: [1, 1]}}");
  EXPECT_NEAR(v.motor(0).solid()->vacuum_isp_s(), 280.0, 1e-9);
}

TEST(MotorKeys, ThrustShapeAndCurveTogetherAreRefused) {
  EXPECT_THROW(vehicle_of("{name: m, type: solid, vacuum_isp: 250 s,"
                          " thrust_shape: {time: [0 s, 10 s], value: [1, 1]},"
                          " thrust_curve: {time: [0 s, 10 s], thrust: [1 kN, 1 kN]}}"),
               InputError);
}

TEST(MotorKeys, ThrustScaleKeepsASolidsImpulseAndALiquidsIsp) {
  const vehicle::Vehicle solid = vehicle_of(
      "{name: m, type: solid, thrust_scale: 1.25,"
      " thrust_curve: {time: [0 s, 10 s], thrust: [100 kN, 100 kN]}}");
  const vehicle::SolidMotor& s = *solid.motor(0).solid();
  EXPECT_DOUBLE_EQ(s.burn_time_s(), 8.0);
  EXPECT_NEAR(s.evaluate(4.0, 0.0, 1000.0).thrust_N, 125.0e3, 1e-6);
  EXPECT_NEAR(s.evaluate(4.0, 0.0, 1000.0).mass_flow_kg_s, 1000.0 / 8.0, 1e-9);
  const vehicle::Vehicle liquid = vehicle_of(
      "{name: m, type: liquid, vacuum_thrust: 10 kN, vacuum_isp: 300 s, thrust_scale: 0.9}");
  const vehicle::LiquidMotor& l = *liquid.motor(0).liquid();
  EXPECT_NEAR(l.config().vacuum_thrust_N, 9.0e3, 1e-9);
  EXPECT_NEAR(l.full_mass_flow_kg_s(), 9.0e3 / (k_g0 * 300.0), 1e-12);
}

TEST(DispersionKeys, AerodynamicScalesMultiplyTheAxialAndNormalForcesAndTheMoment) {
  const std::string motor = "{name: m, type: liquid, vacuum_thrust: 10 kN, vacuum_isp: 300 s}";
  const std::string body = "name: body, type: rocket, reference_area: 0.5 m^2, "
                           "reference_diameter: 0.8 m, axial_force: 0.3, "
                           "normal_force_slope: 2.5 1/rad, cp_station: -1 m";
  const auto plain = models_of(motor, "{" + body + "}").aerodynamics.at(0);
  const auto scaled =
      models_of(motor, "{" + body + ", axial_scale: 1.2, normal_scale: 0.9}").aerodynamics.at(0);
  vehicle::AeroInput in;
  in.mach = 0.8;
  in.alpha_rad = 0.05;
  in.alpha_p_rad = 0.05;
  in.alpha_total_rad = 0.05;
  in.qbar_pa = 20.0e3;
  in.airspeed_m_s = 270.0;
  const vehicle::AeroOutput a = plain->evaluate(in);
  const vehicle::AeroOutput b = scaled->evaluate(in);
  ASSERT_NE(a.force_body_N.x(), 0.0);
  EXPECT_NEAR(b.force_body_N.x(), 1.2 * a.force_body_N.x(), 1e-9 * std::abs(a.force_body_N.x()));
  EXPECT_NEAR(b.force_body_N.z(), 0.9 * a.force_body_N.z(), 1e-9 * std::abs(a.force_body_N.z()) + 1e-12);
  EXPECT_NEAR((b.moment_cg_body_Nm - 0.9 * a.moment_cg_body_Nm).norm(), 0.0,
              1e-9 * a.moment_cg_body_Nm.norm() + 1e-12);
  EXPECT_EQ(scaled->name(), "body");
}

TEST(DispersionKeys, TheDensityScaleMultipliesTheDensityOnly) {
  const std::string base = "earth: wgs84\ngravity: j2\natmosphere: us76\nwind: none\n";
  const math::Geodetic site{0.0, 0.0, 0.0};
  const sim::EnvironmentConfig plain =
      read_environment(parse_config(base, "e.yaml"), site, nullptr);
  const sim::EnvironmentConfig scaled =
      read_environment(parse_config(base + "density_scale: 1.15\n", "e.yaml"), site, nullptr);
  const env::AtmosphereSample a = plain.atmosphere->at(20.0e3);
  const env::AtmosphereSample b = scaled.atmosphere->at(20.0e3);
  EXPECT_NEAR(b.density_kg_m3, 1.15 * a.density_kg_m3, 1e-15);
  EXPECT_DOUBLE_EQ(b.pressure_pa, a.pressure_pa);
  EXPECT_DOUBLE_EQ(b.speed_of_sound_m_s, a.speed_of_sound_m_s);
  EXPECT_THROW(read_environment(parse_config("atmosphere: none\ndensity_scale: 1.1\n", "e.yaml"),
                                site, nullptr),
               InputError);
}

}  // namespace
}  // namespace simspace::io
