#include "simspace/hste/hste.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/env/us76_atmosphere.hpp"

namespace simspace::hste {
namespace {

constexpr double k_deg = constants::k_deg;
constexpr double k_r0_m = 6371.0e3;
// Round-earth check (RoundEarthMatchesAnIndependentCartesianIntegration): the reference RK4's
// error falls as h^4 (measured on the altitude 7e-5 m at h = 0.04 s, 3e-6 m at 0.02 s, so
// ~2e-7 m at 0.01 s); the HSTE's dopri5 at rel_tol 1e-11 is good to ~1e-11 of the state over
// the ~1.4e6 m downrange (measured differences at 0.01 s: 5e-9 m/s, 1.3e-5 m, 4e-12 rad). The
// tolerances are ~100 times those; a dropped or mis-signed round-earth term moves the cutoff
// state by 2-110 m/s and 1-250 km (measured with such slips planted in hste.cpp).
constexpr double k_reference_step_s = 0.01;
constexpr double k_round_speed_tol_m_s = 1e-6;
constexpr double k_round_position_tol_m = 1e-3;
constexpr double k_round_flight_path_tol_rad = 1e-9;
constexpr double k_round_mass_tol_kg = 1e-6;  // both burn at constant flow: roundoff only

/// A small two-stage launcher: 55 t at lift-off, T/W 1.5, 1 t payload.
HsteVehicle two_stage() {
  HsteStage s1;
  s1.propellant_kg = 40000.0;
  s1.structure_kg = 4000.0;
  s1.mass_flow_kg_s = 305.0;
  s1.isp_vac_s = 300.0;
  s1.isp_sl_s = 270.0;
  s1.reference_area_m2 = 3.0;
  s1.drag_coefficient = 0.3;
  HsteStage s2;
  s2.propellant_kg = 9000.0;
  s2.structure_kg = 1000.0;
  s2.mass_flow_kg_s = 29.0;
  s2.isp_vac_s = 340.0;
  s2.isp_sl_s = 300.0;
  s2.reference_area_m2 = 3.0;
  s2.drag_coefficient = 0.3;
  return {{s1, s2}, 1000.0};
}

HsteProfile profile() {
  HsteProfile p;
  p.vertical_rise_s = 10.0;
  p.pitch_over_s = 10.0;
  p.pitch_over_alpha_rad = 2.0 * k_deg;
  return p;
}

/// 200 km circular orbit of the HSTE's own gravity field g0 (R0/r)^2.
HsteTarget circular_200km() {
  const double r = k_r0_m + 200.0e3;
  return {std::sqrt(constants::k_g0_m_s2 * k_r0_m * k_r0_m / r), 200.0e3, 0.0};
}

TEST(HsteNewton, ReachesA200KmCircularOrbit) {
  const env::Us76Atmosphere air;
  const HsteModel model(two_stage(), HsteEarth{}, profile(), &air);
  const HsteTarget target = circular_200km();
  const HsteNewtonOptions opts;
  const HsteNewtonResult r = solve_end_conditions(model, target, opts);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LE(r.iterations, 6);  // observed: 3 steps from the analytic first estimate
  // Flying the returned controls again from scratch meets the end conditions.
  const HsteFlight f = model.fly(r.controls);
  EXPECT_NEAR(f.final.speed_m_s, target.speed_m_s, opts.speed_tol_m_s);
  EXPECT_NEAR(f.final.altitude_m, target.altitude_m, opts.altitude_tol_m);
  EXPECT_NEAR(f.final.flight_path_rad, target.flight_path_rad, opts.flight_path_tol_rad);
  // This vehicle has margin: it reaches orbit before burning all of stage 2.
  EXPECT_GT(r.controls.last_stage_propellant_fraction, 0.5);
  EXPECT_LT(r.controls.last_stage_propellant_fraction, 1.0);
  EXPECT_GT(r.flight.steering_start.altitude_m, 30.0e3);  // burnout above the dense air
}

TEST(HsteNewton, ResidualsShrinkQuadratically) {
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  const HsteModel model(two_stage(), HsteEarth{}, profile(), &air);
  HsteNewtonOptions opts;
  // Tight tolerances so that the history shows the asymptotic rate.
  opts.speed_tol_m_s = 1e-6;
  opts.altitude_tol_m = 1e-4;
  opts.flight_path_tol_rad = 1e-10;
  const HsteNewtonResult r = solve_end_conditions(model, circular_200km(), opts);
  ASSERT_TRUE(r.converged) << r.message;
  // The integrator's relative tolerance 1e-11 puts the noise floor of the scaled residual near
  // 1e-10 (observed: the last step lands at 1.3e-10); steps ending below 1e-9 are not used.
  constexpr double k_noise_floor = 1e-9;
  // Newton's order: log(e_{k+1}/e_k) / log(e_k/e_{k-1}) -> 2; 1.6 leaves room for the
  // constant of the quadratic term, which varies from step to step.
  constexpr double k_min_order = 1.6;
  int checked = 0;
  for (std::size_t k = 1; k + 1 < r.history.size(); ++k) {
    const double e0 = r.history[k - 1].merit;
    const double e1 = r.history[k].merit;
    const double e2 = r.history[k + 1].merit;
    if (e1 > 10.0 || e2 < k_noise_floor) continue;  // not yet asymptotic, or in the noise
    EXPECT_GT(std::log(e2 / e1) / std::log(e1 / e0), k_min_order) << "step " << k;
    EXPECT_EQ(r.history[k].k_factor, 1.0);  // pure Newton near the solution
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

TEST(HsteNewton, EarthRotationIsAddedAtFirstStageBurnout) {
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  HsteProfile with = profile();
  with.inclination_rad = 30.0 * k_deg;
  HsteProfile without = with;
  without.add_earth_rotation = false;
  const HsteState a = HsteModel(two_stage(), HsteEarth{}, with, &air).fly_first_stage();
  const HsteState b = HsteModel(two_stage(), HsteEarth{}, without, &air).fly_first_stage();
  // eq. 46 with Omega R0 cos i, on the same (control-independent) first-stage flight.
  const double vx = b.speed_m_s * std::cos(b.flight_path_rad) +
                    constants::wgs84::k_omega_rad_s * k_r0_m * std::cos(30.0 * k_deg);
  const double vy = b.speed_m_s * std::sin(b.flight_path_rad);
  EXPECT_NEAR(a.speed_m_s, std::hypot(vx, vy), 1e-9 * a.speed_m_s);
  EXPECT_NEAR(a.flight_path_rad, std::atan2(vy, vx), 1e-12);
  EXPECT_DOUBLE_EQ(a.altitude_m, b.altitude_m);
  // Stage 1 is dropped: the mass is that of stage 2 plus payload.
  EXPECT_NEAR(a.mass_kg, 9000.0 + 1000.0 + 1000.0, 1e-9);
}

/// Antiderivative of 1 / ((u + k) sqrt(1 + u^2)) (u + k > 0), for the analytic burnout state.
double f_integral(double u, double k) {
  const double s = std::sqrt(k * k + 1.0);
  return -std::log((1.0 - k * u + s * std::sqrt(u * u + 1.0)) / (u + k)) / s;
}

TEST(HsteSteering, FlatEarthVacuumLinearTangentMatchesAnalyticAndReference) {
  // Flat earth, uniform gravity, vacuum: the HSTE (polar form V, gamma) with tan psi = A - B t
  // must reproduce (1) the closed-form velocity of a constant-thrust, constant-flow stage
  //   v_x = v_x0 + c [F(u0) - F(u)],  v_y = v_y0 + c [asinh u0 - asinh u - k (F(u0) - F(u))] - g t
  // (u = A - B t, k = B m0/mdot - A, F the antiderivative above; from dt = -du/B and
  // c mdot / m = c B / (u + k)), and (2) the position of an independent Cartesian fine-step
  // RK4 integration of x'' = a cos psi, y'' = a sin psi - g.
  HsteEarth flat;
  flat.flat = true;
  HsteProfile prof = profile();
  prof.add_earth_rotation = false;
  HsteVehicle v = two_stage();
  const HsteModel model(v, flat, prof, nullptr);
  const HsteStage& s2 = v.stages[1];
  const double c = constants::k_g0_m_s2 * s2.isp_vac_s;
  const double g = constants::k_g0_m_s2;
  const double m0 = 11000.0;
  const HsteState start{100.0, 2500.0, 25.0 * k_deg, 60.0e3, 80.0e3, m0};
  const HsteControls ctl{0.9, 0.45, 0.004};
  const HsteFlight f = model.fly_upper_stages(start, ctl);
  const double t_go = 0.9 * s2.propellant_kg / s2.mass_flow_kg_s;
  EXPECT_NEAR(f.final.t_s, start.t_s + t_go, 1e-9);
  EXPECT_NEAR(f.final.mass_kg, m0 - 0.9 * s2.propellant_kg, 1e-6);

  const double tau_m = m0 / s2.mass_flow_kg_s;
  const double k = ctl.b_per_s * tau_m - ctl.tan_a;
  const double u0 = ctl.tan_a;
  const double u1 = ctl.tan_a - ctl.b_per_s * t_go;
  const double dfu = f_integral(u0, k) - f_integral(u1, k);
  const double vx = start.speed_m_s * std::cos(start.flight_path_rad) + c * dfu;
  const double vy = start.speed_m_s * std::sin(start.flight_path_rad) +
                    c * (std::asinh(u0) - std::asinh(u1) - k * dfu) - g * t_go;
  // dopri5 at rel_tol 1e-11 over ~280 s: the global error is ~1e-8 of the speed.
  constexpr double k_speed_tol_m_s = 1e-5;
  EXPECT_NEAR(f.final.speed_m_s, std::hypot(vx, vy), k_speed_tol_m_s);
  EXPECT_NEAR(f.final.flight_path_rad, std::atan2(vy, vx), k_speed_tol_m_s / 5000.0);

  // Independent reference: Cartesian RK4 with a 0.01 s step (error ~ h^4 ~ 1e-8 relative).
  using Y = std::array<double, 4>;  // x, y, vx, vy
  const auto rhs = [&](double tau, const Y& y) {
    const double psi = std::atan(ctl.tan_a - ctl.b_per_s * tau);
    const double a = c * s2.mass_flow_kg_s / (m0 - s2.mass_flow_kg_s * tau);
    return Y{y[2], y[3], a * std::cos(psi), a * std::sin(psi) - g};
  };
  Y y{start.downrange_m, start.altitude_m, start.speed_m_s * std::cos(start.flight_path_rad),
      start.speed_m_s * std::sin(start.flight_path_rad)};
  const int steps = static_cast<int>(std::round(t_go / 0.01));
  const double h = t_go / steps;
  const auto axpy = [](const Y& a, double s, const Y& b) {
    return Y{a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]};
  };
  for (int i = 0; i < steps; ++i) {
    const double tau = i * h;
    const Y k1 = rhs(tau, y);
    const Y k2 = rhs(tau + h / 2, axpy(y, h / 2, k1));
    const Y k3 = rhs(tau + h / 2, axpy(y, h / 2, k2));
    const Y k4 = rhs(tau + h, axpy(y, h, k3));
    for (int j = 0; j < 4; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  constexpr double k_position_tol_m = 1e-3;  // both integrations are better than 1e-5 m
  EXPECT_NEAR(f.final.downrange_m, y[0], k_position_tol_m);
  EXPECT_NEAR(f.final.altitude_m, y[1], k_position_tol_m);
  EXPECT_NEAR(std::hypot(y[2], y[3]), std::hypot(vx, vy), k_speed_tol_m_s);
}

// ---- Round earth: an independent Cartesian integration of the same flight ------------------

/// Planar state in a non-rotating frame centred on the earth, the launch site at (0, R0) and
/// downrange along +x: position x, y [m], velocity vx, vy [m/s], mass m [kg].
using Planar = std::array<double, 5>;

/// Direction of the thrust as an angle from +x (the launch horizontal) [rad], at (t, y).
using ThrustAngle = std::function<double(double, const Planar&)>;

/// Point mass over a spherical earth in Cartesian form: gravity -mu r / |r|^3 (mu = g0 R0^2),
/// thrust mdot g0 Isp(p) along `angle`, drag q S CD against the velocity. The HSTE's polar
/// terms (V/r in gamma', R0/r in s', g sin gamma) are not written: they come out of the geometry.
Planar planar_rhs(const HsteStage& s, const env::Atmosphere& air, double angle, const Planar& y) {
  const double mu = constants::k_g0_m_s2 * k_r0_m * k_r0_m;
  const double r = std::hypot(y[0], y[1]);
  const double v = std::hypot(y[2], y[3]);
  const env::AtmosphereSample at = air.at(r - k_r0_m);
  const double isp = s.isp_vac_s - (s.isp_vac_s - s.isp_sl_s) * at.pressure_pa / 101325.0;
  const double thrust = s.mass_flow_kg_s * constants::k_g0_m_s2 * isp;
  const double drag_per_v = 0.5 * at.density_kg_m3 * v * s.reference_area_m2 * s.drag_coefficient;
  const double g_per_r = mu / (r * r * r);
  return {y[2], y[3], (thrust * std::cos(angle) - drag_per_v * y[2]) / y[4] - g_per_r * y[0],
          (thrust * std::sin(angle) - drag_per_v * y[3]) / y[4] - g_per_r * y[1],
          -s.mass_flow_kg_s};
}

/// Classic RK4 from t0 to t1 in equal steps of at most `max_step_s`.
Planar rk4_planar(const HsteStage& s, const env::Atmosphere& air, const ThrustAngle& angle,
                  double t0, double t1, Planar y, double max_step_s) {
  const int n = static_cast<int>(std::ceil((t1 - t0) / max_step_s));
  const double h = (t1 - t0) / n;
  const auto f = [&](double t, const Planar& p) { return planar_rhs(s, air, angle(t, p), p); };
  const auto axpy = [](const Planar& a, double c, const Planar& b) {
    Planar out;
    for (int j = 0; j < 5; ++j) out[j] = a[j] + c * b[j];
    return out;
  };
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * h;
    const Planar k1 = f(t, y);
    const Planar k2 = f(t + h / 2, axpy(y, h / 2, k1));
    const Planar k3 = f(t + h / 2, axpy(y, h / 2, k2));
    const Planar k4 = f(t + h, axpy(y, h, k3));
    for (int j = 0; j < 5; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return y;
}

/// Eq. 46 in Cartesian form: Omega R0 cos i added along the local horizontal downrange,
/// (y, -x) / r.
void add_earth_rotation(const HsteProfile& prof, Planar& y) {
  const double r = std::hypot(y[0], y[1]);
  const double dv = constants::wgs84::k_omega_rad_s * k_r0_m * std::cos(prof.inclination_rad);
  y[2] += dv * y[1] / r;
  y[3] -= dv * y[0] / r;
}

/// The HSTE flight profile (header of hste.hpp) flown in the Cartesian frame: vertical rise
/// (thrust radial), pitch-over (thrust `kick` below the velocity), gravity turn (thrust along
/// the velocity) to first-stage burnout; eq. 46 adds Omega R0 cos i along the local horizontal
/// and stage 1 is dropped; then tan psi = A - B tau with psi from the launch horizontal (+x).
/// Two stages. Returns the state at last-stage cutoff.
Planar fly_planar(const HsteVehicle& v, const HsteProfile& prof, const env::Atmosphere& air,
                  const HsteControls& c, double max_step_s) {
  const HsteStage& s1 = v.stages[0];
  const HsteStage& s2 = v.stages[1];
  const ThrustAngle radial = [](double, const Planar& y) { return std::atan2(y[1], y[0]); };
  const ThrustAngle along_v = [](double, const Planar& y) { return std::atan2(y[3], y[2]); };
  const ThrustAngle kicked = [&](double t, const Planar& y) {
    return along_v(t, y) - prof.pitch_over_alpha_rad;
  };
  const double t_v = prof.vertical_rise_s;
  const double t_p = t_v + prof.pitch_over_s;
  const double t_b = s1.propellant_kg / s1.mass_flow_kg_s;
  const double m0 =
      v.payload_kg + s1.propellant_kg + s1.structure_kg + s2.propellant_kg + s2.structure_kg;
  Planar y{0.0, k_r0_m, 0.0, 0.0, m0};
  y = rk4_planar(s1, air, radial, 0.0, t_v, y, max_step_s);
  y = rk4_planar(s1, air, kicked, t_v, t_p, y, max_step_s);
  y = rk4_planar(s1, air, along_v, t_p, t_b, y, max_step_s);
  add_earth_rotation(prof, y);
  y[4] -= s1.structure_kg;
  const ThrustAngle steering = [&](double t, const Planar&) {
    return std::atan(c.tan_a - c.b_per_s * (t - t_b));
  };
  const double t_end =
      t_b + c.last_stage_propellant_fraction * s2.propellant_kg / s2.mass_flow_kg_s;
  return rk4_planar(s2, air, steering, t_b, t_end, y, max_step_s);
}

TEST(HsteSteering, RoundEarthMatchesAnIndependentCartesianIntegration) {
  // The HSTE's polar equations (V, gamma, h, s over a sphere, the centrifugal V/r term of
  // gamma', the turn of the local horizontal phi in alpha = psi - (gamma - phi)) against the
  // same point-mass flight integrated in Cartesian coordinates, where those terms are not
  // written but follow from the geometry, with the controls the Newton solve returns.
  const env::ExponentialAtmosphere air(1.225, 7200.0);
  HsteProfile prof = profile();
  prof.inclination_rad = 28.5 * k_deg;
  const HsteModel model(two_stage(), HsteEarth{}, prof, &air);
  const HsteNewtonResult sol = solve_end_conditions(model, circular_200km(), {});
  ASSERT_TRUE(sol.converged) << sol.message;
  const HsteState& f = sol.flight.final;
  const Planar y = fly_planar(two_stage(), prof, air, sol.controls, k_reference_step_s);
  const double r = std::hypot(y[0], y[1]);
  const double speed = std::hypot(y[2], y[3]);
  const double gamma = std::asin((y[0] * y[2] + y[1] * y[3]) / (r * speed));
  std::printf("HSTE: V %.6f m/s, h %.4f m, gamma %.3e rad, s %.4f m, m %.6f kg\n", f.speed_m_s,
              f.altitude_m, f.flight_path_rad, f.downrange_m, f.mass_kg);
  std::printf("RK4:  V %.6f m/s, h %.4f m, gamma %.3e rad, s %.4f m, m %.6f kg\n", speed,
              r - k_r0_m, gamma, k_r0_m * std::atan2(y[0], y[1]), y[4]);
  EXPECT_NEAR(f.speed_m_s, speed, k_round_speed_tol_m_s);
  EXPECT_NEAR(f.altitude_m, r - k_r0_m, k_round_position_tol_m);
  EXPECT_NEAR(f.flight_path_rad, gamma, k_round_flight_path_tol_rad);
  EXPECT_NEAR(f.downrange_m, k_r0_m * std::atan2(y[0], y[1]), k_round_position_tol_m);
  EXPECT_NEAR(f.mass_kg, y[4], k_round_mass_tol_kg);
}

TEST(HsteModel, BadInputThrowsNamingTheKey) {
  HsteVehicle v = two_stage();
  v.stages[1].isp_sl_s = 400.0;  // above vacuum
  try {
    HsteModel(v, HsteEarth{}, profile(), nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "stages[1].isp_sl_s");
  }
  v = two_stage();
  v.stages[0].mass_flow_kg_s = 100.0;  // lift-off thrust below the weight
  EXPECT_THROW(HsteModel(v, HsteEarth{}, profile(), nullptr), InputError);
  HsteProfile p = profile();
  p.pitch_over_s = 500.0;  // beyond first-stage burnout
  EXPECT_THROW(HsteModel(two_stage(), HsteEarth{}, p, nullptr), InputError);
  const HsteModel m(two_stage(), HsteEarth{}, profile(), nullptr);
  EXPECT_THROW(m.fly(HsteControls{-0.1, 0.0, 0.0}), InputError);
}

}  // namespace
}  // namespace simspace::hste
