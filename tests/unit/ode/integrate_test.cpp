/// The integration loop: event location, event directions, periodic output, stop reasons.

#include "simspace/ode/integrate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ode_test_problems.hpp"
#include "simspace/core/error.hpp"

namespace simspace::ode {
namespace {

using testing::FallingBall;

constexpr double k_h0_m = 100.0;  // drop height
constexpr double k_event_tol_s = 1e-9;
// Every method but Euler integrates a ball exactly (the solution is a quadratic, inside each
// method's and each dense output's polynomial degree), so the located time may differ from the
// analytic one only by the bracket width and roundoff of t ~ 4.5 s.
constexpr double k_roundoff_s = 1e-12;

Event ground() {
  return Event{"ground", [](double, const VecX& x) { return x[0]; }, Direction::falling};
}

TEST(Integrate, LocatesGroundImpactForEveryMethod) {
  const double t_impact = std::sqrt(2.0 * k_h0_m / FallingBall::k_g);
  for (std::string_view name : stepper_names()) {
    if (name == "euler") continue;  // first order: not exact on a quadratic
    FallingBall ball;
    StepperOptions so;
    so.step_s = 0.3;
    auto stepper = make_stepper(name, so);
    stepper->initialize(ball, 0.0, VecX{{k_h0_m, 0.0}});
    const Event events[] = {ground()};
    IntegrateOptions io;
    io.t_end = 100.0;
    io.event_time_tol_s = k_event_tol_s;
    const IntegrateResult r = integrate(ball, *stepper, events, io);
    ASSERT_EQ(r.reason, IntegrateResult::Reason::event) << name;
    EXPECT_EQ(r.event_index, 0);
    EXPECT_NEAR(r.t, t_impact, k_event_tol_s + k_roundoff_s) << name;
    // The far side of the crossing: the condition holds at the returned state.
    EXPECT_LE(r.x[0], 0.0) << name;
    EXPECT_GE(r.t, stepper->t_previous());
    EXPECT_LE(r.t, stepper->t());
  }
}

TEST(Integrate, EarliestOfSeveralEventsWins) {
  FallingBall ball;
  auto stepper = make_stepper("rk4", StepperOptions{.step_s = 1.0});
  stepper->initialize(ball, 0.0, VecX{{k_h0_m, 0.0}});
  // Both cross within the same 1 s step (t = 4.04 s and 4.32 s).
  const Event events[] = {
      ground(),
      Event{"20 m", [](double, const VecX& x) { return x[0] - 20.0; }, Direction::falling},
  };
  const IntegrateResult r = integrate(ball, *stepper, events, IntegrateOptions{.t_end = 100.0});
  ASSERT_EQ(r.reason, IntegrateResult::Reason::event);
  EXPECT_EQ(r.event_index, 1);
  EXPECT_NEAR(r.t, std::sqrt(2.0 * 80.0 / FallingBall::k_g), k_event_tol_s + k_roundoff_s);
}

// A ball thrown up from 10 m at 5 m/s: g = h - 5 is positive at the start, rises, then falls
// through zero at t = (5 + sqrt(25 + 2 g 5)) / g.
TEST(Integrate, DirectionSelectsCrossings) {
  const double t_cross = (5.0 + std::sqrt(25.0 + 2.0 * FallingBall::k_g * 5.0)) / FallingBall::k_g;
  auto g = [](double, const VecX& x) { return x[0] - 5.0; };
  for (Direction dir : {Direction::rising, Direction::falling, Direction::either}) {
    FallingBall ball;
    auto stepper = make_stepper("dopri5", {});
    stepper->initialize(ball, 0.0, VecX{{10.0, 5.0}});
    const Event events[] = {Event{"5 m", g, dir}};
    const IntegrateResult r = integrate(ball, *stepper, events, IntegrateOptions{.t_end = 3.0});
    if (dir == Direction::rising) {
      EXPECT_EQ(r.reason, IntegrateResult::Reason::reached_end);  // the falling crossing
      EXPECT_EQ(r.t, 3.0);
    } else {
      ASSERT_EQ(r.reason, IntegrateResult::Reason::event);
      EXPECT_NEAR(r.t, t_cross, k_event_tol_s + k_roundoff_s);
    }
  }
}

TEST(Integrate, EventExactlyZeroAtStartDoesNotRetrigger) {
  FallingBall ball;
  auto stepper = make_stepper("rk4", {});
  // Restart at the root of the previous phase's event (g = 0 exactly), still moving down.
  stepper->initialize(ball, 0.0, VecX{{5.0, -1.0}});
  const Event events[] = {
      Event{"5 m", [](double, const VecX& x) { return x[0] - 5.0; }, Direction::falling}};
  const IntegrateResult r = integrate(ball, *stepper, events, IntegrateOptions{.t_end = 0.5});
  EXPECT_EQ(r.reason, IntegrateResult::Reason::reached_end);
}

TEST(Integrate, AnEventThatCountsLeavingItsRootFiresAtTheStartOfACallThatSinks) {
  FallingBall ball;
  auto stepper = make_stepper("rk4", {});
  // A ball standing on the ground (and one a rounding below it) that starts to sink: the
  // ground event fires at the call's start, not never.
  for (const double h0_m : {0.0, -1e-12}) {
    stepper->initialize(ball, 2.0, VecX{{h0_m, 0.0}});
    Event on_ground = ground();
    on_ground.counts_leaving_root = true;
    const Event events[] = {on_ground};
    const IntegrateResult r = integrate(ball, *stepper, events, IntegrateOptions{.t_end = 3.0});
    EXPECT_EQ(r.reason, IntegrateResult::Reason::event) << h0_m;
    EXPECT_EQ(r.t, 2.0) << h0_m;
  }
  // The same ball thrown up from the ground: it leaves the root on the before side.
  stepper->initialize(ball, 2.0, VecX{{0.0, 30.0}});
  Event on_ground = ground();
  on_ground.counts_leaving_root = true;
  const Event events[] = {on_ground};
  const IntegrateResult up = integrate(ball, *stepper, events, IntegrateOptions{.t_end = 3.0});
  EXPECT_EQ(up.reason, IntegrateResult::Reason::reached_end);
}

TEST(Integrate, RestartAfterEventGoesOn) {
  // Bounce: at impact reverse the speed and re-initialize; the next impact comes 2 v / g later.
  FallingBall ball;
  auto stepper = make_stepper("cowell8", StepperOptions{.step_s = 0.1});
  stepper->initialize(ball, 0.0, VecX{{k_h0_m, 0.0}});
  const Event events[] = {ground()};
  IntegrateResult r = integrate(ball, *stepper, events, IntegrateOptions{.t_end = 100.0});
  ASSERT_EQ(r.reason, IntegrateResult::Reason::event);
  const double t1 = r.t;
  VecX bounced = r.x;
  bounced[1] = -bounced[1];
  stepper->initialize(ball, r.t, bounced);
  r = integrate(ball, *stepper, events, IntegrateOptions{.t_end = 100.0});
  ASSERT_EQ(r.reason, IntegrateResult::Reason::event);
  EXPECT_NEAR(r.t - t1, 2.0 * bounced[1] / FallingBall::k_g, 2 * (k_event_tol_s + k_roundoff_s));
}

TEST(Integrate, ObserverAtExactIntervalTimesAndAtTheEnd) {
  testing::OscillatorAndDecay sys;
  constexpr double k_t0 = 0.25, k_interval = 0.1, k_t_end = 1.25;
  auto stepper = make_stepper("rk4", StepperOptions{.step_s = 0.03});
  stepper->initialize(sys, k_t0, testing::OscillatorAndDecay::exact(k_t0));
  std::vector<double> times;
  double worst = 0.0;
  IntegrateOptions io{.t_end = k_t_end, .output_interval_s = k_interval};
  io.observer = [&](double t, const VecX& x) {
    times.push_back(t);
    worst = std::max(worst, (x - testing::OscillatorAndDecay::exact(t)).lpNorm<Eigen::Infinity>());
  };
  const IntegrateResult r = integrate(sys, *stepper, {}, io);
  EXPECT_EQ(r.reason, IntegrateResult::Reason::reached_end);
  // t0 + k * interval for k = 0 .. 9, then the end (k = 10 lands on it: one call).
  ASSERT_EQ(times.size(), 11u);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(times[k], k_t0 + k * k_interval) << k;
  EXPECT_EQ(times.back(), k_t_end);
  // RK4 at h = 0.03 with Hermite output: errors ~ h^4 = 8e-7 times the solution's scale.
  constexpr double k_dense_tol = 1e-6;
  EXPECT_LE(worst, k_dense_tol);
  EXPECT_EQ(r.steps, stepper->steps_accepted());
}

TEST(Integrate, NanStopsTheRunNamingTheTime) {
  testing::TurnsNan sys(0.5);
  auto stepper = make_stepper("trapezoid", StepperOptions{.step_s = 0.1});
  stepper->initialize(sys, 0.0, VecX::Ones(1));
  try {
    integrate(sys, *stepper, {}, IntegrateOptions{.t_end = 1.0});
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("t = 0.6"), std::string::npos) << e.what();
  }
}

TEST(Integrate, StopsAtMaxStepsAndChecksOptions) {
  FallingBall ball;
  auto stepper = make_stepper("euler", StepperOptions{.step_s = 0.1});
  stepper->initialize(ball, 0.0, VecX{{k_h0_m, 0.0}});
  const IntegrateResult r =
      integrate(ball, *stepper, {}, IntegrateOptions{.t_end = 10.0, .max_steps = 5});
  EXPECT_EQ(r.reason, IntegrateResult::Reason::max_steps);
  EXPECT_EQ(r.steps, 5);
  EXPECT_THROW(integrate(ball, *stepper, {}, IntegrateOptions{.t_end = 0.0}), InputError);
  EXPECT_THROW(integrate(ball, *stepper, {}, IntegrateOptions{.t_end = 5.0, .event_time_tol_s = 0}),
               InputError);
}

}  // namespace
}  // namespace simspace::ode
