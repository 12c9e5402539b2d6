/// The equations of dynamics/ are templates on the scalar type: instantiated with an
/// automatic-differentiation scalar (Eigen's AutoDiffScalar), they give exact derivatives,
/// checked here against central differences of the double versions and, where one exists, the
/// closed form. A double cast or a std:: call that drops the derivative fails these tests.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <functional>

#include "simspace/dynamics/air_data.hpp"
#include "simspace/dynamics/rigid_body.hpp"

namespace simspace::dynamics {
namespace {

using Derivatives = Eigen::VectorXd;
using AD = Eigen::AutoDiffScalar<Derivatives>;

/// Central differences with step 1e-6 (relative to values of order 1-100) have truncation and
/// rounding errors near 1e-8 relative; automatic differentiation is exact to rounding.
constexpr double k_fd_rel_tol = 1e-6;
constexpr double k_fd_step = 1e-6;

/// x as AD variables number offset.. offset+2 of n.
Vec3T<AD> active(const Vec3& x, int offset, int n) {
  Vec3T<AD> out;
  for (int i = 0; i < 3; ++i) out[i] = AD(x[i], n, offset + i);
  return out;
}
Vec3T<AD> constant(const Vec3& x, int n) {
  Vec3T<AD> out;
  for (int i = 0; i < 3; ++i) out[i] = AD(x[i], Derivatives::Zero(n));
  return out;
}

/// d f / d x_j by central differences of a scalar function of a 3-vector.
Vec3 central_gradient(const std::function<double(const Vec3&)>& f, const Vec3& x) {
  Vec3 g;
  for (int j = 0; j < 3; ++j) {
    Vec3 hi = x, lo = x;
    const double h = k_fd_step * std::max(1.0, std::abs(x[j]));
    hi[j] += h;
    lo[j] -= h;
    g[j] = (f(hi) - f(lo)) / (2.0 * h);
  }
  return g;
}

void expect_gradient(const AD& value, const Vec3& expected, const char* what) {
  ASSERT_EQ(value.derivatives().size(), 3) << what;
  for (int j = 0; j < 3; ++j) {
    const double scale = std::max(1e-3, std::abs(expected[j]));
    EXPECT_NEAR(value.derivatives()[j], expected[j], k_fd_rel_tol * scale) << what << " d/dx" << j;
  }
}

TEST(ScalarType, IncidenceAnglesDifferentiateAsTheirCentralDifferences) {
  const Vec3 v(180.0, -12.0, 25.0);
  const IncidenceT<AD> inc = incidence<AD>(active(v, 0, 3));
  EXPECT_DOUBLE_EQ(inc.alpha_total_rad.value(), incidence(v).alpha_total_rad);
  expect_gradient(inc.alpha_rad, central_gradient([](const Vec3& x) { return incidence(x).alpha_rad; }, v), "alpha");
  expect_gradient(inc.beta_rad, central_gradient([](const Vec3& x) { return incidence(x).beta_rad; }, v), "beta");
  expect_gradient(inc.alpha_y_rad, central_gradient([](const Vec3& x) { return incidence(x).alpha_y_rad; }, v), "alpha_y");
  expect_gradient(inc.alpha_total_rad,
                  central_gradient([](const Vec3& x) { return incidence(x).alpha_total_rad; }, v),
                  "alpha_total");
  // Closed form: d alpha / d w = u / (u^2 + w^2).
  EXPECT_NEAR(inc.alpha_rad.derivatives()[2], v.x() / (v.x() * v.x() + v.z() * v.z()), 1e-15);
}

TEST(ScalarType, DynamicPressureDifferentiatesAsRhoTimesTheAirVelocity) {
  const Vec3 v_ned(120.0, 40.0, -300.0);
  const Vec3 wind(5.0, -3.0, 0.0);
  const double rho = 0.4;
  const AirDataT<AD> a =
      air_data<AD>(active(v_ned, 0, 3), constant(wind, 3), AD(rho, Derivatives::Zero(3)),
                   AD(320.0, Derivatives::Zero(3)));
  // d(rho V^2 / 2) / dv = rho (v - w), exactly.
  expect_gradient(a.qbar_pa, rho * (v_ned - wind), "qbar");
  expect_gradient(a.mach, (v_ned - wind) / ((v_ned - wind).norm() * 320.0), "mach");
}

TEST(ScalarType, AngularAccelerationDifferentiatesThroughTheSymmetricSolve) {
  Mat3 inertia;
  inertia << 1200.0, 15.0, -8.0, 15.0, 9800.0, 4.0, -8.0, 4.0, 9700.0;
  Mat3 inertia_rate = -0.01 * inertia;
  const Vec3 omega(0.4, -0.05, 0.02);
  const Vec3 moment(50.0, -300.0, 120.0);
  Mat3T<AD> inertia_ad, rate_ad;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      inertia_ad(r, c) = AD(inertia(r, c), Derivatives::Zero(3));
      rate_ad(r, c) = AD(inertia_rate(r, c), Derivatives::Zero(3));
    }
  }
  const Vec3T<AD> w_dot =
      angular_acceleration_body<AD>(inertia_ad, rate_ad, active(omega, 0, 3), constant(moment, 3));
  for (int i = 0; i < 3; ++i) {
    const auto f = [&](const Vec3& w) {
      return angular_acceleration_body(inertia, inertia_rate, w, moment)[i];
    };
    expect_gradient(w_dot[i], central_gradient(f, omega), "omega_dot");
  }
}

TEST(ScalarType, JetDampingDifferentiatesInTheBodyRate) {
  const Vec3 r_exit(-9.0, 0.1, -0.05);
  const Vec3 omega(0.3, 0.2, -0.1);
  const double mdot = 250.0;
  const Vec3T<AD> m = jet_damping_moment<AD>(AD(mdot, Derivatives::Zero(3)), constant(r_exit, 3),
                                             active(omega, 0, 3));
  for (int i = 0; i < 3; ++i) {
    const auto f = [&](const Vec3& w) { return jet_damping_moment(mdot, r_exit, w)[i]; };
    expect_gradient(m[i], central_gradient(f, omega), "jet moment");
  }
}

}  // namespace
}  // namespace simspace::dynamics
