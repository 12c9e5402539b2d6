#include "simspace/math/rotations.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::math {
namespace {

using constants::k_deg;
using constants::k_pi;

/// Round trips through a few dozen flops on O(1) numbers: a few hundred eps.
constexpr double k_round_trip_tol = 1e-12;
/// Angles recovered from a DCM: atan2 of entries with O(eps) error, away from gimbal lock the
/// error is eps / cos(a2); with |cos a2| >= 0.01 in the random draws that is <= 2e-14, so 1e-11
/// is comfortable.
constexpr double k_angle_tol = 1e-11;
/// Central differences with step h have truncation error ~ h^2 |C'''| / 6 and rounding error
/// ~ eps / h; with h = 1e-5 both are below 1e-9.
constexpr double k_fd_step = 1e-5;
constexpr double k_fd_tol = 1e-9;

constexpr std::array<EulerSequence, 12> k_all_sequences{
    EulerSequence::xyz, EulerSequence::xzy, EulerSequence::yxz, EulerSequence::yzx,
    EulerSequence::zxy, EulerSequence::zyx, EulerSequence::xyx, EulerSequence::xzx,
    EulerSequence::yxy, EulerSequence::yzy, EulerSequence::zxz, EulerSequence::zyz};

bool is_proper(EulerSequence seq) {
  const auto name = to_string(seq);
  return name[0] == name[2];
}

/// Random angles inside the principal ranges, kept `margin` rad away from gimbal lock.
Vec3 random_angles(EulerSequence seq, std::mt19937& rng, double margin = 0.01) {
  std::uniform_real_distribution<double> full(-k_pi, k_pi);
  std::uniform_real_distribution<double> tb_middle(-0.5 * k_pi + margin, 0.5 * k_pi - margin);
  std::uniform_real_distribution<double> proper_middle(margin, k_pi - margin);
  const double middle = is_proper(seq) ? proper_middle(rng) : tb_middle(rng);
  return {full(rng), middle, full(rng)};
}

Mat3 random_dcm(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quat q(n(rng), n(rng), n(rng), n(rng));
  return dcm_from_quat(q);
}

double max_abs(const Mat3& m) {
  return m.cwiseAbs().maxCoeff();
}

TEST(Skew, IsTheCrossProduct) {
  const Vec3 v(1.5, -2.0, 0.25);
  const Vec3 w(-0.5, 3.0, 7.0);
  EXPECT_LT((skew(v) * w - v.cross(w)).norm(), k_round_trip_tol);
}

TEST(ElementaryRotations, NinetyDegreesAboutEachAxisArePassive) {
  // Frame turned +90 deg about z: the old x axis is the new -y axis, old y is new x.
  const Vec3 ex = Vec3::UnitX();
  const Vec3 ey = Vec3::UnitY();
  const Vec3 ez = Vec3::UnitZ();
  EXPECT_LT((rot_z(90 * k_deg) * ex - (-ey)).norm(), k_round_trip_tol);
  EXPECT_LT((rot_z(90 * k_deg) * ey - ex).norm(), k_round_trip_tol);
  EXPECT_LT((rot_x(90 * k_deg) * ey - (-ez)).norm(), k_round_trip_tol);
  EXPECT_LT((rot_x(90 * k_deg) * ez - ey).norm(), k_round_trip_tol);
  EXPECT_LT((rot_y(90 * k_deg) * ez - (-ex)).norm(), k_round_trip_tol);
  EXPECT_LT((rot_y(90 * k_deg) * ex - ez).norm(), k_round_trip_tol);
  EXPECT_THROW(rot_axis(3, 0.1), InputError);
}

TEST(EulerSequence, NamesRoundTripAndBadNamesThrow) {
  for (EulerSequence seq : k_all_sequences) {
    EXPECT_EQ(euler_sequence_from_string(to_string(seq), "k"), seq);
  }
  EXPECT_EQ(euler_sequence_from_string("321", "k"), EulerSequence::zyx);
  EXPECT_EQ(euler_sequence_from_string("ZXZ", "k"), EulerSequence::zxz);
  EXPECT_THROW(euler_sequence_from_string("xxy", "attitude.sequence"), InputError);
}

TEST(Euler, DcmIsProductOfElementaryRotationsInOrder) {
  const Vec3 ang(0.3, -0.7, 1.1);
  EXPECT_LT(max_abs(dcm_from_euler(EulerSequence::zyx, ang) -
                    rot_x(ang[2]) * rot_y(ang[1]) * rot_z(ang[0])),
            k_round_trip_tol);
  EXPECT_LT(max_abs(dcm_from_euler(EulerSequence::zxz, ang) -
                    rot_z(ang[2]) * rot_x(ang[1]) * rot_z(ang[0])),
            k_round_trip_tol);
  EXPECT_LT(
      max_abs(dcm_from_euler321(ang[0], ang[1], ang[2]) - dcm_from_euler(EulerSequence::zyx, ang)),
      k_round_trip_tol);
}

TEST(Euler, Aerospace321KnownCase) {
  // Yaw 90 deg only: body x points east, so the NED east axis has body components (1, 0, 0).
  const Mat3 c = dcm_from_euler321(90 * k_deg, 0.0, 0.0);
  EXPECT_LT((c * Vec3::UnitY() - Vec3::UnitX()).norm(), k_round_trip_tol);
  // Pitch 90 deg only: body x points up, so NED down is body -x.
  const Mat3 c2 = dcm_from_euler321(0.0, 90 * k_deg, 0.0);
  EXPECT_LT((c2 * Vec3::UnitZ() - (-Vec3::UnitX())).norm(), k_round_trip_tol);
}

TEST(Euler, RandomRoundTripsForAllTwelveSequences) {
  std::mt19937 rng(12345);
  for (EulerSequence seq : k_all_sequences) {
    for (int n = 0; n < 200; ++n) {
      const Vec3 ang = random_angles(seq, rng);
      const Mat3 c = dcm_from_euler(seq, ang);
      const Vec3 back = euler_from_dcm(seq, c);
      EXPECT_LT((back - ang).cwiseAbs().maxCoeff(), k_angle_tol) << to_string(seq);
      const Mat3 c_random = random_dcm(rng);
      EXPECT_LT(max_abs(dcm_from_euler(seq, euler_from_dcm(seq, c_random)) - c_random),
                k_round_trip_tol)
          << to_string(seq);
    }
  }
}

TEST(Euler, GimbalLockPutsEverythingInFirstAngle) {
  for (EulerSequence seq : k_all_sequences) {
    const double locked = is_proper(seq) ? 0.0 : 0.5 * k_pi;
    for (double sign : {1.0, -1.0}) {
      const double a2 = is_proper(seq) ? (sign > 0 ? 0.0 : k_pi) : sign * locked;
      const Mat3 c = dcm_from_euler(seq, Vec3(0.4, a2, -0.9));
      const Vec3 back = euler_from_dcm(seq, c);
      EXPECT_TRUE(std::isfinite(back.sum()));
      EXPECT_NEAR(back[2], 0.0, k_angle_tol) << to_string(seq);
      EXPECT_NEAR(back[1], a2, k_angle_tol) << to_string(seq);
      EXPECT_LT(max_abs(dcm_from_euler(seq, back) - c), k_round_trip_tol) << to_string(seq);
    }
  }
  // 3-2-1 at pitch +90 deg depends only on yaw - roll.
  const Vec3 ypr = euler321_from_dcm(dcm_from_euler321(0.5, 0.5 * k_pi, 0.2));
  EXPECT_NEAR(ypr[0], 0.3, k_angle_tol);
  EXPECT_NEAR(ypr[2], 0.0, k_angle_tol);
}

TEST(Euler, NearGimbalLockStillReproducesDcm) {
  for (double offset : {1e-6, 1e-9, 1e-11, 1e-13}) {
    const Mat3 c = dcm_from_euler321(1.0, 0.5 * k_pi - offset, -2.0);
    EXPECT_LT(max_abs(dcm_from_euler(EulerSequence::zyx, euler321_from_dcm(c)) - c),
              k_round_trip_tol)
        << offset;
  }
}

TEST(Quaternion, DcmRoundTripOrthonormalAndSignConvention) {
  std::mt19937 rng(7);
  for (int n = 0; n < 2000; ++n) {
    const Mat3 c = random_dcm(rng);
    EXPECT_LT(max_abs(c * c.transpose() - Mat3::Identity()), k_round_trip_tol);
    EXPECT_NEAR(c.determinant(), 1.0, k_round_trip_tol);
    const Quat q = quat_from_dcm(c);
    EXPECT_GE(q.w(), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, k_round_trip_tol);
    EXPECT_LT(max_abs(dcm_from_quat(q) - c), k_round_trip_tol);
    // The stated convention: the DCM is Eigen's rotation matrix of q, and v_b = q * v_a.
    EXPECT_LT(max_abs(q.toRotationMatrix() - c), k_round_trip_tol);
    const Vec3 v_a(0.3, -1.2, 2.5);
    EXPECT_LT((q * v_a - c * v_a).norm(), k_round_trip_tol);
  }
}

TEST(Quaternion, ShepperdBranchesNearHalfTurns) {
  // Half turns about each axis make w = 0, so each of the x, y, z branches is exercised.
  for (int axis = 0; axis < 3; ++axis) {
    const Mat3 c = rot_axis(axis, k_pi);
    const Quat q = quat_from_dcm(c);
    EXPECT_NEAR(std::abs(q.coeffs()[axis]), 1.0, k_round_trip_tol);
    EXPECT_LT(max_abs(dcm_from_quat(q) - c), k_round_trip_tol);
  }
}

TEST(Quaternion, ElementaryRotationHasStatedForm) {
  const double angle = 0.8;
  const Quat q = quat_from_dcm(rot_y(angle));
  EXPECT_NEAR(q.w(), std::cos(0.5 * angle), k_round_trip_tol);
  EXPECT_NEAR(q.y(), -std::sin(0.5 * angle), k_round_trip_tol);
  // Composition in the same order as DCMs.
  const Quat qz = quat_from_dcm(rot_z(0.3));
  const Mat3 composed = dcm_from_quat(qz * q);
  EXPECT_LT(max_abs(composed - rot_z(0.3) * rot_y(angle)), k_round_trip_tol);
}

TEST(Quaternion, DerivativeMatchesDcmKinematics) {
  std::mt19937 rng(99);
  const Vec3 omega_b(0.3, -0.8, 1.7);
  for (int n = 0; n < 20; ++n) {
    const Quat q = quat_from_dcm(random_dcm(rng));
    const Quat dq = quat_derivative(q, omega_b);
    const auto shifted = [&](double h) {
      return dcm_from_quat(Quat(q.coeffs() + h * dq.coeffs()));
    };
    const Mat3 c_dot_fd = (shifted(k_fd_step) - shifted(-k_fd_step)) / (2.0 * k_fd_step);
    const Mat3 c_dot = -skew(omega_b) * dcm_from_quat(q);
    EXPECT_LT(max_abs(c_dot_fd - c_dot), k_fd_tol);
    // A unit quaternion stays unit: q . dq = 0.
    EXPECT_NEAR(q.coeffs().dot(dq.coeffs()), 0.0, k_round_trip_tol);
  }
}

TEST(Quaternion, SteadySpinAboutXGivesRotX) {
  // A frame spinning at +w about its x axis from identity is rot_x(w t); integrate dq/dt with
  // classical RK4 (error ~ (w h)^4 w t / 120 per unit ~ 1e-13 for w h = 0.01, 100 steps).
  constexpr double k_rk4_tol = 1e-11;
  const Vec3 omega(0.5, 0.0, 0.0);
  const double h = 0.02;
  Quat q = Quat::Identity();
  for (int n = 0; n < 100; ++n) {
    const auto f = [&](const Quat& x) { return quat_derivative(x, omega).coeffs(); };
    const Eigen::Vector4d k1 = f(q);
    const Eigen::Vector4d k2 = f(Quat(q.coeffs() + 0.5 * h * k1));
    const Eigen::Vector4d k3 = f(Quat(q.coeffs() + 0.5 * h * k2));
    const Eigen::Vector4d k4 = f(Quat(q.coeffs() + h * k3));
    q.coeffs() += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_LT(max_abs(dcm_from_quat(q) - rot_x(0.5 * 2.0)), k_rk4_tol);
}

TEST(EulerRates, GenericMatrixMatchesDcmKinematicsForAllSequences) {
  std::mt19937 rng(2024);
  const Vec3 omega_b(-0.4, 0.9, 0.2);
  // Kept 0.3 rad from gimbal lock so that the Euler rates (~ |omega| / cos a2) stay O(1) and the
  // finite-difference truncation error stays inside k_fd_tol.
  constexpr double k_rate_margin_rad = 0.3;
  for (EulerSequence seq : k_all_sequences) {
    const Vec3 ang = random_angles(seq, rng, k_rate_margin_rad);
    const Vec3 rates = euler_rates_from_body_rates(seq, ang, omega_b);
    EXPECT_LT((body_rates_from_euler_rates(seq, ang, rates) - omega_b).norm(), k_round_trip_tol);
    const Mat3 c_dot_fd = (dcm_from_euler(seq, ang + k_fd_step * rates) -
                           dcm_from_euler(seq, ang - k_fd_step * rates)) /
                          (2.0 * k_fd_step);
    EXPECT_LT(max_abs(c_dot_fd + skew(omega_b) * dcm_from_euler(seq, ang)), k_fd_tol)
        << to_string(seq);
  }
}

TEST(EulerRates, ClosedForm321MatchesGeneric) {
  const Vec3 ypr(0.7, -0.4, 2.1);
  const Vec3 omega_b(0.05, -0.3, 0.6);
  const Vec3 rates = euler321_rates_from_body_rates(ypr, omega_b);
  EXPECT_LT((rates - euler_rates_from_body_rates(EulerSequence::zyx, ypr, omega_b)).norm(),
            k_round_trip_tol);
  EXPECT_LT((body_rates_from_euler321_rates(ypr, rates) - omega_b).norm(), k_round_trip_tol);
  EXPECT_THROW(euler321_rates_from_body_rates(Vec3(0.0, 0.5 * k_pi, 0.0), omega_b), NumericalError);
  EXPECT_THROW(euler_rates_from_body_rates(EulerSequence::zxz, Vec3(0.1, 0.0, 0.2), omega_b),
               NumericalError);
}

TEST(EulerRates, PaperEq31IsTheCorrected231Relation) {
  // SIMSPACE II eq. 31 with angles (theta, psi, phi) of the 2-3-1 sequence: its phi' and psi'
  // lines as printed, and theta' = (q2 cos phi - q3 sin phi) / cos psi.
  const double theta = 0.3;
  const double psi = -0.5;
  const double phi = 1.2;
  const Vec3 q(0.2, -0.7, 0.4);
  const Vec3 rates = euler_rates_from_body_rates(EulerSequence::yzx, Vec3(theta, psi, phi), q);
  const double phi_dot =
      q[0] - q[1] * std::cos(phi) * std::tan(psi) + q[2] * std::sin(phi) * std::tan(psi);
  const double psi_dot = q[1] * std::sin(phi) + q[2] * std::cos(phi);
  const double theta_dot = (q[1] * std::cos(phi) - q[2] * std::sin(phi)) / std::cos(psi);
  EXPECT_NEAR(rates[0], theta_dot, k_round_trip_tol);
  EXPECT_NEAR(rates[1], psi_dot, k_round_trip_tol);
  EXPECT_NEAR(rates[2], phi_dot, k_round_trip_tol);
}

}  // namespace
}  // namespace simspace::math

namespace simspace::math {
namespace {

TEST(Rotations, Euler321FromSinesAndCosinesIsTheAngleForm) {
  // The two forms round differently in the last place only.
  constexpr double k_tol = 4e-16;
  for (const Vec3& a : {Vec3(0.3, -1.2, 2.5), Vec3(-2.9, 1.5, -0.4), Vec3(1.0, 0.0, 0.0)}) {
    const Mat3 from_trig =
        dcm_from_euler321(SinCos{std::sin(a[0]), std::cos(a[0])},
                          SinCos{std::sin(a[1]), std::cos(a[1])}, SinCos{std::sin(a[2]), std::cos(a[2])});
    EXPECT_LT((from_trig - dcm_from_euler321(a[0], a[1], a[2])).cwiseAbs().maxCoeff(), k_tol)
        << a.transpose();
  }
}

}  // namespace
}  // namespace simspace::math
