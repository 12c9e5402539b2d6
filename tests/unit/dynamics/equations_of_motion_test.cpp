/// TranslationalMotion and RotationalMotion: the equations of motion summing exactly their
/// lists of forces and moments. Translation: d_r = v, d_v = C_eci_body (sum F) / m + g,
/// d_propellant = -rate. Rotation (rigid_body.hpp): I w' = M - w x (I w) - I' w, written out for
/// a diagonal inertia as Euler's equations, and dq/dt = -1/2 (0, w) * q (Hamilton product).

#include "simspace/dynamics/equations_of_motion.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::expect_near;
using testing::FlightWorkspace;
using testing::rows;

// Sums and quotients of O(1e5) numbers: a few roundings, relative to ~50.
constexpr double k_accel_tol_m_s2 = 1e-12;
// Euler's equations: products of O(100) numbers divided by O(100).
constexpr double k_angular_accel_tol_rad_s2 = 1e-14;

/// C_body_eci with body x along ECI z, y along ECI y, z along -ECI x.
const Mat3 k_body_from_eci = rows({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0});

TEST(TranslationalMotion, ReadsTheStateMassGravityAndItsForces) {
  FlightWorkspace f(2);
  const FlightVariables& v = f.v();
  f.expect_declares(TranslationalMotion(v, {v.thrust_force_body, v.aero_force_body}),
                    "translational_motion",
                    {v.v_eci, v.dcm_body_from_eci, v.mass, v.gravity_eci, v.propellant_rate,
                     v.thrust_force_body, v.aero_force_body},
                    {v.d_r, v.d_v, v.d_propellant});
}

TEST(TranslationalMotion, SumsItsForcesOnlyAndDrainsEveryTank) {
  FlightWorkspace f(2);
  const FlightVariables& v = f.v();
  f.set(v.v_eci, Vec3(100.0, 7400.0, -20.0));
  f.set(v.dcm_body_from_eci, k_body_from_eci);
  f.set(v.mass, 2000.0);
  f.set(v.gravity_eci, Vec3(-9.0, 0.5, 1.0));
  f.set(v.propellant_rate, {30.0, 0.5});
  f.set(v.thrust_force_body, Vec3(1.0e5, 200.0, -300.0));
  f.set(v.aero_force_body, Vec3(-2.0e3, 50.0, 100.0));
  f.set(v.control_force_body, Vec3(1.0e9, 1.0e9, 1.0e9));  // not in the list: ignored
  f.evaluate(TranslationalMotion(v, {v.thrust_force_body, v.aero_force_body}));
  expect_near(f.vec3(v.d_r), Vec3(100.0, 7400.0, -20.0), 0.0, "d_r");
  // Sum F_body = (98000, 250, -200); in ECI, with the rows of C the body axes:
  // Fx (0, 0, 1) + Fy (0, 1, 0) + Fz (-1, 0, 0) = (200, 250, 98000). Over 2000 kg, plus g.
  expect_near(f.vec3(v.d_v),
              Vec3(200.0 / 2000.0 - 9.0, 250.0 / 2000.0 + 0.5, 98000.0 / 2000.0 + 1.0),
              k_accel_tol_m_s2, "d_v");
  EXPECT_EQ(f.values(v.d_propellant), (std::vector<double>{-30.0, -0.5}));
}

// A diagonal inertia diag(A, B, C) and its rate, a body rate (p, q, r) and two moments.
constexpr double k_a = 100.0, k_b = 400.0, k_c = 500.0;
constexpr double k_da = -2.0, k_db = -8.0, k_dc = -10.0;
constexpr double k_p = 0.5, k_q = -0.2, k_r = 0.3;
const Vec3 k_moment_1(10.0, -20.0, 5.0), k_moment_2(1.0, 2.0, -3.0);

FlightWorkspace spinning_body() {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.q_body_from_eci, {0.9, 0.1, -0.3, 0.2});
  f.set(v.omega_body, Vec3(k_p, k_q, k_r));
  f.set(v.inertia_body, Mat3(Vec3(k_a, k_b, k_c).asDiagonal()));
  f.set(v.inertia_rate_body, Mat3(Vec3(k_da, k_db, k_dc).asDiagonal()));
  f.set(v.thrust_moment_body, k_moment_1);
  f.set(v.aero_moment_body, k_moment_2);
  f.set(v.control_moment_body, Vec3(1.0e6, 1.0e6, 1.0e6));  // not in the list: ignored
  return f;
}

TEST(RotationalMotion, ReadsTheInertiaRateOnlyWithItsTerm) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  const std::vector<VarId> moments = {v.thrust_moment_body, v.aero_moment_body};
  f.expect_declares(
      RotationalMotion(v, moments, false), "rotational_motion",
      {v.q_body_from_eci, v.omega_body, v.inertia_body, v.thrust_moment_body, v.aero_moment_body},
      {v.d_q, v.d_omega});
  f.expect_declares(RotationalMotion(v, moments, true), "rotational_motion",
                    {v.q_body_from_eci, v.omega_body, v.inertia_body, v.inertia_rate_body,
                     v.thrust_moment_body, v.aero_moment_body},
                    {v.d_q, v.d_omega});
}

TEST(RotationalMotion, EulersEquationsWithAndWithoutTheInertiaRateTerm) {
  const Vec3 m = k_moment_1 + k_moment_2;
  for (const bool inertia_rate_term : {false, true}) {
    FlightWorkspace f = spinning_body();
    const FlightVariables& v = f.v();
    f.evaluate(RotationalMotion(v, {v.thrust_moment_body, v.aero_moment_body}, inertia_rate_term));
    // w x (I w) = ((C - B) q r, (A - C) r p, (B - A) p q); I' w = (A' p, B' q, C' r).
    const double use = inertia_rate_term ? 1.0 : 0.0;
    const Vec3 expected((m.x() - (k_c - k_b) * k_q * k_r - use * k_da * k_p) / k_a,
                        (m.y() - (k_a - k_c) * k_r * k_p - use * k_db * k_q) / k_b,
                        (m.z() - (k_b - k_a) * k_p * k_q - use * k_dc * k_r) / k_c);
    expect_near(f.vec3(v.d_omega), expected, k_angular_accel_tol_rad_s2,
                inertia_rate_term ? "with I' w" : "without I' w");
  }
}

TEST(RotationalMotion, QuaternionRateIsMinusHalfTheRateTimesTheQuaternion) {
  FlightWorkspace f = spinning_body();
  const FlightVariables& v = f.v();
  f.evaluate(RotationalMotion(v, {v.thrust_moment_body}, false));
  // (0, w) * (q0, u) = (-w . u, q0 w + w x u); dq/dt is -1/2 of it.
  const double q0 = 0.9;
  const Vec3 u(0.1, -0.3, 0.2), w(k_p, k_q, k_r);
  const Vec3 vector_part = -0.5 * (q0 * w + testing::cross(w, u));
  const double scalar_part = 0.5 * (w.x() * u.x() + w.y() * u.y() + w.z() * u.z());
  const std::vector<double> dq = f.values(v.d_q);
  constexpr double k_quat_rate_tol = 1e-16;
  EXPECT_NEAR(dq[0], scalar_part, k_quat_rate_tol);
  EXPECT_NEAR(dq[1], vector_part.x(), k_quat_rate_tol);
  EXPECT_NEAR(dq[2], vector_part.y(), k_quat_rate_tol);
  EXPECT_NEAR(dq[3], vector_part.z(), k_quat_rate_tol);
}

}  // namespace
}  // namespace simspace::dynamics
