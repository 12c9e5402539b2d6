/// Efficiency on the Kepler problem (mu = 1, a = 1, e = 0.1, 10 revolutions from periapsis):
/// right-hand-side evaluations against the relative energy error at the end, for every method
/// over a sweep of steps or tolerances. The table printed here is the one in
/// docs/integrators.md; the tests assert the orders, costs and budgets it shows.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "ode_test_problems.hpp"
#include "simspace/ode/stepper.hpp"

namespace simspace::ode {
namespace {

using testing::Kepler;

constexpr double k_eccentricity = 0.1;
constexpr double k_revolutions = 10.0;
constexpr double k_t_end = 2.0 * std::numbers::pi * k_revolutions;
// The accuracy at which the two methods are compared (the brief's target).
constexpr double k_target_energy_error = 1e-10;

struct KeplerRun {
  long evaluations = 0;
  long steps = 0;
  double energy_error = 0.0;  // |E(T) - E(0)| / |E(0)|
};

KeplerRun run(std::string_view name, const StepperOptions& options) {
  Kepler sys;
  auto stepper = make_stepper(name, options);
  const VecX x0 = Kepler::periapsis(k_eccentricity);
  stepper->initialize(sys, 0.0, x0);
  while (stepper->t() < k_t_end) stepper->step(sys, k_t_end);
  const double e0 = Kepler::energy(x0);
  return KeplerRun{stepper->evaluations(), stepper->steps_accepted(),
                   std::abs((Kepler::energy(stepper->x()) - e0) / e0)};
}

StepperOptions fixed(double steps_per_rev) {
  StepperOptions o;
  o.step_s = 2.0 * std::numbers::pi / steps_per_rev;
  return o;
}

StepperOptions tolerance(double tol) {
  StepperOptions o;
  o.step_s = 0.01;
  o.abs_tol = tol;
  o.rel_tol = tol;
  return o;
}

/// Smallest evaluation count at which `name` (fixed step) reaches the target energy error,
/// sweeping steps per revolution up by 2^(1/4).
KeplerRun cheapest_reaching_target(std::string_view name) {
  for (double n = 16.0; n < 1e5; n *= std::pow(2.0, 0.25)) {
    const KeplerRun r = run(name, fixed(std::round(n)));
    if (r.energy_error <= k_target_energy_error) return r;
  }
  return KeplerRun{-1, -1, 1.0};
}

// Fixed-step methods: the order the docs claim, the order at which the energy error falls,
// the steps per revolution n of a halving n -> 2n inside the asymptotic range (errors well
// below 1, well above roundoff 1e-15) and the evaluations per step.
//
// Energy order: on an oscillation y' = i w y a method of order p has |R(i w h)|^2 - 1 ~ h^(p+2)
// per step when p is even (the h^(p+1) term of the error is then orthogonal to y) and ~ h^(p+1)
// when p is odd; over T/h steps the energy error is O(h^(p+1)) for trapezoid, rk4, rkg4 and
// O(h) for euler. Cowell's PECE sits 0.5-1 above its order (order test), measured 8.95 here.
struct FixedStepCase {
  const char* name;
  double order;
  double energy_order;
  double steps_per_rev;
  int evaluations_per_step;
};
const FixedStepCase k_fixed_cases[] = {{"euler", 1, 1, 16384.0, 1},
                                       {"trapezoid", 2, 3, 256.0, 2},
                                       {"rk4", 4, 5, 128.0, 4},
                                       {"rkg4", 4, 5, 128.0, 4},
                                       {"cowell8", 8, 9, 32.0, 2}};

// log2(err(n) / err(2n)) against the energy order (measured 0.94, 2.99, 5.00, 5.01, 8.95): the
// slack covers the O(h) approach to the asymptote (euler's is slowest). A method one order
// lower than claimed falls a whole order (an odd order p - 1 loses the extra order too, so
// rk4 of order 3 would show 3), far outside it.
constexpr double k_energy_order_slack = 0.3;
// Cowell's starter (dopri5 at tight tolerances onto the first six grid points): "a few
// hundred to ~1000 evaluations per (re)start" (docs/integrators.md).
constexpr long k_max_starter_evaluations = 1000;

// Adaptive methods at tolerance 1e-10: the energy error each must reach (100 tol) and the
// evaluations it may spend (measured 9.99e-10 / 15786, 5.74e-9 / 8515, 9.42e-10 / 2852). The
// budgets are 1.25 times the measured counts: a step sequence may shift a little with the
// compiler, but a method whose local error were one order lower would need about
// 1e10^(1/p - 1/(p+1)) times more steps, 3.2 for p = 5 and 1.4 for Cowell's p = 8; a lost
// Richardson extrapolation or a wrong error estimate shows in the error bound instead.
struct AdaptiveCase {
  const char* name;
  double max_energy_error;
  long max_evaluations;
};
constexpr double k_adaptive_tol = 1e-10;
const AdaptiveCase k_adaptive_cases[] = {
    {"rkg4_variable", 1e-8, 20000}, {"dopri5", 1e-8, 11000}, {"cowell8_variable", 1e-8, 3600}};

void print_row(const char* name, const std::string& setting, const KeplerRun& r) {
  std::printf("| %s | %s | %ld | %ld | %.2e |\n", name, setting.c_str(), r.steps, r.evaluations,
              r.energy_error);
}

void print_table() {
  std::printf("| method | setting | steps | evaluations | relative energy error |\n");
  std::printf("|---|---|---:|---:|---:|\n");
  for (const char* name : {"euler", "trapezoid", "rk4", "rkg4", "cowell8"}) {
    for (double n : {32.0, 64.0, 128.0, 256.0, 512.0, 1024.0}) {
      char setting[32];
      std::snprintf(setting, sizeof setting, "%g steps/rev", n);
      print_row(name, setting, run(name, fixed(n)));
    }
  }
  for (const char* name : {"rkg4_variable", "dopri5", "cowell8_variable"}) {
    for (double tol : {1e-6, 1e-8, 1e-10, 1e-12}) {
      char setting[32];
      std::snprintf(setting, sizeof setting, "tol %g", tol);
      print_row(name, setting, run(name, tolerance(tol)));
    }
  }
}

/// The energy error falls at least at the claimed order when the step halves, and the
/// evaluations are what the method costs per step.
void expect_fixed_step_claims(const FixedStepCase& c) {
  const KeplerRun coarse = run(c.name, fixed(c.steps_per_rev));
  const KeplerRun fine = run(c.name, fixed(2.0 * c.steps_per_rev));
  const double observed = std::log2(coarse.energy_error / fine.energy_error);
  std::printf("%s: %g -> %g steps/rev, energy error %.3e -> %.3e, observed order %.2f\n", c.name,
              c.steps_per_rev, 2.0 * c.steps_per_rev, coarse.energy_error, fine.energy_error,
              observed);
  EXPECT_GE(observed, c.energy_order - k_energy_order_slack)
      << c.name << " (order " << c.order << ")";
  const long per_step = c.evaluations_per_step * fine.steps;
  if (std::string_view(c.name) == "cowell8") {
    EXPECT_GT(fine.evaluations, per_step) << "the starter costs evaluations";
    EXPECT_LE(fine.evaluations, per_step + k_max_starter_evaluations);
  } else {
    EXPECT_EQ(fine.evaluations, per_step + 1) << c.name << ": f(t0, x0) once, then per step";
  }
}

TEST(Kepler, EvaluationsAgainstEnergyError) {
  print_table();
  for (const FixedStepCase& c : k_fixed_cases) expect_fixed_step_claims(c);
  for (const AdaptiveCase& c : k_adaptive_cases) {
    const KeplerRun r = run(c.name, tolerance(k_adaptive_tol));
    EXPECT_LE(r.energy_error, c.max_energy_error) << c.name;
    EXPECT_LE(r.evaluations, c.max_evaluations) << c.name;
  }
}

TEST(Kepler, CowellReachesTheTargetWithFewerEvaluationsThanRk4) {
  const KeplerRun rk4 = cheapest_reaching_target("rk4");
  const KeplerRun cowell = cheapest_reaching_target("cowell8");
  std::printf(
      "energy error <= %g: rk4 %ld evaluations (%ld steps, %.2e), cowell8 %ld "
      "evaluations (%ld steps, %.2e)\n",
      k_target_energy_error, rk4.evaluations, rk4.steps, rk4.energy_error, cowell.evaluations,
      cowell.steps, cowell.energy_error);
  ASSERT_GT(rk4.evaluations, 0) << "rk4 never reached the target";
  ASSERT_GT(cowell.evaluations, 0) << "cowell8 never reached the target";
  EXPECT_LT(cowell.evaluations, rk4.evaluations);
}

// On an orbit of eccentricity 0.9 the step must shrink ~100 times at periapsis: the variable
// Cowell gets there by halving (rejections) and back by doubling.
TEST(Kepler, VariableCowellHalvesAndDoublesOnAnEccentricOrbit) {
  constexpr double k_tol = 1e-8;
  // The step range over one orbit must span at least this ratio (measured ~200): a method
  // that never halved or never doubled would stay at its first step.
  constexpr double k_min_step_ratio = 32.0;
  // Global energy error over 3 revolutions per unit local tolerance (measured 85): the local
  // errors of ~700 steps add up, most near periapsis.
  constexpr double k_max_error_per_tol = 300.0;
  Kepler sys;
  StepperOptions o = tolerance(k_tol);
  auto stepper = make_stepper("cowell8_variable", o);
  const VecX x0 = Kepler::periapsis(0.9);
  stepper->initialize(sys, 0.0, x0);
  const double t_end = 3.0 * 2.0 * std::numbers::pi;
  double h_min = 1e9, h_max = 0.0;
  while (stepper->t() < t_end) {
    stepper->step(sys, t_end);
    if (stepper->t() == t_end) break;  // the last step is shortened onto t_end
    const double h = stepper->t() - stepper->t_previous();
    h_min = std::min(h_min, h);
    h_max = std::max(h_max, h);
  }
  const double e0 = Kepler::energy(x0);
  const double error = std::abs((Kepler::energy(stepper->x()) - e0) / e0);
  std::printf(
      "e = 0.9, tol %g: steps %ld, rejected %ld, evaluations %ld, h %.3g .. %.3g, "
      "energy error %.2e\n",
      k_tol, stepper->steps_accepted(), stepper->steps_rejected(), stepper->evaluations(), h_min,
      h_max, error);
  EXPECT_GT(stepper->steps_rejected(), 0);
  EXPECT_GE(h_max / h_min, k_min_step_ratio);
  EXPECT_LE(error, k_max_error_per_tol * k_tol);
}

}  // namespace
}  // namespace simspace::ode
