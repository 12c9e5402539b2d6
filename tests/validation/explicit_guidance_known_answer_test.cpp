// Known answer of the explicit guidance: over a flat earth in uniform gravity and vacuum the
// optimal steering is the linear tangent law (Bryson & Ho 1975, §2.7), and the level-1 HSTE
// finds its constants and the burn time by Newton-Raphson on the same end conditions (paper
// eq. 47-48). The explicit guidance, started from the HSTE's state at the start of steering
// and asked for the same insertion state, must return the same law and burn time.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "simspace/core/constants.hpp"
#include "simspace/env/gravity.hpp"
#include "simspace/guidance/explicit_guidance.hpp"
#include "simspace/hste/hste.hpp"

namespace simspace {
namespace {

constexpr double k_deg = constants::k_deg;
/// The acceptance figure: the same steering constants and burn time to 1e-6 relative.
constexpr double k_relative_tol = 1e-6;

hste::HsteVehicle two_stage() {
  hste::HsteStage s1;
  s1.propellant_kg = 40000.0;
  s1.structure_kg = 4000.0;
  s1.mass_flow_kg_s = 305.0;
  s1.isp_vac_s = 300.0;
  s1.isp_sl_s = 270.0;
  hste::HsteStage s2;
  s2.propellant_kg = 9000.0;
  s2.structure_kg = 1000.0;
  s2.mass_flow_kg_s = 29.0;
  s2.isp_vac_s = 340.0;
  s2.isp_sl_s = 300.0;
  return {{s1, s2}, 1000.0};
}

/// Three stages: the HSTE's linear tangent law runs from the first stage's burnout through
/// stage 2, its 700 kg structure drop and stage 3.
hste::HsteVehicle three_stage() {
  hste::HsteVehicle v = two_stage();
  hste::HsteStage s2 = v.stages[1];
  s2.propellant_kg = 6000.0;
  s2.structure_kg = 700.0;
  s2.mass_flow_kg_s = 40.0;
  s2.isp_vac_s = 330.0;
  s2.isp_sl_s = 290.0;
  hste::HsteStage s3 = s2;
  s3.propellant_kg = 2500.0;
  s3.structure_kg = 300.0;
  s3.mass_flow_kg_s = 12.0;
  s3.isp_vac_s = 345.0;
  s3.isp_sl_s = 300.0;
  v.stages[1] = s2;
  v.stages.push_back(s3);
  return v;
}

struct KnownAnswer {
  hste::HsteNewtonResult hste;
  guidance::BurnModel burn;
  guidance::ExplicitSolution guided;
  double burn_time_s = 0.0;  ///< the HSTE's last stage: P_n m_p / mdot
};

/// The burns of the HSTE's upper stages as the guidance predicts them: stage 2 now, each
/// stage above as a later burn after the structure of the one below is dropped.
guidance::BurnModel burns_of(const hste::HsteVehicle& vehicle) {
  const auto thrust_N = [](const hste::HsteStage& s) {
    return s.mass_flow_kg_s * constants::k_g0_m_s2 * s.isp_vac_s;
  };
  const hste::HsteStage& s2 = vehicle.stages[1];
  guidance::BurnModel burn{thrust_N(s2), s2.mass_flow_kg_s, s2.propellant_kg / s2.mass_flow_kg_s,
                           {}};
  for (std::size_t k = 2; k < vehicle.stages.size(); ++k) {
    const hste::HsteStage& s = vehicle.stages[k];
    burn.later.push_back({0.0, vehicle.stages[k - 1].structure_kg, thrust_N(s), s.mass_flow_kg_s,
                          s.propellant_kg / s.mass_flow_kg_s});
  }
  return burn;
}

KnownAnswer solve_both(const hste::HsteVehicle& vehicle, const hste::HsteTarget& target) {
  hste::HsteEarth flat;
  flat.flat = true;
  hste::HsteProfile profile;
  profile.vertical_rise_s = 10.0;
  profile.pitch_over_s = 10.0;
  profile.pitch_over_alpha_rad = 2.0 * k_deg;
  profile.add_earth_rotation = false;
  const hste::HsteModel model(vehicle, flat, profile, nullptr);
  hste::HsteNewtonOptions tight;
  tight.speed_tol_m_s = 1e-6;
  tight.altitude_tol_m = 1e-5;
  tight.flight_path_tol_rad = 1e-10;
  KnownAnswer out;
  out.hste = hste::solve_end_conditions(model, target, tight);
  const hste::HsteStage& last = vehicle.stages.back();
  out.burn_time_s = out.hste.controls.last_stage_propellant_fraction * last.propellant_kg /
                    last.mass_flow_kg_s;

  // The same start in 3-D: x downrange, z up, the flight in the x-z plane (normal +y).
  const hste::HsteState& s = out.hste.flight.steering_start;
  guidance::PoweredState now;
  now.t_s = s.t_s;
  now.r_m = Vec3(s.downrange_m, 0.0, s.altitude_m);
  now.v_m_s = s.speed_m_s * Vec3(std::cos(s.flight_path_rad), 0.0, std::sin(s.flight_path_rad));
  now.mass_kg = s.mass_kg;
  out.burn = burns_of(vehicle);
  guidance::VerticalReference reference;
  reference.kind = guidance::VerticalReference::Kind::flat;
  guidance::InsertionTarget insertion;
  insertion.kind = guidance::InsertionTarget::Kind::state;
  insertion.altitude_m = target.altitude_m;
  insertion.speed_m_s = target.speed_m_s;
  insertion.flight_path_rad = target.flight_path_rad;
  insertion.plane_normal = Vec3::UnitY();
  guidance::ExplicitGuidanceOptions options;
  options.predictor_step_s = 0.1;  // RK4 error ~1e-12 of the state over the burn
  options.tolerance = 1e-4;
  const guidance::ExplicitGuidance solver(
      insertion, reference,
      std::make_shared<env::ConstantGravity>(Vec3(0.0, 0.0, -constants::k_g0_m_s2)), options);
  out.guided = solver.solve(now, out.burn);
  return out;
}

TEST(ExplicitGuidanceKnownAnswer, FlatEarthVacuumReproducesTheHsteLinearTangentSolution) {
  const hste::HsteTarget target{5200.0, 180.0e3, 0.0};
  const KnownAnswer k = solve_both(two_stage(), target);
  ASSERT_TRUE(k.hste.converged) << k.hste.message;
  ASSERT_TRUE(k.guided.converged) << k.guided.message;
  const flow::SteeringProgram& p = k.guided.program;
  // tan(psi) = (lambda_z + lambda_dot_z tau) / (lambda_x + lambda_dot_x tau) = A - B tau
  // needs lambda_dot_x = 0: the transversality condition of the free downrange position.
  EXPECT_NEAR(p.lambda_dot_per_s.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.lambda.y(), 0.0, 1e-12);
  const double a = p.lambda.z() / p.lambda.x();
  const double b = -p.lambda_dot_per_s.z() / p.lambda.x();
  EXPECT_NEAR(a, k.hste.controls.tan_a, k_relative_tol * std::abs(k.hste.controls.tan_a));
  EXPECT_NEAR(b, k.hste.controls.b_per_s, k_relative_tol * std::abs(k.hste.controls.b_per_s));
  EXPECT_NEAR(k.guided.t_go_s, k.burn_time_s, k_relative_tol * k.burn_time_s);
  std::printf("A %.12f / %.12f, B %.12e / %.12e 1/s, burn %.9f / %.9f s (HSTE / guidance)\n",
              k.hste.controls.tan_a, a, k.hste.controls.b_per_s, b, k.burn_time_s, k.guided.t_go_s);
}

TEST(ExplicitGuidanceKnownAnswer, AClimbingInsertionAgreesToo) {
  // A non-zero flight-path angle at cut-off: the law is still linear tangent.
  const KnownAnswer k = solve_both(two_stage(), {4800.0, 160.0e3, 2.0 * k_deg});
  ASSERT_TRUE(k.hste.converged) << k.hste.message;
  ASSERT_TRUE(k.guided.converged) << k.guided.message;
  const flow::SteeringProgram& p = k.guided.program;
  EXPECT_NEAR(-p.lambda_dot_per_s.z() / p.lambda.x(), k.hste.controls.b_per_s,
              k_relative_tol * std::abs(k.hste.controls.b_per_s));
  EXPECT_NEAR(p.lambda.z() / p.lambda.x(), k.hste.controls.tan_a,
              k_relative_tol * std::abs(k.hste.controls.tan_a));
  EXPECT_NEAR(k.guided.t_go_s, k.burn_time_s, k_relative_tol * k.burn_time_s);
}

TEST(ExplicitGuidanceKnownAnswer, AcrossAStagingTheLawIsTheHstesLinearTangentToo) {
  // The primer of a uniform field is linear in time across the staging (the costates do not
  // jump where the mass does), so the guidance, started at the same point with stage 2's burn
  // and stage 3 as a later burn (multi-stage guidance), must find the HSTE's A, B and
  // stage-3 burn time.
  const KnownAnswer k = solve_both(three_stage(), {5600.0, 200.0e3, 0.0});
  ASSERT_TRUE(k.hste.converged) << k.hste.message;
  ASSERT_TRUE(k.guided.converged) << k.guided.message;
  ASSERT_GT(k.hste.controls.last_stage_propellant_fraction, 0.0);
  ASSERT_LT(k.hste.controls.last_stage_propellant_fraction, 1.0);
  const flow::SteeringProgram& p = k.guided.program;
  const double a = p.lambda.z() / p.lambda.x();
  const double b = -p.lambda_dot_per_s.z() / p.lambda.x();
  const double stage3_burn_s = k.guided.t_go_s - k.burn.fixed_s();
  EXPECT_NEAR(a, k.hste.controls.tan_a, k_relative_tol * std::abs(k.hste.controls.tan_a));
  EXPECT_NEAR(b, k.hste.controls.b_per_s, k_relative_tol * std::abs(k.hste.controls.b_per_s));
  EXPECT_NEAR(stage3_burn_s, k.burn_time_s, k_relative_tol * k.burn_time_s);
  std::printf("three stages: A %.12f / %.12f, B %.12e / %.12e 1/s, stage-3 burn %.9f / %.9f s\n",
              k.hste.controls.tan_a, a, k.hste.controls.b_per_s, b, k.burn_time_s,
              stage3_burn_s);
}

}  // namespace
}  // namespace simspace
