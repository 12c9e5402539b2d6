#include "simspace/hste/staging_losses.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"
#include "two_stage_sizing_problem.hpp"

namespace simspace::hste {
namespace {

constexpr double k_g0 = constants::k_g0_m_s2;

/// Published staging answers are quoted to the kilogram.
constexpr double k_kilogram = 0.5;

/// A synthetic trajectory from t = 0 to t_end with samples every step_s (and at t_end):
/// accel(t) and gravity_along(t) given, thrust along the velocity, vacuum, no drag.
template <typename A, typename G>
std::vector<LossSample> synthetic(double t_end, double step_s, A&& accel, G&& gravity) {
  std::vector<LossSample> out;
  for (double t = 0.0; t < t_end; t += step_s) {
    out.push_back({t, accel(t), 0.0, 1.0, 0.0, gravity(t)});
  }
  out.push_back({t_end, accel(t_end), 0.0, 1.0, 0.0, gravity(t_end)});
  return out;
}

LossStage vacuum_stage(double c_m_s, double eps) {
  return {c_m_s / k_g0, c_m_s / k_g0, eps, 1.0, 0.3, 1.0};
}

TEST(StagingLosses, NoDragNoGravityIsLevelOneToTheKilogram) {
  // a(t) = 10 + 0.1 t m/s^2, linear: the trapezoid rule integrates it exactly. The total
  // int a dt = 10 T + 0.05 T^2 = 6000 m/s gives T.
  const double t_end = 0.5 * (-200.0 + std::sqrt(200.0 * 200.0 + 4.0 * 120000.0));
  const auto accel = [](double t) { return 10.0 + 0.1 * t; };
  const auto none = [](double) { return 0.0; };
  LossStagingProblem p{100.0,
                       {vacuum_stage(1500.0, 1.0 / 11.0), vacuum_stage(1500.0, 1.0 / 11.0)},
                       synthetic(t_end, 1.0, accel, none)};
  const LossStagingResult r = optimize_staging_with_losses(p);
  ASSERT_EQ(r.status, staging::StagingStatus::optimal) << r.message;
  const staging::StagingResult l1 = staging::min_liftoff_mass_staging(
      {100.0, 6000.0, {{1500.0, 1.0 / 11.0}, {1500.0, 1.0 / 11.0}}});
  // The published case (Physics Forums 616513): 39 827 + 1 946 kg, 41 873 kg at lift-off.
  EXPECT_NEAR(r.stages[0].sizing.stage_mass_kg, 39827.0, k_kilogram);
  EXPECT_NEAR(r.stages[1].sizing.stage_mass_kg, 1946.0, k_kilogram);
  EXPECT_NEAR(r.liftoff_mass_kg, 41873.0, k_kilogram);
  // ... and level 1 itself: the staging instant is located to 1e-8 of the 260 s, i.e. the
  // split to ~1e-4 m/s, a few grams on these stages.
  constexpr double k_split_kg = 0.01;
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(r.stages[j].sizing.stage_mass_kg, l1.stages[j].stage_mass_kg, k_split_kg);
    EXPECT_NEAR(r.stages[j].sizing.propellant_kg, l1.stages[j].propellant_kg, k_split_kg);
    EXPECT_NEAR(r.stages[j].velocity_gain_m_s, 3000.0, 1e-3);
    EXPECT_NEAR(r.stages[j].sizing.delta_v_m_s, 3000.0, 1e-3);  // no losses: ideal = gain
    EXPECT_NEAR(
        r.stages[j].gravity_loss_m_s + r.stages[j].drag_loss_m_s + r.stages[j].steering_loss_m_s,
        0.0, 1e-12);
  }
  EXPECT_NEAR(r.total_velocity_m_s, 6000.0, 1e-6);
  // Lambda = dlnG/dV = 1/p of level 1 (the one-sided difference is second order: 1e-6).
  EXPECT_NEAR(r.multiplier_s_m * l1.multiplier, 1.0, 1e-5);
}

TEST(StagingLosses, ThreeUnequalStagesMatchLevelOne) {
  // The level-1 three-stage case: 4 t to 10 km/s, Isp 320/350/390 s, eps 0.12/0.15/0.18, on a
  // constant 20 m/s^2 loss-free trajectory. Three stages need cycles over two instants.
  const auto accel = [](double) { return 20.0; };
  const auto none = [](double) { return 0.0; };
  const std::vector<double> isp{320.0, 350.0, 390.0};
  const std::vector<double> eps{0.12, 0.15, 0.18};
  LossStagingProblem p{4000.0, {}, synthetic(500.0, 1.0, accel, none)};
  staging::StagingProblem l1p{4000.0, 10000.0, {}};
  for (int j = 0; j < 3; ++j) {
    p.stages.push_back(vacuum_stage(isp[j] * k_g0, eps[j]));
    l1p.stages.push_back({isp[j] * k_g0, eps[j]});
  }
  const LossStagingResult r = optimize_staging_with_losses(p);
  const staging::StagingResult l1 = staging::min_liftoff_mass_staging(l1p);
  ASSERT_EQ(r.status, staging::StagingStatus::optimal) << r.message;
  EXPECT_GT(r.iterations, 1);  // observed: a handful of cycles
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(r.stages[j].sizing.stage_mass_kg, l1.stages[j].stage_mass_kg, k_kilogram);
    EXPECT_NEAR(r.stages[j].velocity_gain_m_s, l1.stages[j].delta_v_m_s, 0.05);
  }
  EXPECT_NEAR(r.liftoff_mass_kg, l1.liftoff_mass_kg, k_kilogram);
}

TEST(StagingLosses, VerticalFlightInConstantGravityAgainstClosedForm) {
  // Vertical rise at constant net acceleration a in uniform gravity g, no drag: G = (a + g)/c
  // is constant, each stage's burn time is v_j / a, its gravity loss g v_j / a, and the
  // problem is level 1 with c' = c a / (a + g). Two equal stages take half of V_T each:
  // N = (a + g) V_T / (2 a c), mu = (exp(-N) - eps) / (1 - eps), W_1i = P / mu^2.
  const double a = 15.0;
  const double g = k_g0;
  const double c = 3000.0;
  const double eps = 0.1;
  const double v_t = 6000.0;
  const double t_end = v_t / a;
  LossStagingProblem p{500.0,
                       {vacuum_stage(c, eps), vacuum_stage(c, eps)},
                       synthetic(
                           t_end, 0.5, [&](double) { return a + g; }, [&](double) { return g; })};
  const double n = (a + g) * v_t / (2.0 * a * c);
  const double mu = (std::exp(-n) - eps) / (1.0 - eps);
  // Eq. 55-56 with the true flow shape: here dm/dt = -G m, so eta = N e^-N / (1 - e^-N).
  const double eta = n * std::exp(-n) / (1.0 - std::exp(-n));
  for (LossStage& s : p.stages) s.flow_shape = eta;
  const LossStagingResult r = optimize_staging_with_losses(p);
  ASSERT_EQ(r.status, staging::StagingStatus::optimal) << r.message;
  // Closed form; the optimiser's instant is located to 1e-8 of 400 s.
  constexpr double k_closed_form_rel = 1e-9;
  EXPECT_NEAR(r.liftoff_mass_kg, 500.0 / (mu * mu), k_closed_form_rel * r.liftoff_mass_kg);
  for (const LossStageSizing& s : r.stages) {
    EXPECT_NEAR(s.burnout_s - s.ignition_s, 0.5 * t_end, 1e-5);
    EXPECT_NEAR(s.n_loss, n, 1e-9);
    EXPECT_NEAR(s.velocity_gain_m_s, 0.5 * v_t, 1e-4);
    EXPECT_NEAR(s.gravity_loss_m_s, g * 0.5 * t_end, 1e-4);
    EXPECT_NEAR(s.sizing.delta_v_m_s, c * std::log(s.sizing.mass_ratio), 1e-6);
    EXPECT_NEAR(s.sizing.delta_v_m_s, s.velocity_gain_m_s + s.gravity_loss_m_s, 1e-6);
    EXPECT_NEAR(s.sizing.payload_fraction, mu, 1e-9);
    EXPECT_NEAR(s.burn_time_eq56_s, 0.5 * t_end, 1e-5);  // eq. 56 with the true eta
  }
}

TEST(StagingLosses, EquationFiftyRebuildsTheFlownVehicle) {
  // On a flown HSTE trajectory, staged at the flown instants, eq. 50-53 must give back the
  // masses that flew, and eq. 51/56 its mass flows. The whole last stage is burned (P_n = 1,
  // whatever the end conditions): unburned propellant would be inert mass eq. 52 ignores.
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  const SizingProblem sp = testing::two_stage_sizing_problem();
  const SizingResult l1 = size_by_discrete_descent(sp, &air);
  ASSERT_TRUE(l1.converged) << l1.message;
  const HsteModel model(l1.vehicle, sp.earth, sp.profile, &air);
  HsteControls controls = l1.trajectory.controls;
  controls.last_stage_propellant_fraction = 1.0;
  const std::vector<HsteSample> h = model.fly_sampled(controls, 0.25);
  double t_stage = 0.0;
  for (std::size_t k = 1; k < h.size(); ++k) {
    if (h[k].stage != h[k - 1].stage) t_stage = h[k].t_s;
  }
  const LossStagingProblem p{sp.payload_kg, loss_stages(sp), loss_samples(h)};
  const std::vector<double> instants{t_stage};
  const LossStagingResult r = size_for_staging_times(p, instants);
  ASSERT_EQ(r.status, staging::StagingStatus::optimal) << r.message;
  const HsteStage& s1 = l1.vehicle.stages[0];
  const HsteStage& s2 = l1.vehicle.stages[1];
  // The trapezoid rule on 0.25 s samples of G and J, second order: observed relative error
  // 7e-6 (and 2.7e-7 with 0.05 s samples).
  constexpr double k_quadrature_rel = 2e-5;
  EXPECT_NEAR(r.stages[1].sizing.propellant_kg, s2.propellant_kg,
              k_quadrature_rel * s2.propellant_kg);
  EXPECT_NEAR(r.stages[0].sizing.propellant_kg, s1.propellant_kg,
              k_quadrature_rel * s1.propellant_kg);
  for (int j = 0; j < 2; ++j) {
    const LossStageSizing& s = r.stages[j];
    const double flow = l1.vehicle.stages[j].mass_flow_kg_s;
    EXPECT_NEAR(s.burnout_mass_flow_kg_s, flow, k_quadrature_rel * flow);
    // Eq. 56 (eta = 1) is eq. 55 with eq. 51's flow: t = (W_i - W_b) / (-dW/dt)_b.
    EXPECT_NEAR(s.burn_time_eq56_s, s.sizing.propellant_kg / s.burnout_mass_flow_kg_s,
                1e-9 * s.burn_time_eq56_s);
    // Eq. 50 and the corrected eq. 52 give the same burnout mass.
    const double w_b = s.sizing.initial_mass_kg * std::exp(-s.n_loss) -
                       s.q_loss_kg_m2 * p.stages[j].reference_area_m2;
    EXPECT_NEAR(w_b, s.sizing.initial_mass_kg - s.sizing.propellant_kg,
                1e-9 * s.sizing.initial_mass_kg);
    // The losses account for the difference between ideal and actual speed gain.
    EXPECT_NEAR(s.sizing.delta_v_m_s - s.velocity_gain_m_s,
                s.gravity_loss_m_s + s.drag_loss_m_s + s.steering_loss_m_s, 1e-6);
    EXPECT_GT(s.gravity_loss_m_s, 0.0);
    EXPECT_GT(s.drag_loss_m_s, 0.0);
  }
  EXPECT_GT(r.stages[0].drag_loss_m_s, r.stages[1].drag_loss_m_s);  // drag is a first-stage loss
}

TEST(StagingLosses, IterationConvergesAndTheOptimumBeatsPerturbedSplits) {
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  const SizingProblem sp = testing::two_stage_sizing_problem();
  const LossIterationResult r = size_with_losses(sp, &air);
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_GE(r.history.size(), 2u);
  EXPECT_LE(r.history.size(), 15u);
  // Linear convergence of the fixed point: each change below the last after the first two
  // steps, which move from the level-1 to the level-2 sizing (observed: 2425, 4817, 1672, 253,
  // 83, 20, 4.3, 0.71, 0.098 kg).
  for (std::size_t k = 2; k < r.history.size(); ++k) {
    EXPECT_LT(r.history[k].mass_change_kg, r.history[k - 1].mass_change_kg) << "iteration " << k;
  }
  EXPECT_LT(r.history.back().mass_change_kg, 0.1);
  // At the fixed point the vehicle burns all of its last stage.
  EXPECT_NEAR(r.trajectory.controls.last_stage_propellant_fraction, 1.0, 1e-4);
  EXPECT_NEAR(r.trajectory.flight.final.altitude_m, 200.0e3, 1.0);
  // ... and eq. 56 (eta = 1, constant flow) gives the burn times the re-sized vehicle flies,
  // to the quadrature error of the flows (2e-5, as above) plus the last mass change.
  for (std::size_t j = 0; j < 2; ++j) {
    const HsteStage& st = r.vehicle.stages[j];
    const double flown_s = st.propellant_kg / st.mass_flow_kg_s;
    EXPECT_NEAR(r.staging.stages[j].burn_time_eq56_s, flown_s, 1e-4 * flown_s) << "stage " << j;
  }

  // At the fixed point eq. 50-53 on the final flight rebuild the final vehicle (quadrature
  // error, as above).
  constexpr double k_quadrature_rel = 2e-5;
  for (std::size_t j = 0; j < 2; ++j) {
    const HsteStage& st = r.vehicle.stages[j];
    EXPECT_NEAR(r.staging.stages[j].sizing.propellant_kg, st.propellant_kg,
                k_quadrature_rel * st.propellant_kg);
  }
  // The optimal split with losses beats every shifted split of the same V_T (same c'_j).
  const staging::StagingProblem split = loss_split_problem(sp, r.staging);
  const std::vector<double> dv{r.split.stages[0].delta_v_m_s, r.split.stages[1].delta_v_m_s};
  for (double shift : {-100.0, -10.0, -1.0, 1.0, 10.0, 100.0}) {
    const std::vector<double> other{dv[0] + shift, dv[1] - shift};
    const staging::StagingResult o =
        staging::size_for_velocity_split(sp.payload_kg, other, split.stages);
    ASSERT_EQ(o.status, staging::StagingStatus::optimal) << o.message;
    EXPECT_GT(o.liftoff_mass_kg, r.split.liftoff_mass_kg) << "shift " << shift << " m/s";
  }
  // Both vehicles reach the same orbit; the split that knows the losses is lighter (observed
  // 42 421 kg against 48 520 kg: stage 1 loses 43 % of its speed gain to gravity and drag,
  // stage 2 only 9 %, so velocity moves to stage 2).
  EXPECT_LT(r.split.liftoff_mass_kg, r.level1.staging.liftoff_mass_kg);
  EXPECT_GT(r.split.stages[1].delta_v_m_s, r.level1.staging.stages[1].delta_v_m_s);
}

TEST(StagingLosses, InfeasibleSplitIsAStatusAndBadInputThrows) {
  const auto accel = [](double) { return 20.0; };
  const auto none = [](double) { return 0.0; };
  // 10 km/s with one-stage capacity c ln(1/eps) = 1500 ln 11 = 3.6 km/s per stage: infeasible.
  LossStagingProblem p{100.0,
                       {vacuum_stage(1500.0, 1.0 / 11.0), vacuum_stage(1500.0, 1.0 / 11.0)},
                       synthetic(500.0, 1.0, accel, none)};
  const LossStagingResult r = optimize_staging_with_losses(p);
  EXPECT_EQ(r.status, staging::StagingStatus::infeasible_velocity);
  EXPECT_TRUE(r.stages.empty());
  EXPECT_EQ(r.liftoff_mass_kg, 0.0);
  EXPECT_FALSE(r.message.empty());
  p.stages[1].structural_ratio = -0.1;
  try {
    optimize_staging_with_losses(p);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "stages[1].structural_ratio");
  }
  p.stages[1].structural_ratio = 0.1;
  const std::vector<double> backwards{600.0};
  EXPECT_THROW(size_for_staging_times(p, backwards), InputError);
}

}  // namespace
}  // namespace simspace::hste
