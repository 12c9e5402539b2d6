/// Incidence rates (eq. 15) against the central difference of the incidence angles along a
/// trajectory known in closed form: constant inertial acceleration, a body turning at a
/// constant rate, a rotating spherical earth and a wind fixed in the local NED frame (which
/// turns with the earth and with the motion over it).

#include <gtest/gtest.h>

#include <cmath>

#include "simspace/dynamics/air_data.hpp"
#include "simspace/dynamics/incidence_rates.hpp"
#include "simspace/dynamics/rigid_body.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/math/geodetic.hpp"

namespace simspace::dynamics {
namespace {

constexpr double k_earth_rate = 7.292115e-5;
const math::Ellipsoid k_sphere = math::Ellipsoid::sphere(6378137.0);
const Vec3 k_r0(6378137.0 + 30e3, 2.0e5, 1.5e6);
const Vec3 k_v0(-300.0, 1200.0, 900.0);
const Vec3 k_accel(-20.0, 15.0, 30.0);
const Vec3 k_omega_body(0.05, -0.12, 0.08);
const Vec3 k_wind_ned(25.0, -10.0, 0.0);
const Mat3 k_c0 = Eigen::AngleAxisd(0.7, Vec3(0.2, 0.9, -0.3).normalized()).toRotationMatrix();

/// The kinematic state at time t (ECI is ECEF at t = 0).
IncidenceRateInput state_at(double t) {
  IncidenceRateInput in;
  in.r_eci_m = k_r0 + k_v0 * t + 0.5 * k_accel * t * t;
  in.v_eci_m_s = k_v0 + k_accel * t;
  in.accel_eci_m_s2 = k_accel;
  const double angle = k_omega_body.norm() * t;
  // d(C_body_eci)/dt = -[w]x C_body_eci for a constant body rate w.
  in.dcm_body_from_eci =
      Eigen::AngleAxisd(-angle, k_omega_body.normalized()).toRotationMatrix() * k_c0;
  in.omega_body_rad_s = k_omega_body;
  const Mat3 c_ecef_eci = math::dcm_ecef_from_eci(k_earth_rate * t);
  const math::Geodetic g = math::geodetic_from_ecef(c_ecef_eci * in.r_eci_m, k_sphere);
  in.dcm_ned_from_eci = math::dcm_ned_from_ecef(g.lat_rad, g.lon_rad) * c_ecef_eci;
  in.wind_ned_m_s = k_wind_ned;
  in.earth_rate_rad_s = k_earth_rate;
  return in;
}

Incidence angles_at(double t) {
  const IncidenceRateInput in = state_at(t);
  const Vec3 v_air_eci = earth_relative_velocity_eci(in.r_eci_m, in.v_eci_m_s, k_earth_rate) -
                         in.dcm_ned_from_eci.transpose() * in.wind_ned_m_s;
  return incidence(in.dcm_body_from_eci * v_air_eci);
}

TEST(IncidenceRates, MatchTheCentralDifferenceOfTheAnglesAlongAClosedFormPath) {
  constexpr double k_h_s = 1e-3;
  // Central difference: truncation ~ h^2 |angle'''| / 6 (~1e-8 here) plus rounding of the
  // angles (1e-16 / h).
  constexpr double k_rate_tol_rad_s = 2e-7;
  for (double t : {0.0, 3.0, 11.0}) {
    const IncidenceRates rates = incidence_rates(state_at(t));
    const Incidence a = angles_at(t + k_h_s), b = angles_at(t - k_h_s);
    EXPECT_NEAR(rates.alpha_p_dot_rad_s, (a.alpha_p_rad - b.alpha_p_rad) / (2 * k_h_s),
                k_rate_tol_rad_s);
    EXPECT_NEAR(rates.alpha_y_dot_rad_s, (a.alpha_y_rad - b.alpha_y_rad) / (2 * k_h_s),
                k_rate_tol_rad_s);
    EXPECT_NEAR(rates.beta_dot_rad_s, (a.beta_rad - b.beta_rad) / (2 * k_h_s),
                k_rate_tol_rad_s);
    // The rates are not trivially small here: every term of the rate matters.
    EXPECT_GT(std::abs(rates.alpha_y_dot_rad_s), 0.05);
  }
}

TEST(RigidBody, JetDampingForceAndMomentByHand) {
  // Exit 5 m aft on the axis, pitch rate 0.1 rad/s, 20 kg/s: F_J = -2 mdot w x r_e =
  // (0, 0, -20 N); M_J = -mdot r_e x (w x r_e) = (0, -mdot l^2 q, 0) = (0, -50 N m, 0).
  const Vec3 r_exit(-5.0, 0.0, 0.0), omega(0.0, 0.1, 0.0);
  const Vec3 f = jet_damping_force(20.0, r_exit, omega);
  const Vec3 m = jet_damping_moment(20.0, r_exit, omega);
  constexpr double k_tol = 1e-12;
  EXPECT_NEAR(f.x(), 0.0, k_tol);
  EXPECT_NEAR(f.y(), 0.0, k_tol);
  EXPECT_NEAR(f.z(), -20.0, k_tol);
  EXPECT_NEAR(m.x(), 0.0, k_tol);
  EXPECT_NEAR(m.y(), -50.0, k_tol);
  EXPECT_NEAR(m.z(), 0.0, k_tol);
}

TEST(RigidBody, SymmetricSolveMatchesAPivotedLu) {
  // A full inertia tensor (products of inertia, a 1:20 spread of moments) and a nearly
  // axisymmetric slender one; the reference is Eigen's fully pivoted LU.
  Mat3 full;
  full << 500.0, -12.0, 30.0, -12.0, 9000.0, 45.0, 30.0, 45.0, 9500.0;
  Mat3 slender = Vec3(150.0, 2.0e5, 2.0e5 + 1e-3).asDiagonal();
  const Vec3 b(3.0, -70.0, 1200.0);
  constexpr double k_solve_rel_tol = 1e-13;
  for (const Mat3& a : {full, slender}) {
    const Vec3 expected = a.fullPivLu().solve(b);
    EXPECT_LT((solve_symmetric_3x3(a, b) - expected).norm(), k_solve_rel_tol * expected.norm());
  }
}

}  // namespace
}  // namespace simspace::dynamics
