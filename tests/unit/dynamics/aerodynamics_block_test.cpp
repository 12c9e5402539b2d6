/// AerodynamicsBlock and AeroMomentBlock: what the aerodynamic model is given and where its
/// force, moment and incidence-rate sensitivities go for each wiring (a probe model that returns
/// its inputs), zeros without a model, and the paper's rocket model split into the rate-free
/// moment plus d(moment)/d(rates) times the rates, against its formula written out.

#include "simspace/dynamics/aerodynamics_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "block_fixture.hpp"

namespace simspace::dynamics {
namespace {

using testing::cross;
using testing::expect_near;
using testing::FlightWorkspace;

// Products and sums of a few terms: rounding relative to the magnitude.
constexpr double k_rounding_rel = 1e-13;

/// A model whose outputs are its inputs: force (mach, alpha, beta), moment (alpha_p, alpha_y,
/// alpha_total), and the three sensitivities (qbar, airspeed, altitude), the cg and the body
/// rate relative to the air.
class ProbeAero final : public vehicle::AeroModel {
 public:
  ProbeAero() : AeroModel("probe") {}
  bool uses_incidence_rates() const noexcept override { return true; }

 private:
  vehicle::AeroOutput do_evaluate(const vehicle::AeroInput& in) const override {
    vehicle::AeroOutput out;
    out.force_body_N = Vec3(in.mach, in.alpha_rad, in.beta_rad);
    out.moment_cg_body_Nm = Vec3(in.alpha_p_rad, in.alpha_y_rad, in.alpha_total_rad);
    out.moment_per_alpha_dot_Nm_s = Vec3(in.qbar_pa, in.airspeed_m_s, in.altitude_m);
    out.moment_per_alpha_y_dot_Nm_s = in.cg_body_m;
    out.moment_per_beta_dot_Nm_s = in.omega_rel_body_rad_s;
    return out;
  }
};

// A flight condition; the angles are all different so that no two can be swapped unseen.
constexpr double k_mach = 2.5, k_alpha = 0.1, k_beta = 0.02, k_alpha_p = 0.11, k_alpha_y = 0.03,
                 k_alpha_total = 0.12, k_qbar_pa = 5000.0, k_airspeed_m_s = 700.0,
                 k_altitude_m = 12000.0;
const Vec3 k_cg(8.0, 0.1, -0.1);
const Vec3 k_omega_air(0.01, -0.02, 0.03);

FlightWorkspace flight_condition() {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.set(v.mach, k_mach);
  f.set(v.alpha, k_alpha);
  f.set(v.beta, k_beta);
  f.set(v.alpha_p, k_alpha_p);
  f.set(v.alpha_y, k_alpha_y);
  f.set(v.alpha_total, k_alpha_total);
  f.set(v.qbar, k_qbar_pa);
  f.set(v.airspeed, k_airspeed_m_s);
  f.set(v.cg_body, k_cg);
  f.set(v.altitude, k_altitude_m);
  f.set(v.omega_air_body, k_omega_air);
  return f;
}

std::vector<VarId> condition_reads(const FlightVariables& v) {
  return {v.mach,        v.alpha, v.beta,     v.alpha_p, v.alpha_y,
          v.alpha_total, v.qbar,  v.airspeed, v.cg_body, v.altitude};
}

TEST(AerodynamicsBlock, DeclaresTheFlightConditionAndTheOutputsOfItsWiring) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  const auto model = std::make_shared<ProbeAero>();
  f.expect_declares(AerodynamicsBlock(v, model, {}), "aerodynamics", condition_reads(v),
                    {v.aero_force_body, v.aero_moment_body});
  std::vector<VarId> with_rate = condition_reads(v);
  with_rate.push_back(v.omega_air_body);
  f.expect_declares(AerodynamicsBlock(v, model, {.body_rate = true}), "aerodynamics", with_rate,
                    {v.aero_force_body, v.aero_moment_body});
  f.expect_declares(AerodynamicsBlock(v, model, {.body_rate = true, .incidence_rate_terms = true}),
                    "aerodynamics", with_rate,
                    {v.aero_force_body, v.aero_moment_rate_free_body, v.aero_moment_per_rate});
}

TEST(AerodynamicsBlock, ZeroWithoutAModelInEveryWiring) {
  for (const AeroWiring wiring : {AeroWiring{}, AeroWiring{true, true}}) {
    FlightWorkspace f = flight_condition();
    const FlightVariables& v = f.v();
    f.evaluate(AerodynamicsBlock(v, nullptr, wiring));
    expect_near(f.vec3(v.aero_force_body), Vec3::Zero(), 0.0, "force");
    if (wiring.incidence_rate_terms) {
      expect_near(f.vec3(v.aero_moment_rate_free_body), Vec3::Zero(), 0.0, "rate-free moment");
      expect_near(f.mat3(v.aero_moment_per_rate), Mat3::Zero(), 0.0, "per rate");
    } else {
      expect_near(f.vec3(v.aero_moment_body), Vec3::Zero(), 0.0, "moment");
    }
  }
}

TEST(AerodynamicsBlock, WithoutIncidenceRateTermsTheModelsMomentIsTheMoment) {
  FlightWorkspace f = flight_condition();
  const FlightVariables& v = f.v();
  f.evaluate(AerodynamicsBlock(v, std::make_shared<ProbeAero>(), {}));
  expect_near(f.vec3(v.aero_force_body), Vec3(k_mach, k_alpha, k_beta), 0.0, "force");
  expect_near(f.vec3(v.aero_moment_body), Vec3(k_alpha_p, k_alpha_y, k_alpha_total), 0.0, "moment");
  // Neither of the split outputs is written (they stay NaN).
  EXPECT_TRUE(f.vec3(v.aero_moment_rate_free_body).array().isNaN().all());
  EXPECT_TRUE(f.mat3(v.aero_moment_per_rate).array().isNaN().all());
}

TEST(AerodynamicsBlock, WithIncidenceRateTermsTheSensitivitiesAreColumnsAndTheRateGoesIn) {
  for (const bool body_rate : {false, true}) {
    FlightWorkspace f = flight_condition();
    const FlightVariables& v = f.v();
    f.evaluate(AerodynamicsBlock(v, std::make_shared<ProbeAero>(),
                                 {.body_rate = body_rate, .incidence_rate_terms = true}));
    expect_near(f.vec3(v.aero_force_body), Vec3(k_mach, k_alpha, k_beta), 0.0, "force");
    expect_near(f.vec3(v.aero_moment_rate_free_body), Vec3(k_alpha_p, k_alpha_y, k_alpha_total),
                0.0, "rate-free moment");
    EXPECT_TRUE(f.vec3(v.aero_moment_body).array().isNaN().all()) << "aero_moment_body written";
    // Columns: d/d(alpha_p'), d/d(alpha_y'), d/d(beta') (the order of incidence_rates).
    Mat3 per_rate;
    per_rate.col(0) = Vec3(k_qbar_pa, k_airspeed_m_s, k_altitude_m);
    per_rate.col(1) = k_cg;
    // The body rate relative to the air only when wired; a translational flight passes zero.
    per_rate.col(2) = body_rate ? k_omega_air : Vec3::Zero();
    expect_near(f.mat3(v.aero_moment_per_rate), per_rate, 0.0, "per rate");
  }
}

TEST(AerodynamicsBlock, RocketModelSplitAndSummedIsTheFullMoment) {
  // S = 2 m^2, D = 1.6 m, C_A = 0.3, C_N_alpha = 3 /rad, cp at x = 4 m (aft of the cg at 8 m),
  // pitch damping C5 = -20, yaw incidence-rate coefficient C6 = -5.
  vehicle::RocketAeroConfig c;
  c.name = "rocket";
  c.reference_area_m2 = 2.0;
  c.reference_diameter_m = 1.6;
  c.axial_force = 0.3;
  c.normal_force_slope_per_rad = 3.0;
  c.cp_station_body_m = 4.0;
  c.c5_pitch_damping = -20.0;
  c.c6_yaw_per_yaw_incidence_rate = -5.0;
  FlightWorkspace f = flight_condition();
  const FlightVariables& v = f.v();
  const Vec3 rates(0.2, 0.1, -0.3);  // (alpha_p', alpha_y', beta')
  f.set(v.incidence_rates, rates);
  f.evaluate(AerodynamicsBlock(v, std::make_shared<vehicle::RocketAero>(c),
                               {.body_rate = true, .incidence_rate_terms = true}));
  f.evaluate(AeroMomentBlock(v));

  // Eq. 13 (rocket form): F = qS (-C_A, -C_N_alpha alpha_y, -C_N_alpha alpha_p).
  const double qs = k_qbar_pa * 2.0, d = 1.6, rate_scale = d / (2.0 * k_airspeed_m_s);
  const Vec3 force(-0.3 * qs, -3.0 * k_alpha_y * qs, -3.0 * k_alpha_p * qs);
  expect_near(f.vec3(v.aero_force_body), force, k_rounding_rel * force.norm(), "force");
  // M = (r_cp - r_cg) x F + qSD (D / 2V) (0, C5 q, C6 alpha_y'), q the pitch rate relative to
  // the air.
  const Vec3 arm = Vec3(4.0, 0.0, 0.0) - k_cg;
  const Vec3 rate_free =
      cross(arm, force) + qs * d * rate_scale * Vec3(0.0, -20.0 * k_omega_air.y(), 0.0);
  const Vec3 per_alpha_y_dot(0.0, 0.0, qs * d * rate_scale * -5.0);
  const double scale = rate_free.norm();
  expect_near(f.vec3(v.aero_moment_rate_free_body), rate_free, k_rounding_rel * scale,
              "rate-free moment");
  expect_near(Vec3(f.mat3(v.aero_moment_per_rate).col(1)), per_alpha_y_dot, k_rounding_rel * scale,
              "d(moment)/d(alpha_y')");
  expect_near(f.vec3(v.aero_moment_body), Vec3(rate_free + rates.y() * per_alpha_y_dot),
              k_rounding_rel * scale, "moment");
}

TEST(AeroMomentBlock, IsTheRateFreeMomentPlusTheSensitivitiesTimesTheRates) {
  FlightWorkspace f;
  const FlightVariables& v = f.v();
  f.expect_declares(AeroMomentBlock(v), "aero_moment",
                    {v.aero_moment_rate_free_body, v.aero_moment_per_rate, v.incidence_rates},
                    {v.aero_moment_body});
  Mat3 per_rate;
  per_rate.col(0) = Vec3(10.0, 20.0, 30.0);
  per_rate.col(1) = Vec3(-5.0, 0.0, 5.0);
  per_rate.col(2) = Vec3(0.5, 0.25, -1.0);
  f.set(v.aero_moment_rate_free_body, Vec3(1.0, -2.0, 3.0));
  f.set(v.aero_moment_per_rate, per_rate);
  f.set(v.incidence_rates, Vec3(0.1, -0.2, 0.4));
  f.evaluate(AeroMomentBlock(v));
  // M0 + 0.1 col0 - 0.2 col1 + 0.4 col2 = (1 + 1 + 1 + 0.2, -2 + 2 + 0 + 0.1, 3 + 3 - 1 - 0.4),
  // to the rounding of the decimal fractions (~1e-16 each).
  constexpr double k_tol = 1e-14;
  expect_near(f.vec3(v.aero_moment_body), Vec3(3.2, 0.1, 4.6), k_tol, "moment");
}

}  // namespace
}  // namespace simspace::dynamics
