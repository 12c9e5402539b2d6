/// Forward sensitivities of the rk4 solution (sensitivity.hpp): against closed forms where
/// the discrete solution is exact, and against central differences of integrate() runs with
/// the same step through a free end time, a jump at a phase switch, an event located on the
/// dense output and a path maximum on the output grid.

#include "simspace/ode/sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <span>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/ode/autodiff_system.hpp"
#include "simspace/ode/methods.hpp"

namespace simspace::ode {
namespace {

using std::exp;
using std::sin;
using std::cos;
using std::sqrt;

/// Central differences of smooth fixed-step runs at a relative step of 1e-5 err by ~1e-10
/// (truncation) and ~1e-11 (rounding of values ~1e2 over 2e-5), far inside this.
constexpr double k_fd_rel_tol = 1e-6;
constexpr double k_fd_rel_step = 1e-5;
/// Where the rk4 solution and its dense output are exact (a quadratic), the derivatives are
/// exact to the rounding of a few hundred operations.
constexpr double k_exact_rel_tol = 1e-12;
/// Event brackets for the references: much finer than the effects differenced.
constexpr double k_event_tol_s = 1e-13;

/// Expects |a - b| <= tol * max(|b|, floor) per entry.
void expect_near_rel(const RowVecX& a, const RowVecX& b, double tol, double floor,
                     const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    EXPECT_NEAR(a[j], b[j], tol * std::max(std::abs(b[j]), floor)) << what << " column " << j;
  }
}

/// d F / d p by central differences at relative step k_fd_rel_step.
RowVecX central_differences(const std::function<double(const VecX&)>& f, const VecX& p) {
  RowVecX out(p.size());
  for (Eigen::Index j = 0; j < p.size(); ++j) {
    const double h = k_fd_rel_step * std::max(std::abs(p[j]), 1.0);
    VecX hi = p, lo = p;
    hi[j] += h;
    lo[j] -= h;
    out[j] = (f(hi) - f(lo)) / (2.0 * h);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// A projectile in a uniform field: rk4 and the cubic dense output are exact on a quadratic,
// so the time of flight t_e = 2 v0 / g and its derivatives are known exactly.

struct Projectile {
  int dimension() const { return 2; }
  template <class T>
  void operator()(const T&, const VecT<T>& x, const VecT<T>& p, VecT<T>& dxdt) const {
    dxdt[0] = x[1];
    dxdt[1] = -p[0];  // p = (g, v0)
  }
};

TEST(Sensitivity, TimeOfFlightOfAProjectileIsExact) {
  const VecX p{{9.81, 30.0}};  // g [m/s^2], v0 [m/s]
  AutoDiffSystem<Projectile> sys(Projectile{}, p);
  TangentPoint start = TangentPoint::fixed(0.0, VecX{{0.0, p[1]}}, 2);
  start.dx(1, 1) = 1.0;  // x(0) = (0, v0)
  const SensitivityEvent events[] = {autodiff_event(
      "ground", [](const auto&, const auto& x, const auto&) { return x[0]; }, p,
      Direction::falling)};
  SensitivityOptions o;
  o.step_s = 0.37;  // no step lands on the root
  o.t_end = 100.0;
  const SensitivityResult r = integrate_rk4_sensitivities(sys, start, events, o);
  ASSERT_EQ(r.reason, IntegrateResult::Reason::event);
  const double g = p[0], v0 = p[1];
  EXPECT_NEAR(r.end.t, 2.0 * v0 / g, 1e-12);
  // t_e = 2 v0 / g: dt/dg = -2 v0 / g^2, dt/dv0 = 2 / g. v(t_e) = -v0: dv/dg = 0, dv/dv0 = -1.
  expect_near_rel(r.end.dt, RowVecX{{-2.0 * v0 / (g * g), 2.0 / g}}, k_exact_rel_tol, 1.0,
                  "dt_e/dp");
  expect_near_rel(r.end.dx.row(1), RowVecX{{0.0, -1.0}}, k_exact_rel_tol, 1.0, "dv_e/dp");
  // On the ground whatever p: x stays 0 (dx_e = H_p + H_t dt_e, the two cancel).
  expect_near_rel(r.end.dx.row(0), RowVecX{{0.0, 0.0}}, k_exact_rel_tol, 1.0, "dx_e/dp");
}

// ---------------------------------------------------------------------------------------
// A forced decay with a free end time T: the last step lands on T, so its size depends on p.

struct ForcedDecay {
  int dimension() const { return 1; }
  template <class T>
  void operator()(const T& t, const VecT<T>& x, const VecT<T>& p, VecT<T>& dxdt) const {
    dxdt[0] = -p[0] * x[0] + p[1] * sin(t);  // p = (a, b, x0, T)
  }
};

constexpr double k_decay_step_s = 0.07;

/// x(T) from integrate() with rk4 at k_decay_step_s: the function the derivatives are of.
double decay_end(const VecX& p) {
  AutoDiffSystem<ForcedDecay> sys(ForcedDecay{}, p);
  StepperOptions so;
  so.step_s = k_decay_step_s;
  auto rk4 = make_rk4(so);
  rk4->initialize(sys, 0.0, VecX{{p[2]}});
  IntegrateOptions io;
  io.t_end = p[3];
  return integrate(sys, *rk4, {}, io).x[0];
}

TEST(Sensitivity, AFreeEndTimeAndAnInitialStateMatchCentralDifferencesOfTheSameRuns) {
  const VecX p{{0.8, 2.0, 3.0, 4.321}};
  AutoDiffSystem<ForcedDecay> sys(ForcedDecay{}, p);
  TangentPoint start = TangentPoint::fixed(0.0, VecX{{p[2]}}, 4);
  start.dx(0, 2) = 1.0;
  SensitivityOptions o;
  o.step_s = k_decay_step_s;
  o.t_end = p[3];
  o.dt_end = RowVecX{{0.0, 0.0, 0.0, 1.0}};
  const SensitivityResult r = integrate_rk4_sensitivities(sys, start, {}, o);
  // The nominal solution is integrate()'s to the bit.
  EXPECT_EQ(r.end.x[0], decay_end(p));
  EXPECT_EQ(r.end.t, p[3]);
  EXPECT_EQ(r.steps, 62);  // 61 whole steps and the one landing on T
  expect_near_rel(r.end.dx.row(0), central_differences(decay_end, p), k_fd_rel_tol, 1e-3,
                  "dx(T)/dp");
  // d x(T) / dT is the slope at T (the last step's length moves with T): -a x + b sin T.
  EXPECT_NEAR(r.end.dx(0, 3), -p[0] * r.end.x[0] + p[1] * std::sin(p[3]), 1e-4);
}

// ---------------------------------------------------------------------------------------
// A two-phase ascent over a flat earth: a powered phase with a pitch programme and drag ends
// at a free burn time; a dry mass is dropped; a coast ends at apogee (an event on the dense
// output). p = (thrust, mass flow, burn time, pitch rate, dropped mass, drag factor).

constexpr double k_g = 9.80665;
constexpr double k_scale_height_m = 7200.0;
constexpr double k_ascent_step_s = 0.5;
constexpr double k_grid_s = 1.0;

template <class T>
T density(const T& y) {
  return 1.225 * exp(-y / k_scale_height_m);
}

/// State (x, y, vx, vy, m); drag D = k rho |v| v (k = CD S / 2 [m^2]).
template <class T>
void ballistic(const VecT<T>& x, const T& k, VecT<T>& dxdt) {
  const T speed = sqrt(x[2] * x[2] + x[3] * x[3]);
  const T drag_per_mass = k * density(x[1]) * speed / x[4];
  dxdt[0] = x[2];
  dxdt[1] = x[3];
  dxdt[2] = -drag_per_mass * x[2];
  dxdt[3] = -drag_per_mass * x[3] - k_g;
  dxdt[4] = T(0.0);
}

struct Powered {
  int dimension() const { return 5; }
  template <class T>
  void operator()(const T& t, const VecT<T>& x, const VecT<T>& p, VecT<T>& dxdt) const {
    ballistic(x, p[5], dxdt);
    const T pitch = 0.5 * M_PI - p[3] * t;  // from the vertical, pitching over at p[3]
    dxdt[2] += p[0] * cos(pitch) / x[4];
    dxdt[3] += p[0] * sin(pitch) / x[4];
    dxdt[4] = -p[1];
  }
};

struct Coast {
  int dimension() const { return 5; }
  template <class T>
  void operator()(const T&, const VecT<T>& x, const VecT<T>& p, VecT<T>& dxdt) const {
    ballistic(x, p[5], dxdt);
  }
};

struct DropMass {
  template <class T>
  void operator()(const T&, const VecT<T>& x, const VecT<T>& p, VecT<T>& out) const {
    out = x;
    out[4] = x[4] - p[4];
  }
};

template <class T>
T dynamic_pressure(const VecT<T>& x) {
  return 0.5 * density(x[1]) * (x[2] * x[2] + x[3] * x[3]);
}

const VecX& ascent_parameters() {
  static const VecX p{{60e3, 12.0, 60.0, 0.012, 500.0, 0.35}};
  return p;
}
/// Just off the pad: at rest the speed sqrt(vx^2 + vy^2) has no derivative.
VecX ascent_start() { return VecX{{0.0, 1.0, 0.0, 5.0, 2000.0}}; }

/// What the references and the sensitivities compare: apogee altitude, downrange, time, and
/// the largest dynamic pressure on the 1 s grid.
struct AscentEnd {
  double altitude_m = 0, downrange_m = 0, time_s = 0, max_q_pa = 0;
};

/// The ascent flown with integrate(), as a phase sequence flies it.
AscentEnd fly_ascent(const VecX& p) {
  AscentEnd out;
  auto observe = [&](double, const VecX& x) {
    out.max_q_pa = std::max(out.max_q_pa, dynamic_pressure<double>(x));
  };
  StepperOptions so;
  so.step_s = k_ascent_step_s;
  AutoDiffSystem<Powered> powered(Powered{}, p);
  auto rk4 = make_rk4(so);
  rk4->initialize(powered, 0.0, ascent_start());
  IntegrateOptions io;
  io.t_end = p[2];
  io.output_interval_s = k_grid_s;
  io.output_origin_s = 0.0;
  io.observer = observe;
  IntegrateResult burn = integrate(powered, *rk4, {}, io);
  VecX x = burn.x;
  x[4] -= p[4];
  AutoDiffSystem<Coast> coast(Coast{}, p);
  rk4->initialize(coast, burn.t, x);
  const Event apogee{"apogee", [](double, const VecX& s) { return s[3]; }, Direction::falling};
  io.t_end = 1e4;
  io.event_time_tol_s = k_event_tol_s;
  const IntegrateResult top = integrate(coast, *rk4, std::span<const Event>(&apogee, 1), io);
  out.altitude_m = top.x[1];
  out.downrange_m = top.x[0];
  out.time_s = top.t;
  return out;
}

TEST(Sensitivity, ATwoPhaseAscentMatchesCentralDifferencesOfTheSameRuns) {
  const VecX& p = ascent_parameters();
  const int m = static_cast<int>(p.size());
  double max_q = -1.0;
  RowVecX d_max_q;
  SensitivityOptions o;
  o.step_s = k_ascent_step_s;
  o.output_interval_s = k_grid_s;
  o.output_origin_s = 0.0;
  o.observer = [&](const TangentPoint& s) {
    const double q = dynamic_pressure<double>(s.x);
    if (q > max_q) {
      max_q = q;
      d_max_q = total_derivative(
          [](const auto&, const auto& x, const auto&) { return dynamic_pressure(x); }, s, p);
    }
  };
  AutoDiffSystem<Powered> powered(Powered{}, p);
  o.t_end = p[2];
  o.dt_end = RowVecX::Unit(m, 2);
  const SensitivityResult burn =
      integrate_rk4_sensitivities(powered, TangentPoint::fixed(0.0, ascent_start(), m), {}, o);
  const TangentPoint dropped = apply_jump(DropMass{}, burn.end, p);
  AutoDiffSystem<Coast> coast(Coast{}, p);
  const SensitivityEvent apogee[] = {autodiff_event(
      "apogee", [](const auto&, const auto& x, const auto&) { return x[3]; }, p,
      Direction::falling)};
  o.t_end = 1e4;
  o.dt_end = RowVecX();
  o.event_time_tol_s = k_event_tol_s;
  const SensitivityResult top = integrate_rk4_sensitivities(coast, dropped, apogee, o);
  ASSERT_EQ(top.reason, IntegrateResult::Reason::event);

  const AscentEnd nominal = fly_ascent(p);
  EXPECT_EQ(top.end.x[1], nominal.altitude_m);  // the same solution to the bit
  EXPECT_EQ(max_q, nominal.max_q_pa);
  EXPECT_GT(nominal.altitude_m, 20e3);  // a real ascent: drag, pitch-over and coast matter
  EXPECT_GT(nominal.downrange_m, 10e3);

  auto of = [](double AscentEnd::*field) {
    return [field](const VecX& q) { return fly_ascent(q).*field; };
  };
  expect_near_rel(top.end.dx.row(1), central_differences(of(&AscentEnd::altitude_m), p),
                  k_fd_rel_tol, 1e-2, "apogee altitude");
  expect_near_rel(top.end.dx.row(0), central_differences(of(&AscentEnd::downrange_m), p),
                  k_fd_rel_tol, 1e-2, "downrange");
  expect_near_rel(top.end.dt, central_differences(of(&AscentEnd::time_s), p), k_fd_rel_tol,
                  1e-4, "apogee time");
  expect_near_rel(d_max_q, central_differences(of(&AscentEnd::max_q_pa), p), k_fd_rel_tol, 1e-2,
                  "maximum dynamic pressure");
  // One run: 4 tangent evaluations a step and one per start.
  EXPECT_EQ(burn.evaluations, 4 * burn.steps + 1);
}

TEST(Sensitivity, AtApogeeTheVerticalSpeedHasNoDerivative) {
  // The event-time term of dx_e = dH + H_t dt_e at work: vy = 0 at apogee whatever p, so its
  // total derivative vanishes although the apogee time moves.
  const VecX& p = ascent_parameters();
  const int m = static_cast<int>(p.size());
  AutoDiffSystem<Coast> coast(Coast{}, p);
  TangentPoint start = TangentPoint::fixed(0.0, VecX{{0.0, 1000.0, 300.0, 400.0, 1500.0}}, m);
  start.dx(3, 5) = 1.0;  // a start whose vertical speed moves with p[5]
  const SensitivityEvent with_time[] = {autodiff_event(
      "apogee", [](const auto&, const auto& x, const auto&) { return x[3]; }, p,
      Direction::falling)};
  SensitivityOptions o;
  o.step_s = k_ascent_step_s;
  o.t_end = 1e4;
  o.event_time_tol_s = k_event_tol_s;
  const SensitivityResult r = integrate_rk4_sensitivities(coast, start, with_time, o);
  EXPECT_NEAR(r.end.dx(3, 5), 0.0, 1e-9);
  EXPECT_GT(std::abs(r.end.dt[5]), 1e-3);
}

TEST(Sensitivity, BadOptionsAreRefused) {
  const VecX p{{9.81, 30.0}};
  AutoDiffSystem<Projectile> sys(Projectile{}, p);
  SensitivityOptions o;
  o.t_end = 1.0;
  EXPECT_THROW(integrate_rk4_sensitivities(sys, TangentPoint::fixed(0.0, VecX{{0.0, 1.0}}, 3),
                                           {}, o),
               InputError);  // three tangents for two parameters
  o.step_s = 0.0;
  EXPECT_THROW(integrate_rk4_sensitivities(sys, TangentPoint::fixed(0.0, VecX{{0.0, 1.0}}, 2),
                                           {}, o),
               InputError);
  o.step_s = 0.1;
  o.t_end = -1.0;
  EXPECT_THROW(integrate_rk4_sensitivities(sys, TangentPoint::fixed(0.0, VecX{{0.0, 1.0}}, 2),
                                           {}, o),
               InputError);
}

}  // namespace
}  // namespace simspace::ode
