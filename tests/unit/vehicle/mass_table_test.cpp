// Stages whose cg and inertia are tables against propellant consumed (StageMassTable), and the
// general parallel-axis rate formula that serves them and the rigid-part stages alike.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "rate_check.hpp"
#include "simspace/core/error.hpp"
#include "simspace/vehicle/attached_mass_model.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::vehicle {
namespace {

// Sums of a few products of O(1e5) masses and O(10) m arms: rounding ~1e-16 relative each.
constexpr double k_rounding_rel = 1e-12;

interp::Table1D column(const std::string& name, std::vector<double> consumed_kg,
                       std::vector<double> values, interp::Method method) {
  return interp::Table1D(
      name, {interp::Axis{"consumed", "kg", std::move(consumed_kg), interp::Extrapolation::clamp}},
      std::move(values), method);
}

/// A table over 0..capacity_kg with a cg moving off-axis and a full tensor: every column of
/// the rate formula is exercised. Quadratic values on lagrange2: smooth rates inside.
StageMassTable full_table(double capacity_kg, interp::Method method = interp::Method::lagrange2) {
  const std::vector<double> c = {0.0, 0.5 * capacity_kg, capacity_kg};
  const auto col = [&](const char* name, double a, double b, double d) {
    return column(name, c, {a, b, d}, method);
  };
  return StageMassTable{col("cg_x", 4.0, 5.0, 7.0),         col("cg_y", 0.0, 0.05, 0.2),
                        col("cg_z", 0.1, 0.0, -0.1),        col("ixx", 3.0e4, 2.0e4, 1.2e4),
                        col("iyy", 9.0e5, 6.0e5, 4.0e5),    col("izz", 9.2e5, 6.1e5, 4.1e5),
                        col("ixy", -1.0e3, -500.0, -200.0), col("ixz", 400.0, 300.0, 0.0),
                        col("iyz", 50.0, 40.0, 10.0)};
}

LiquidMotorConfig engine(const std::string& name) {
  LiquidMotorConfig c;
  c.name = name;
  c.vacuum_thrust_N = 2.0e6;
  c.vacuum_isp_s = 300.0;
  return c;
}

/// A tabulated lower stage, a rigid-part upper stage and a payload.
VehicleConfig tabulated_launcher() {
  VehicleConfig v;
  StageConfig lower{"lower",
                    {2.0e4, Vec3::Zero(), Mat3::Zero()},
                    {1.0e5, Vec3::Zero(), Mat3::Zero()},
                    {engine("lower_engine")}};
  lower.mass_table = full_table(1.0e5);
  v.stages.push_back(std::move(lower));
  v.stages.push_back({"upper",
                      {3.0e3, Vec3(20.0, 0.0, 0.0), Vec3(3.0e3, 2.0e4, 2.0e4).asDiagonal()},
                      {2.0e4, Vec3(18.0, 0.0, 0.0), Vec3(1.5e4, 6.0e4, 6.0e4).asDiagonal()},
                      {engine("upper_engine")}});
  v.items.push_back({"payload", {1.0e3, Vec3(24.0, 0.0, 0.0), Vec3(500, 800, 800).asDiagonal()}});
  return v;
}

TEST(StageMassTable, MassIsDryPlusLeftAndCgAndInertiaFollowTheTable) {
  const Vehicle v(tabulated_launcher());
  AttachedSet lower_only;
  lower_only.set_stage(0, true);
  const std::array<double, 2> left = {0.5e5, 2.0e4};  // half consumed: the middle breakpoint
  const MassProperties mp = v.mass_properties(left, lower_only);
  EXPECT_DOUBLE_EQ(mp.mass_kg, 2.0e4 + 0.5e5);
  EXPECT_NEAR(mp.cg_body_m.x(), 5.0, k_rounding_rel * 10.0);
  EXPECT_NEAR(mp.cg_body_m.y(), 0.05, k_rounding_rel * 10.0);
  EXPECT_NEAR(mp.inertia_cg_body_kg_m2(1, 1), 6.0e5, k_rounding_rel * 6.0e5);
  EXPECT_NEAR(mp.inertia_cg_body_kg_m2(0, 1), -500.0, k_rounding_rel * 6.0e5);
  EXPECT_NEAR(mp.inertia_cg_body_kg_m2(1, 0), -500.0, k_rounding_rel * 6.0e5);
  // Overshoot past empty holds the empty state (clamp) and the dry mass.
  const std::array<double, 2> overshoot = {-3.0, 2.0e4};
  const MassProperties empty = v.mass_properties(overshoot, lower_only);
  EXPECT_DOUBLE_EQ(empty.mass_kg, 2.0e4);
  EXPECT_NEAR(empty.cg_body_m.x(), 7.0, k_rounding_rel * 10.0);
}

TEST(StageMassTable, RatesMatchCentralDifferencesOfTheMassProperties) {
  // The table is quadratic in consumed (lagrange2), the composition rational: a central
  // difference over h = 0.1 s has an O(h^2) error ~ (h mdot / m)^2 ~ 1e-7 relative, rounding
  // eps I / (h dI/dt) ~ 1e-12.
  constexpr double k_fd_rel_tol = 1e-6;
  const Vehicle v(tabulated_launcher());
  const std::array<double, 2> left = {0.37e5, 1.5e4};
  const std::array<double, 2> rate = {-700.0, -90.0};  // both burning: mixed part kinds
  const AttachedSet attached = v.all_attached();
  const MassPropertiesRate r = testing::expect_rates_match_differences(
      v, left, rate, attached, -790.0, k_rounding_rel, k_fd_rel_tol);
  // The off-diagonal terms take part: a formula that dropped the table's cg motion would not
  // reproduce them.
  EXPECT_GT(std::abs(r.inertia_rate_body_kg_m2_s(0, 1)), 1.0);
}

TEST(StageMassTable, TheCgTermsOfTheRateCancelAboutTheAssemblyCg) {
  // Two point masses moving apart symmetrically about a fixed cg: I' = sum m (2 d.d' E - ...)
  // with d' = c' (C' = 0) gives 2 m_total |d| |d'| (E - e e^T) for e along the separation.
  MassProperties a{1.0, Vec3(1.0, 0.0, 0.0), Mat3::Zero()};
  MassProperties b{1.0, Vec3(-1.0, 0.0, 0.0), Mat3::Zero()};
  const Vec3 cg = Vec3::Zero();
  const Mat3 rate = inertia_rate_contribution(a, 0.0, Vec3(0.5, 0.0, 0.0), Mat3::Zero(), cg) +
                    inertia_rate_contribution(b, 0.0, Vec3(-0.5, 0.0, 0.0), Mat3::Zero(), cg);
  // I_yy = I_zz = 2 x^2: rate 4 x x' = 2 with x = 1, x' = 0.5; I_xx stays 0.
  EXPECT_NEAR(rate(1, 1), 2.0, k_rounding_rel);
  EXPECT_NEAR(rate(2, 2), 2.0, k_rounding_rel);
  EXPECT_NEAR(rate(0, 0), 0.0, k_rounding_rel);
}

TEST(StageMassTable, RejectsTablesNotCoveringTheTankAndIgnoredRigidData) {
  {
    VehicleConfig v = tabulated_launcher();
    v.stages[0].mass_table = full_table(0.9e5);  // stops 10 t short of the capacity
    try {
      (void)Vehicle(v);
      FAIL() << "short table accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key, "lower");
      EXPECT_NE(e.message().find("must cover 0 .. 100000"), std::string::npos) << e.message();
    }
  }
  {
    VehicleConfig v = tabulated_launcher();
    v.stages[0].dry.cg_body_m = Vec3(3.0, 0.0, 0.0);  // would be silently ignored
    EXPECT_THROW((void)Vehicle(v), InputError);
  }
  {
    VehicleConfig v = tabulated_launcher();
    // Negative I_yy at full: not a physical tensor.
    StageMassTable t = full_table(1.0e5);
    t.iyy_kg_m2 =
        column("iyy", {0.0, 0.5e5, 1.0e5}, {-9.0e5, 6.0e5, 4.0e5}, interp::Method::lagrange2);
    v.stages[0].mass_table = t;
    EXPECT_THROW((void)Vehicle(v), InputError);
  }
}

}  // namespace
}  // namespace simspace::vehicle

namespace simspace::vehicle {
namespace {

/// The tabulated launcher with an off-axis strap-on whose propellant body has a full tensor.
VehicleConfig launcher_with_strap_on() {
  VehicleConfig v = tabulated_launcher();
  Mat3 prop_inertia;
  prop_inertia << 2.0e3, -150.0, 40.0, -150.0, 3.0e4, 75.0, 40.0, 75.0, 3.1e4;
  v.stages.push_back({"strap_on",
                      {1.2e3, Vec3(6.0, 1.1, -0.4), Vec3(400.0, 5.0e3, 5.0e3).asDiagonal()},
                      {1.0e4, Vec3(5.5, 1.1, -0.4), prop_inertia},
                      {engine("strap_on_engine")}});
  return v;
}

TEST(AttachedMassModel, MatchesThePartByPartSumsAndTheirRates) {
  // Every configuration of the strap-on launcher (all attached, strap-on gone, the table
  // stage gone), tanks full, part-burnt, empty and overshot, flowing or not: the linear
  // precomputation gives the reference sums of Vehicle to rounding.
  const Vehicle v(launcher_with_strap_on());
  AttachedSet no_strap_on = v.all_attached();
  no_strap_on.set_stage(2, false);
  AttachedSet upper_only = v.all_attached();
  upper_only.set_stage(0, false);
  const std::vector<std::array<double, 3>> lefts = {
      {1.0e5, 2.0e4, 1.0e4}, {3.3e4, 1.7e4, 2.5e3}, {0.0, 2.0e4, 0.0}, {-2.0, 5.0, -1.0}};
  const std::array<double, 3> flow = {-400.0, -60.0, -35.0};
  for (const AttachedSet& attached : {v.all_attached(), no_strap_on, upper_only}) {
    const AttachedMassModel model(v, attached);
    for (const auto& left : lefts) {
      const MassProperties ref = v.mass_properties(left, attached);
      const MassProperties got = model.mass_properties(left);
      const double inertia_scale = ref.inertia_cg_body_kg_m2.norm();
      EXPECT_NEAR(got.mass_kg, ref.mass_kg, k_rounding_rel * ref.mass_kg);
      EXPECT_LT((got.cg_body_m - ref.cg_body_m).norm(), k_rounding_rel * 30.0);
      EXPECT_LT((got.inertia_cg_body_kg_m2 - ref.inertia_cg_body_kg_m2).norm(),
                k_rounding_rel * inertia_scale);
      const MassPropertiesRate ref_rate =
          v.mass_properties_rate(left, flow, attached, ref.mass_kg, ref.cg_body_m);
      const MassPropertiesRate rate = model.rate(left, flow, ref.mass_kg, ref.cg_body_m);
      EXPECT_NEAR(rate.mass_rate_kg_s, ref_rate.mass_rate_kg_s, 1e-9);
      EXPECT_LT((rate.cg_rate_body_m_s - ref_rate.cg_rate_body_m_s).norm(), 1e-12);
      // J' - M' P(C) cancels terms of ~mdot |C|^2 ~ 1e5 kg m^2/s: rounding is relative to them.
      EXPECT_LT((rate.inertia_rate_body_kg_m2_s - ref_rate.inertia_rate_body_kg_m2_s).norm(),
                k_rounding_rel * 1e6)
          << ref_rate.inertia_rate_body_kg_m2_s;
    }
  }
}

}  // namespace
}  // namespace simspace::vehicle
