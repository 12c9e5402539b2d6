/// JetDampingBlock: the exhaust's Coriolis force F_J = -2 mdot w x r_e and the angular momentum
/// it carries away, M_J = -mdot r_e x (w x r_e) (paper eq. 26), with the exit r_e taken from
/// the centre of mass; zeros in a phase with jet damping off.

#include "simspace/dynamics/jet_damping_block.hpp"

#include <gtest/gtest.h>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;

// Products of O(100) numbers: a few roundings.
constexpr double k_tol = 1e-12;

constexpr double k_mdot_kg_s = 20.0;
const Vec3 k_omega(0.3, 0.1, -0.2);  // (p, q, r) [rad/s]

FlightWorkspace burning_at(const Vec3& jet_exit_m, const Vec3& cg_m) {
  FlightWorkspace f;
  f.set(f.v().mass_flow, k_mdot_kg_s);
  f.set(f.v().jet_exit_body, jet_exit_m);
  f.set(f.v().cg_body, cg_m);
  f.set(f.v().omega_body, k_omega);
  return f;
}

TEST(JetDampingBlock, ReadsFlowExitCgAndRateAndWritesForceAndMoment) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(JetDampingBlock(v, true), "jet_damping",
                    {v.mass_flow, v.jet_exit_body, v.cg_body, v.omega_body},
                    {v.jet_force_body, v.jet_moment_body});
}

TEST(JetDampingBlock, OnAxisExitDampsPitchAndYawOnly) {
  // Exit 3 m aft of the reference point, cg 5 m forward of it: on the axis, l = 8 m aft.
  FlightWorkspace f = burning_at(Vec3(-3.0, 0.0, 0.0), Vec3(5.0, 0.0, 0.0));
  f.evaluate(JetDampingBlock(f.v(), true));
  // The roll rate p carries no momentum out of an exit on the axis.
  const double l = 8.0, q = k_omega.y(), r = k_omega.z();
  // M_J = -mdot l^2 (0, q, r): the paper's -mdot C_g^2 q_i.
  expect_near(f.vec3(f.v().jet_moment_body),
              Vec3(0.0, -k_mdot_kg_s * l * l * q, -k_mdot_kg_s * l * l * r), k_tol, "moment");
  // w x r_e = (p, q, r) x (-l, 0, 0) = (0, -r l, q l); F_J = -2 mdot (0, -r l, q l).
  expect_near(f.vec3(f.v().jet_force_body),
              Vec3(0.0, 2.0 * k_mdot_kg_s * r * l, -2.0 * k_mdot_kg_s * q * l), k_tol, "force");
}

TEST(JetDampingBlock, OffAxisExitByTheTripleProduct) {
  // r_e = exit - cg = (-6, 0.5, -0.25); r_e x (w x r_e) = |r_e|^2 w - (r_e . w) r_e.
  FlightWorkspace f = burning_at(Vec3(-4.0, 0.5, -0.25), Vec3(2.0, 0.0, 0.0));
  f.evaluate(JetDampingBlock(f.v(), true));
  const Vec3 r_e(-6.0, 0.5, -0.25);
  const double r_e2 = 36.0 + 0.25 + 0.0625;
  const double r_e_dot_w = -6.0 * 0.3 + 0.5 * 0.1 + -0.25 * -0.2;
  expect_near(f.vec3(f.v().jet_moment_body), -k_mdot_kg_s * (r_e2 * k_omega - r_e_dot_w * r_e),
              k_tol, "moment");
  expect_near(f.vec3(f.v().jet_force_body), -2.0 * k_mdot_kg_s * testing::cross(k_omega, r_e),
              k_tol, "force");
}

TEST(JetDampingBlock, DisabledWritesZerosWhileBurning) {
  FlightWorkspace f = burning_at(Vec3(-3.0, 0.0, 0.0), Vec3(5.0, 0.0, 0.0));
  f.evaluate(JetDampingBlock(f.v(), false));
  expect_near(f.vec3(f.v().jet_force_body), Vec3::Zero(), 0.0, "force");
  expect_near(f.vec3(f.v().jet_moment_body), Vec3::Zero(), 0.0, "moment");
}

}  // namespace
}  // namespace simspace::dynamics
