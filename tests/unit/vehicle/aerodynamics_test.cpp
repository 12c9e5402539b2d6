#include "simspace/vehicle/aerodynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/core/units.hpp"

namespace simspace::vehicle {
namespace {

using interp::Axis;
using interp::Extrapolation;
using interp::Method;

// Products and sums of a few O(1e5) numbers: a handful of roundings, relative.
constexpr double k_rounding_rel = 1e-13;

/// A flight condition with air-relative body velocity `v_body_m_s` and density `rho`.
AeroInput condition(const Vec3& v_body_m_s, double rho_kg_m3 = 0.5, double mach = 2.0) {
  AeroInput in;
  const double u = v_body_m_s.x();
  const double v = v_body_m_s.y();
  const double w = v_body_m_s.z();
  in.airspeed_m_s = v_body_m_s.norm();
  in.qbar_pa = 0.5 * rho_kg_m3 * in.airspeed_m_s * in.airspeed_m_s;
  in.mach = mach;
  in.alpha_rad = std::atan2(w, u);
  in.beta_rad = std::asin(v / in.airspeed_m_s);
  in.alpha_p_rad = std::atan2(w, u);
  in.alpha_y_rad = std::atan2(v, u);
  in.alpha_total_rad = std::atan2(std::hypot(v, w), u);
  return in;
}

RocketAeroConfig rocket(double x_cp_m) {
  RocketAeroConfig c;
  c.name = "rocket";
  c.reference_area_m2 = 3.0;
  c.reference_diameter_m = 2.0;
  c.axial_force = 0.4;
  c.normal_force_slope_per_rad = 3.0;
  c.cp_station_body_m = x_cp_m;
  return c;
}

TEST(RocketAero, AxialForceOnlyAtZeroIncidence) {
  const RocketAero aero(rocket(5.0));
  AeroInput in = condition({500.0, 0.0, 0.0});
  in.cg_body_m = Vec3(10.0, 0.0, 0.0);
  const AeroOutput out = aero.evaluate(in);
  const double qs = in.qbar_pa * 3.0;
  EXPECT_NEAR(out.force_body_N.x(), -0.4 * qs, k_rounding_rel * qs);
  EXPECT_EQ(out.force_body_N.y(), 0.0);
  EXPECT_EQ(out.force_body_N.z(), 0.0);
  EXPECT_TRUE(out.moment_cg_body_Nm.isZero());
}

TEST(RocketAero, CentreOfPressureAftOfCgRestoresInPitchAndYaw) {
  const double x_cg = 10.0;
  const double x_cp = 6.0;  // 4 m aft of the cg
  const RocketAero stable(rocket(x_cp));
  AeroInput in = condition({500.0, 20.0, 30.0});  // nose up (w > 0) and nose left (v > 0)
  in.cg_body_m = Vec3(x_cg, 0.0, 0.0);
  const AeroOutput out = stable.evaluate(in);
  const double qs = in.qbar_pa * 3.0;
  // Nose up -> restoring moment is nose down (M_y < 0); nose left -> nose right (M_z > 0).
  EXPECT_LT(out.moment_cg_body_Nm.y(), 0.0);
  EXPECT_GT(out.moment_cg_body_Nm.z(), 0.0);
  // Magnitudes: the normal force 3 alpha qS at an arm of 4 m.
  EXPECT_NEAR(out.moment_cg_body_Nm.y(), -qs * 3.0 * in.alpha_p_rad * 4.0,
              k_rounding_rel * qs * 4.0);
  EXPECT_NEAR(out.moment_cg_body_Nm.z(), qs * 3.0 * in.alpha_y_rad * 4.0,
              k_rounding_rel * qs * 4.0);
  // The normal force opposes the cross flow (eq. 13).
  EXPECT_LT(out.force_body_N.z(), 0.0);
  EXPECT_LT(out.force_body_N.y(), 0.0);
  // A cp ahead of the cg destabilises.
  const AeroOutput unstable = RocketAero(rocket(14.0)).evaluate(in);
  EXPECT_GT(unstable.moment_cg_body_Nm.y(), 0.0);
  EXPECT_LT(unstable.moment_cg_body_Nm.z(), 0.0);
}

TEST(RocketAero, DampingOpposesRatesWithTheReducedRateScaling) {
  RocketAeroConfig c = rocket(10.0);  // cp at the cg: only the C terms remain
  c.normal_force_slope_per_rad = 0.0;
  c.c2_roll_damping = -0.1;
  c.c5_pitch_damping = -20.0;
  c.c7_yaw_damping = -20.0;
  const RocketAero aero(c);
  AeroInput in = condition({400.0, 0.0, 0.0});
  in.cg_body_m = Vec3(10.0, 0.0, 0.0);
  in.omega_rel_body_rad_s = Vec3(0.5, 0.1, -0.2);
  const Vec3 m = aero.evaluate(in).moment_cg_body_Nm;
  const double scale = in.qbar_pa * 3.0 * 2.0 * 2.0 / (2.0 * 400.0);  // qS D^2 / (2V)
  EXPECT_LT(m.x(), 0.0);
  EXPECT_LT(m.y(), 0.0);
  EXPECT_GT(m.z(), 0.0);  // r < 0: the damping moment is positive
  EXPECT_NEAR(m.x(), scale * -0.1 * 0.5, k_rounding_rel * scale);
  EXPECT_NEAR(m.y(), scale * -20.0 * 0.1, k_rounding_rel * scale * 20.0);
  EXPECT_NEAR(m.z(), scale * -20.0 * -0.2, k_rounding_rel * scale * 20.0);
}

TEST(RocketAero, StaticMomentCoefficientsScaleWithQSD) {
  RocketAeroConfig c = rocket(10.0);
  c.normal_force_slope_per_rad = 0.0;
  c.c1_roll_per_yaw_incidence_per_rad = 0.01;
  c.c4_pitch_per_pitch_incidence_per_rad = -0.5;
  c.c6_yaw_per_yaw_incidence_rate = -2.0;
  const RocketAero aero(c);
  AeroInput in = condition({400.0, 10.0, 20.0});
  in.cg_body_m = Vec3(10.0, 0.0, 0.0);
  in.alpha_y_dot_rad_s = 0.05;
  in.beta_dot_rad_s = 0.7;  // C6 multiplies the yaw-incidence rate of eq. 15, not beta_dot
  const AeroOutput out = aero.evaluate(in);
  const Vec3& m = out.moment_cg_body_Nm;
  const double qsd = in.qbar_pa * 3.0 * 2.0;
  const double c6_moment_per_rate = qsd * 2.0 / (2.0 * in.airspeed_m_s) * -2.0;  // qSD D/2V C6
  EXPECT_NEAR(m.x(), qsd * 0.01 * in.alpha_y_rad, k_rounding_rel * qsd);
  EXPECT_NEAR(m.y(), qsd * -0.5 * in.alpha_p_rad, k_rounding_rel * qsd);
  EXPECT_NEAR(m.z(), c6_moment_per_rate * 0.05, k_rounding_rel * qsd);
  // The moment is linear in the incidence rates, with the sensitivities the output states.
  EXPECT_NEAR(out.moment_per_alpha_y_dot_Nm_s.z(), c6_moment_per_rate, k_rounding_rel * qsd);
  EXPECT_TRUE(out.moment_per_alpha_dot_Nm_s.isZero());
  EXPECT_TRUE(out.moment_per_beta_dot_Nm_s.isZero());
  in.alpha_y_dot_rad_s = 0.0;
  EXPECT_NEAR(aero.evaluate(in).moment_cg_body_Nm.z() + out.moment_per_alpha_y_dot_Nm_s.z() * 0.05,
              m.z(), k_rounding_rel * qsd);
  EXPECT_TRUE(aero.uses_incidence_rates());
  c.c6_yaw_per_yaw_incidence_rate = 0.0;
  EXPECT_FALSE(RocketAero(c).uses_incidence_rates());
}

TEST(RocketAero, TabulatedCoefficientsReadTheirNamedVariables) {
  RocketAeroConfig c = rocket(5.0);
  // CA over Mach and total incidence (rad), CN_alpha over Mach, x_cp over Mach.
  c.axial_force =
      Coefficient(interp::Table2D("CA",
                                  {Axis{"mach", "", {0.5, 1.5, 3.0}, Extrapolation::clamp},
                                   Axis{"alpha_total", "rad", {0.0, 0.2}, Extrapolation::clamp}},
                                  {0.3, 0.4, 0.5, 0.7, 0.3, 0.5}, Method::linear));
  c.normal_force_slope_per_rad = Coefficient(interp::Table1D(
      "CNa", {Axis{"mach", "", {0.5, 3.0}, Extrapolation::clamp}}, {2.0, 4.5}, Method::linear));
  const RocketAero aero(c);
  AeroInput in = condition({500.0, 0.0, 0.0}, 0.5, 1.0);
  in.cg_body_m = Vec3(5.0, 0.0, 0.0);
  const double qs = in.qbar_pa * 3.0;
  // CA(1.0, 0) = midway between 0.3 and 0.5 = 0.4.
  EXPECT_NEAR(aero.evaluate(in).force_body_N.x(), -0.4 * qs, k_rounding_rel * qs);
  in = condition({500.0, 0.0, 50.0}, 0.5, 1.75);
  in.cg_body_m = Vec3(5.0, 0.0, 0.0);
  // CN_alpha(1.75) = 2 + 2.5 * 0.5 = 3.25.
  EXPECT_NEAR(aero.evaluate(in).force_body_N.z(), -3.25 * in.alpha_p_rad * in.qbar_pa * 3.0,
              k_rounding_rel * qs);
}

TEST(Coefficient, RejectsUnknownAxesAndNonSiUnits) {
  EXPECT_THROW(
      Coefficient(interp::Table1D("CD", {Axis{"reynolds", "", {0.0, 1.0}, Extrapolation::clamp}},
                                  {0.1, 0.2}, Method::linear)),
      InputError);
  try {
    Coefficient(interp::Table1D("CL", {Axis{"alpha", "deg", {0.0, 1.0}, Extrapolation::clamp}},
                                {0.1, 0.2}, Method::linear));
    FAIL() << "degrees accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "CL");
  }
  EXPECT_TRUE(Coefficient(0.2).is_constant());
}

BodyAxisAeroConfig body_axis(const char* name) {
  BodyAxisAeroConfig c;
  c.name = name;
  c.reference_area_m2 = 7.0;
  c.span_m = 3.0;
  c.chord_m = 3.0;
  return c;
}

TEST(BodyAxisAero, LiftIsNormalToTheAirspeedInTheXZPlane) {
  BodyAxisAeroConfig c = body_axis("lift");
  c.lift = 0.5;
  const BodyAxisAero aero(c);
  const Vec3 v_body(300.0, 0.0, 60.0);
  const AeroOutput out = aero.evaluate(condition(v_body));
  EXPECT_NEAR(out.force_body_N.dot(v_body.normalized()), 0.0,
              k_rounding_rel * out.force_body_N.norm());
  EXPECT_EQ(out.force_body_N.y(), 0.0);
  EXPECT_LT(out.force_body_N.z(), 0.0);  // positive alpha, positive lift: up (-z)
  EXPECT_NEAR(out.force_body_N.norm(), 0.5 * condition(v_body).qbar_pa * 7.0,
              k_rounding_rel * out.force_body_N.norm());
}

TEST(BodyAxisAero, DragOpposesTheAirspeedAndSideForceIsBodyY) {
  BodyAxisAeroConfig c = body_axis("drag");
  c.drag = 0.3;
  const Vec3 v_body(300.0, -40.0, 60.0);
  const AeroInput in = condition(v_body);
  const Vec3 f = BodyAxisAero(c).evaluate(in).force_body_N;
  const double qs = in.qbar_pa * 7.0;
  EXPECT_TRUE(f.isApprox(-0.3 * qs * v_body.normalized(), k_rounding_rel)) << f;
  c.drag = 0.0;
  c.side_force = -0.2;
  const Vec3 side = BodyAxisAero(c).evaluate(in).force_body_N;
  EXPECT_TRUE(side.isApprox(Vec3(0.0, -0.2 * qs, 0.0), k_rounding_rel)) << side;
}

TEST(BodyAxisAero, MomentTransferFromTheReferencePoint) {
  BodyAxisAeroConfig c = body_axis("transfer");
  c.lift = 0.5;
  c.moment_reference_body_m = Vec3(2.0, 0.0, 0.0);
  const AeroInput in = condition({300.0, 0.0, 0.0});  // alpha = 0: lift along -z
  const AeroOutput out = BodyAxisAero(c).evaluate(in);
  const double lift_N = 0.5 * in.qbar_pa * 7.0;
  // Lift L up at 2 m ahead of the cg: M_y = r_z F_x - r_x F_z = -2 (-L) = 2L, nose up.
  EXPECT_NEAR(out.moment_cg_body_Nm.y(), 2.0 * lift_N, k_rounding_rel * lift_N);
  EXPECT_NEAR(out.moment_cg_body_Nm.x(), 0.0, k_rounding_rel * lift_N);
  EXPECT_NEAR(out.moment_cg_body_Nm.z(), 0.0, k_rounding_rel * lift_N);
  // With the cg at the reference point the moment is the coefficient moment alone.
  AeroInput at_ref = in;
  at_ref.cg_body_m = c.moment_reference_body_m;
  c.pitch = -0.1;
  const AeroOutput coefficient_only = BodyAxisAero(c).evaluate(at_ref);
  EXPECT_NEAR(coefficient_only.moment_cg_body_Nm.y(), -0.1 * in.qbar_pa * 7.0 * 3.0,
              k_rounding_rel * lift_N);
}

TEST(BodyAxisAero, NescBrickDampingMoments) {
  // NESC check-case 3 brick (validation/PROVENANCE.md, brick_aero.dml): S = 0.22222 ft^2,
  // b = 1/3 ft, c = 2/3 ft, Clp = Cmq = Cnr = -1, CD = 0.01; rates 10, 20, 30 deg/s.
  const double ft = units::k_ft_m;
  BodyAxisAeroConfig c;
  c.name = "brick";
  c.reference_area_m2 = 0.22222 * ft * ft;
  c.span_m = ft / 3.0;
  c.chord_m = 2.0 * ft / 3.0;
  c.drag = 0.01;
  c.clp = -1.0;
  c.cmq = -1.0;
  c.cnr = -1.0;
  const BodyAxisAero brick(c);
  const double rho = 0.7;
  const double v_m_s = 50.0;
  AeroInput in = condition({0.0, 0.0, v_m_s}, rho, 0.15);  // falling flat: air from below
  const Vec3 pqr = Vec3(10.0, 20.0, 30.0) * constants::k_deg;
  in.omega_rel_body_rad_s = pqr;
  const AeroOutput out = brick.evaluate(in);
  // L = qS b Clp p b/(2V) = -rho V S b^2 p / 4, and likewise for M (chord) and N (span).
  const double s = c.reference_area_m2;
  const Vec3 expected(-rho * v_m_s * s * c.span_m * c.span_m * pqr.x() / 4.0,
                      -rho * v_m_s * s * c.chord_m * c.chord_m * pqr.y() / 4.0,
                      -rho * v_m_s * s * c.span_m * c.span_m * pqr.z() / 4.0);
  EXPECT_TRUE(out.moment_cg_body_Nm.isApprox(expected, k_rounding_rel)) << out.moment_cg_body_Nm;
  // Drag along -V = -z.
  EXPECT_NEAR(out.force_body_N.z(), -0.01 * in.qbar_pa * s, k_rounding_rel * in.qbar_pa * s);
}

TEST(BodyAxisAero, NescTwoStageTablesHaveStableSigns) {
  // Tables of nesc/models/two-stage_package/twostage_aero.dml (degrees converted to rad):
  // CY(beta) and Cm(alpha), Cn(beta) on their coarse moment grid; S = 7 m^2, b = c = 3 m.
  const double deg = constants::k_deg;
  BodyAxisAeroConfig c = body_axis("twostage");
  c.side_force = Coefficient(interp::Table1D(
      "CY",
      {Axis{"beta",
            "rad",
            {-10 * deg, -8 * deg, -6 * deg, -4 * deg, -2 * deg, 0.0, 2 * deg, 4 * deg, 6 * deg,
             8 * deg, 10 * deg},
            Extrapolation::clamp}},
      {1.6, 1.0, 0.73, 0.49, 0.24, 0.0, -0.24, -0.49, -0.73, -1.0, -1.6}, Method::linear));
  c.pitch = Coefficient(interp::Table1D(
      "Cm", {Axis{"alpha", "rad", {-20 * deg, 0.0, 20 * deg}, Extrapolation::clamp}},
      {0.6, 0.0, -0.6}, Method::linear));
  c.yaw = Coefficient(
      interp::Table1D("Cn", {Axis{"beta", "rad", {-20 * deg, 0.0, 20 * deg}, Extrapolation::clamp}},
                      {-0.6, 0.0, 0.6}, Method::linear));
  const BodyAxisAero aero(c);
  // Nose up and the wind in the right ear (v > 0).
  const AeroInput in = condition({300.0, 10.0, 15.0});
  const AeroOutput out = aero.evaluate(in);
  EXPECT_LT(out.force_body_N.y(), 0.0);       // side force pushes back against the cross flow
  EXPECT_LT(out.moment_cg_body_Nm.y(), 0.0);  // pitch-down restores alpha > 0
  EXPECT_GT(out.moment_cg_body_Nm.z(), 0.0);  // nose right, into the wind, restores beta > 0
  const double qs = in.qbar_pa * 7.0;
  EXPECT_NEAR(out.moment_cg_body_Nm.y(), qs * 3.0 * -0.6 * in.alpha_rad / (20 * deg),
              k_rounding_rel * qs);
}

TEST(AeroModel, ZeroAirspeedGivesZeroAndNanIsAnError) {
  BodyAxisAeroConfig c = body_axis("still");
  c.drag = 0.3;
  c.clp = -1.0;
  const BodyAxisAero aero(c);
  AeroInput in;
  in.omega_rel_body_rad_s = Vec3(1.0, 1.0, 1.0);
  const AeroOutput out = aero.evaluate(in);
  EXPECT_TRUE(out.force_body_N.isZero());
  EXPECT_TRUE(out.moment_cg_body_Nm.isZero());
  // In vacuum (qbar = 0) the Mach number is undefined (NaN): no air, no force, no error.
  in.mach = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(aero.evaluate(in).force_body_N.isZero());
  // With air, a NaN flight condition is an error.
  in.airspeed_m_s = 100.0;
  in.qbar_pa = 500.0;
  EXPECT_THROW((void)aero.evaluate(in), NumericalError);
  in.mach = 0.3;
  in.qbar_pa = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((void)aero.evaluate(in), NumericalError);
  c.span_m = 0.0;
  EXPECT_THROW(BodyAxisAero{c}, InputError);
}

}  // namespace
}  // namespace simspace::vehicle
