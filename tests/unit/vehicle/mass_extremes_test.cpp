// The worst mass properties of a configuration over its tank loads (mass_extremes.hpp): the
// least mass with the tanks empty, and the most nearly singular inertia tensor at a corner of
// the loads, which a fine grid of loads does not beat (the least principal moment is concave in
// the loads).

#include "simspace/vehicle/mass_extremes.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <string>
#include <vector>

namespace simspace::vehicle {
namespace {

MassProperties point(double mass_kg, const Vec3& cg_m, const Vec3& inertia_diag = Vec3::Zero()) {
  return MassProperties{mass_kg, cg_m, inertia_diag.asDiagonal()};
}

/// A stage with a liquid engine drawing on its own tank (a tank needs a motor).
StageConfig stage(const std::string& name, const MassProperties& dry,
                  const MassProperties& propellant) {
  StageConfig s;
  s.name = name;
  s.dry = dry;
  s.propellant = propellant;
  LiquidMotorConfig m;
  m.name = fmt::format("{}_engine", name);
  m.vacuum_thrust_N = 1000.0;
  m.vacuum_isp_s = 300.0;
  s.motors.emplace_back(m);
  return s;
}

/// Least over largest principal moment of the configuration at `left_kg`.
double conditioning(const Vehicle& v, const std::vector<double>& left_kg) {
  const Mat3 i = v.mass_properties(left_kg, v.all_attached()).inertia_cg_body_kg_m2;
  const Vec3 p = Eigen::SelfAdjointEigenSolver<Mat3>(i, Eigen::EigenvaluesOnly).eigenvalues();
  return p(0) / p(2);
}

TEST(MassExtremes, PartsWithTheirOwnInertiaPassAtOnce) {
  VehicleConfig c;
  c.stages.push_back(stage("s1", point(100.0, Vec3(1, 0, 0), Vec3(10, 60, 60)),
                           point(50.0, Vec3(1, 0, 0), Vec3(5, 30, 30))));
  c.items.push_back(ItemConfig{"fairing", point(5.0, Vec3(3, 0, 0))});
  const Vehicle v(c);
  const MassExtremes x = mass_extremes(v, v.all_attached());
  EXPECT_DOUBLE_EQ(x.least_mass_kg, 105.0);  // tank empty
  EXPECT_TRUE(x.every_corner);
  EXPECT_TRUE(is_invertible_inertia(x.principal_kg_m2));
}

TEST(MassExtremes, PointMassesOnTheAxisAreSingularAtEveryLoad) {
  VehicleConfig c;
  c.stages.push_back(stage("s1", point(100.0, Vec3(1, 0, 0)), point(50.0, Vec3(2, 0, 0))));
  c.stages.push_back(stage("s2", point(20.0, Vec3(4, 0, 0)), point(10.0, Vec3(5, 0, 0))));
  const Vehicle v(c);
  const MassExtremes x = mass_extremes(v, v.all_attached());
  EXPECT_NEAR(x.principal_kg_m2(0), 0.0, 1e-9);  // no moment about the axis
  EXPECT_FALSE(is_invertible_inertia(x.principal_kg_m2));
  ASSERT_EQ(x.left_kg.size(), 2u);
}

TEST(MassExtremes, TheWorstCornerIsNotBeatenByAnyLoadBetween) {
  // Point masses off the axis: the tensor is positive definite only through the parallel-axis
  // terms, and how well it is conditioned depends on the loads.
  VehicleConfig c;
  c.stages.push_back(stage("s1", point(10.0, Vec3(1, 0, 0)), point(20.0, Vec3(2, 0.5, 0))));
  c.stages.push_back(stage("s2", point(5.0, Vec3(0, 1, 0)), point(15.0, Vec3(-1, 0, 0.7))));
  c.items.push_back(ItemConfig{"ballast", point(3.0, Vec3(0, 0, -1))});
  const Vehicle v(c);
  const MassExtremes x = mass_extremes(v, v.all_attached());
  const double worst = conditioning(v, x.left_kg);
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) {
      const std::vector<double> left{20.0 * i / 20.0, 15.0 * j / 20.0};
      EXPECT_GE(conditioning(v, left), worst - 1e-12) << i << ", " << j;
    }
  }
  EXPECT_DOUBLE_EQ(x.least_mass_kg, 18.0);
}

TEST(MassExtremes, ADetachedStageAndItsTankAreLeftOut) {
  VehicleConfig c;
  c.stages.push_back(
      stage("s1", point(100.0, Vec3(1, 0, 0), Vec3(10, 60, 60)), point(50.0, Vec3(1, 0, 0))));
  c.stages.push_back(stage("s2", point(0.0, Vec3(4, 0, 0)), point(10.0, Vec3(4, 0, 0))));
  const Vehicle v(c);
  AttachedSet upper = v.all_attached();
  upper.set_stage(0, false);
  const MassExtremes x = mass_extremes(v, upper);
  EXPECT_EQ(x.least_mass_kg, 0.0);  // s2 has no structure: empty, nothing is left
  EXPECT_FALSE(is_invertible_inertia(x.principal_kg_m2));
}

TEST(MassExtremes, ManyTanksAreSearchedAlongTheEdgesOnly) {
  VehicleConfig c;
  for (int k = 0; k < 13; ++k) {  // 2^13 corners > k_max_mass_corners
    c.stages.push_back(
        stage(fmt::format("s{}", k), point(1.0, Vec3(k, 0, 0)), point(1.0, Vec3(k, 0, 0))));
  }
  const Vehicle v(c);
  const MassExtremes x = mass_extremes(v, v.all_attached());
  EXPECT_FALSE(x.every_corner);
  EXPECT_FALSE(is_invertible_inertia(x.principal_kg_m2));  // all on the axis
  EXPECT_DOUBLE_EQ(x.least_mass_kg, 13.0);
}

}  // namespace
}  // namespace simspace::vehicle
