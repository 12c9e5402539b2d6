#include "simspace/vehicle/motor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::vehicle {
namespace {

using interp::Axis;
using interp::Extrapolation;
using interp::Method;
using interp::Table1D;

// Sums of O(100) terms of magnitude ~1 with relative rounding 1e-16 each.
constexpr double k_sum_rel_tol = 1e-12;
// The brief's requirement for the propellant balance of a solid motor.
constexpr double k_propellant_balance_rel_tol = 1e-9;

Table1D curve(std::vector<double> t_s, std::vector<double> thrust_N, Method method) {
  return Table1D("thrust", {Axis{"time", "s", std::move(t_s), Extrapolation::error}},
                 std::move(thrust_N), method, "N");
}

SolidMotorConfig solid_config(Method method = Method::linear) {
  SolidMotorConfig c{
      "srm", curve({0.0, 1.0, 3.0, 4.0, 6.0}, {1000.0, 2000.0, 2200.0, 1500.0, 0.0}, method)};
  c.propellant_mass_kg = 13.0;
  return c;
}

/// Composite Simpson over each breakpoint interval with `n` (even) panels: exact for
/// piecewise cubics whose pieces join at the breakpoints.
double simpson_over(const std::vector<double>& bp, const std::function<double(double)>& f, int n) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const double h = (bp[i + 1] - bp[i]) / n;
    double s = f(bp[i]) + f(bp[i + 1] - 1e-12 * h);  // the right end, inside the burn
    for (int k = 1; k < n; ++k) {
      s += (k % 2 == 1 ? 4.0 : 2.0) * f(bp[i] + k * h);
    }
    sum += s * h / 3.0;
  }
  return sum;
}

TEST(SolidMotor, TotalImpulseOfALinearCurveIsTheTrapezoidSum) {
  const SolidMotor motor(solid_config());
  // 1500 + 2 * 2100 + 1850 + 2 * 750 = 9050 N s.
  EXPECT_NEAR(motor.design_total_impulse_Ns(), 9050.0, k_sum_rel_tol * 9050.0);
  EXPECT_DOUBLE_EQ(motor.burn_time_s(), 6.0);
}

TEST(SolidMotor, MassFlowIntegratesToThePropellantMassForEveryMethod) {
  // Simpson with 400 panels per interval: exact for the cubic pieces (step, linear, lagrange2,
  // lagrange3, akima); for lagrange4/5 its error (h^4 f'''') is ~1e-14 relative here.
  constexpr int k_panels = 400;
  for (Method method : {Method::step, Method::linear, Method::lagrange2, Method::lagrange3,
                        Method::lagrange4, Method::lagrange5, Method::akima}) {
    SolidMotorConfig c{"srm", curve({0.0, 1.0, 2.0, 3.5, 4.5, 6.0},
                                    {1800.0, 2000.0, 2100.0, 1900.0, 1600.0, 1200.0}, method)};
    c.propellant_mass_kg = 13.0;
    const SolidMotor motor(c);
    const auto& bp = c.thrust_N_vs_time_s.axes()[0].breakpoints;
    const double burned_kg = simpson_over(
        bp, [&](double t) { return motor.evaluate(t, 0.0, 1.0).mass_flow_kg_s; }, k_panels);
    EXPECT_NEAR(burned_kg / c.propellant_mass_kg, 1.0, k_propellant_balance_rel_tol)
        << interp::to_string(method);
    const double impulse_Ns = simpson_over(
        bp, [&](double t) { return c.thrust_N_vs_time_s(t); }, k_panels);
    EXPECT_NEAR(motor.design_total_impulse_Ns() / impulse_Ns, 1.0, k_propellant_balance_rel_tol)
        << interp::to_string(method);
  }
}

TEST(SolidMotor, BurnOutAndIgnition) {
  const SolidMotor motor(solid_config());
  EXPECT_FALSE(motor.evaluate(-1.0, 0.0, 13.0).burned_out);
  EXPECT_EQ(motor.evaluate(-1.0, 0.0, 13.0).thrust_N, 0.0);
  EXPECT_FALSE(motor.evaluate(2.0, 0.0, 13.0).burned_out);
  EXPECT_NEAR(motor.evaluate(2.0, 0.0, 13.0).thrust_N, 2100.0, 1e-9);
  // The burn is the closed interval [0, 6 s]: at the burn time the curve's last value (0 N
  // here), after it burnout.
  EXPECT_FALSE(motor.evaluate(6.0, 0.0, 1.0).burned_out);
  const MotorOutput after = motor.evaluate(6.0 + 1e-9, 0.0, 1.0);
  EXPECT_TRUE(after.burned_out);
  EXPECT_EQ(after.thrust_N, 0.0);
  EXPECT_EQ(after.mass_flow_kg_s, 0.0);
  EXPECT_TRUE(motor.evaluate(2.0, 0.0, 0.0).burned_out);  // no propellant left
}

TEST(SolidMotor, AFlatCurveThrustsUpToItsLastInstant) {
  // The last integrator stage of the step that ends on the burnout evaluates the motor at the
  // burn time itself: a flat curve must still thrust there, or every step loses impulse.
  SolidMotorConfig c{"flat", curve({0.0, 10.0}, {5000.0, 5000.0}, Method::linear)};
  c.propellant_mass_kg = 20.0;
  const SolidMotor motor(c);
  const MotorOutput end = motor.evaluate(10.0, 0.0, 1e-300);
  EXPECT_FALSE(end.burned_out);
  EXPECT_EQ(end.thrust_N, 5000.0);
  EXPECT_EQ(end.mass_flow_kg_s, 2.0);  // 20 kg over 10 s
}

TEST(SolidMotor, HigherAmbientPressureLowersThrust) {
  SolidMotorConfig c = solid_config();
  c.design_pressure_pa = constants::us76::k_p0_pa;
  c.nozzle_exit_area_m2 = 0.01;
  const SolidMotor motor(c);
  const double t = 2.0;
  const double at_design = motor.evaluate(t, c.design_pressure_pa, 13.0).thrust_N;
  const double in_vacuum = motor.evaluate(t, 0.0, 13.0).thrust_N;
  EXPECT_NEAR(at_design, 2100.0, 1e-9);
  // eq. 25 with the momentum-balance sign: T = T_des + (P_des - P_a) A_e.
  EXPECT_NEAR(in_vacuum, 2100.0 + 101325.0 * 0.01, 1e-9);
  EXPECT_LT(motor.evaluate(t, 2.0 * c.design_pressure_pa, 13.0).thrust_N, at_design);
  // The flow does not depend on the ambient pressure.
  EXPECT_EQ(motor.evaluate(t, 0.0, 13.0).mass_flow_kg_s,
            motor.evaluate(t, c.design_pressure_pa, 13.0).mass_flow_kg_s);
  // Vacuum impulse adds P_des A_e over the whole burn.
  EXPECT_NEAR(motor.vacuum_total_impulse_Ns(), 9050.0 + 1013.25 * 6.0, 1e-8);
  EXPECT_NEAR(motor.vacuum_isp_s(), motor.vacuum_total_impulse_Ns() / (constants::k_g0_m_s2 * 13.0),
              1e-12);
}

TEST(SolidMotor, RejectsBadInput) {
  SolidMotorConfig c = solid_config();
  c.propellant_mass_kg = -1.0;
  EXPECT_THROW(SolidMotor{c}, InputError);
  c = solid_config();
  c.thrust_N_vs_time_s = curve({0.5, 2.0}, {10.0, 10.0}, Method::linear);
  EXPECT_THROW(SolidMotor{c}, InputError);
  c = solid_config();
  c.thrust_N_vs_time_s = curve({0.0, 2.0}, {10.0, -1.0}, Method::linear);
  EXPECT_THROW(SolidMotor{c}, InputError);
  c = solid_config();
  c.misalignment_xi_rad = 2.0;
  try {
    SolidMotor motor(c);
    FAIL() << "xi = 2 rad accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "srm");
  }
}

LiquidMotorConfig liquid_config() {
  LiquidMotorConfig c;
  c.name = "engine";
  c.vacuum_thrust_N = 1.0e6;
  c.vacuum_isp_s = 320.0;
  c.sea_level_thrust_N = 0.9e6;
  return c;
}

TEST(LiquidMotor, SeaLevelThrustGivesTheExitAreaAndIspConsistency) {
  const LiquidMotor motor(liquid_config());
  const double p_sl = constants::us76::k_p0_pa;
  EXPECT_NEAR(motor.exit_area_m2(), 1.0e5 / p_sl, 1e-15);
  const MotorOutput vac = motor.evaluate(10.0, 0.0, 100.0);
  const MotorOutput sl = motor.evaluate(10.0, p_sl, 100.0);
  const double g0 = constants::k_g0_m_s2;
  EXPECT_NEAR(vac.thrust_N, 1.0e6, 1e-6);
  EXPECT_NEAR(sl.thrust_N, 0.9e6, 1e-6);
  EXPECT_EQ(vac.mass_flow_kg_s, sl.mass_flow_kg_s);
  EXPECT_NEAR(vac.thrust_N / (g0 * vac.mass_flow_kg_s), 320.0, 1e-12 * 320.0);
  EXPECT_NEAR(sl.thrust_N / (g0 * sl.mass_flow_kg_s), 288.0, 1e-12 * 288.0);  // 320 * 0.9
}

TEST(LiquidMotor, SeaLevelIspGivesTheSameEngine) {
  LiquidMotorConfig c = liquid_config();
  c.sea_level_thrust_N.reset();
  c.sea_level_isp_s = 288.0;
  const LiquidMotor motor(c);
  EXPECT_NEAR(motor.evaluate(0.0, constants::us76::k_p0_pa, 1.0).thrust_N, 0.9e6, 1e-6);
  c.sea_level_thrust_N = 0.9e6;  // both given: ambiguous
  EXPECT_THROW(LiquidMotor{c}, InputError);
}

TEST(LiquidMotor, ThrottleScalesFlowAndMomentumThrustOnly) {
  LiquidMotorConfig c = liquid_config();
  c.throttle_vs_time_s =
      Table1D("throttle", {Axis{"time", "s", {0.0, 10.0, 20.0}, Extrapolation::clamp}},
              {1.0, 0.5, 0.5}, Method::linear);
  const LiquidMotor motor(c);
  const double p_pa = 50000.0;
  const MotorOutput out = motor.evaluate(30.0, p_pa, 1.0);  // clamped: throttle 0.5
  EXPECT_NEAR(out.thrust_N, 0.5e6 - p_pa * motor.exit_area_m2(), 1e-6);
  EXPECT_NEAR(out.mass_flow_kg_s, 0.5 * motor.full_mass_flow_kg_s(), 1e-12);
  EXPECT_NEAR(motor.evaluate(5.0, 0.0, 1.0).mass_flow_kg_s, 0.75 * motor.full_mass_flow_kg_s(),
              1e-12);
  EXPECT_TRUE(motor.evaluate(5.0, 0.0, 0.0).burned_out);
}

TEST(Motor, TsiolkovskyFromTheMotorOutputs) {
  // Burn 3000 kg of a 4000 kg stage in vacuum, integrating dv/dt = T/m, dm/dt = -mdot with
  // RK4; the result must be g0 Isp ln(m0/m1). RK4 on this smooth problem with 1000 steps:
  // error ~ (h/tau)^4 ~ 1e-12 relative.
  constexpr double k_rk4_rel_tol = 1e-9;
  const Motor motor(liquid_config());
  const double m0_kg = 4000.0;
  const double mp_kg = 3000.0;
  const double mdot = motor.evaluate(0.0, 0.0, mp_kg).mass_flow_kg_s;
  const double burn_s = mp_kg / mdot;
  const int steps = 1000;
  const double h = burn_s / steps;
  // The tank is not empty before the end of the burn: pass a positive propellant left.
  const auto accel = [&](double t, double m) { return motor.evaluate(t, 0.0, mp_kg).thrust_N / m; };
  double v = 0.0;
  double m = m0_kg;
  for (int i = 0; i < steps; ++i) {
    const double t = i * h;
    const double k1 = accel(t, m);
    const double k2 = accel(t + h / 2, m - mdot * h / 2);
    const double k4 = accel(t + h, m - mdot * h);
    v += h / 6.0 * (k1 + 4.0 * k2 + k4);  // k3 = k2: the mass does not depend on v
    m -= mdot * h;
  }
  const double dv_rocket = constants::k_g0_m_s2 * motor.vacuum_isp_s() * std::log(m0_kg / m);
  EXPECT_NEAR(v / dv_rocket, 1.0, k_rk4_rel_tol);
  EXPECT_NEAR(motor.vacuum_total_impulse_Ns(mp_kg), 1.0e6 * burn_s, 1e-9 * 1.0e6 * burn_s);

  const Motor solid(solid_config());
  EXPECT_NEAR(solid.vacuum_total_impulse_Ns(13.0), solid.solid()->vacuum_total_impulse_Ns(), 1e-9);
  EXPECT_EQ(solid.name(), "srm");
  EXPECT_TRUE(solid.is_solid());
  EXPECT_EQ(motor.liquid()->name(), "engine");
}

TEST(Motor, MisalignmentDirection) {
  const double xi = 0.1;
  const double eta = 0.3;
  const Vec3 d = thrust_direction_body(xi, eta);
  EXPECT_NEAR(d.norm(), 1.0, 1e-15);
  EXPECT_NEAR(d.x(), std::cos(xi), 1e-15);
  EXPECT_NEAR(d.y(), std::sin(xi) * std::cos(eta), 1e-15);  // eq. 26, F_T2
  EXPECT_NEAR(d.z(), std::sin(xi) * std::sin(eta), 1e-15);  // eq. 26, F_T3
  const Vec3 down = thrust_direction_body(xi, constants::k_pi / 2);
  EXPECT_NEAR(down.y(), 0.0, 1e-15);
  EXPECT_GT(down.z(), 0.0);

  LiquidMotorConfig c = liquid_config();
  c.misalignment_xi_rad = xi;
  c.misalignment_eta_rad = eta;
  c.thrust_point_body_m = Vec3(-20.0, 0.0, 0.1);
  const MotorOutput out = LiquidMotor(c).evaluate(0.0, 0.0, 1.0);
  EXPECT_TRUE(out.direction_body.isApprox(d, 1e-15));
  EXPECT_EQ(out.thrust_point_body_m, c.thrust_point_body_m);
}

TEST(Motor, PressureCorrectionNeverNegative) {
  EXPECT_EQ(pressure_corrected_thrust_N(100.0, 0.0, 1.0e5, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(pressure_corrected_thrust_N(100.0, 10.0, 5.0, 2.0), 110.0);
}

}  // namespace
}  // namespace simspace::vehicle
