/// Jet damping and the varying-inertia term in a constant-flow burn, against closed forms.
///
/// A body of fixed cg (dry structure and propellant body both centred on the reference point)
/// pitching at q about a principal axis, with the nozzle exit on the axis at l = 5 m aft of the
/// cg, burning at a constant flow mdot. The propellant's inertia about its cg is f I_p with f
/// the fraction left (vehicle::StageConfig), so I(t) = I_d + (m_p(t) / m_p0) I_p and
/// I' = -mdot k^2 with k^2 = I_p / m_p0. Euler's equation for a variable-mass body
/// (rigid_body.hpp): I q' = -I' q - mdot l^2 q, i.e. dq/q = -mdot (l^2 - k^2) dt / I, whose
/// solution with dI = -mdot k^2 dt is
///     q(t) = q0 (I(t) / I0)^((l^2 - k^2) / k^2).
/// The jet-damping force F_J = -2 mdot w x r_e = (0, 0, -2 mdot l q) in body axes deflects the
/// path: the test integrates the planar motion (thrust along body x, F_J along body z, the
/// attitude turning at q(t)) with its own fine RK4 and compares the displacement.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "free_space_mission.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::sim {
namespace {

constexpr double k_dry_kg = 1000.0;
constexpr double k_prop_kg = 3000.0;
constexpr double k_thrust_n = 60e3;
constexpr double k_isp_s = 300.0;
constexpr double k_dry_iyy = 4000.0;    // kg m^2
constexpr double k_prop_iyy = 6000.0;   // kg m^2 at full load: k^2 = 2 m^2
constexpr double k_exit_m = 5.0;        // nozzle exit aft of the cg
constexpr double k_q0_rad_s = 0.1;
constexpr double k_burn_s = 10.0;

double mass_flow_kg_s() { return k_thrust_n / (k_isp_s * constants::k_g0_m_s2); }

RunResult pitching_burn(bool jet_damping) {
  auto m = testing::free_space_mission(
      testing::make_vehicle(k_dry_kg, k_prop_kg, k_thrust_n, k_isp_s, Vec3(500, k_dry_iyy, k_dry_iyy),
                            Vec3(1000, k_prop_iyy, k_prop_iyy)),
      Dof::six);
  m->initial.omega_body_rad_s = Vec3(0.0, k_q0_rad_s, 0.0);
  m->initial.omega_relative_to_earth = false;
  m->simulation.output_interval_s = 0.5;
  PhaseConfig p = testing::phase("burn", "dopri5", 0.05, testing::at_phase_time(k_burn_s));
  p.ignite = {"engine"};
  p.jet_damping = jet_damping;
  m->phases.push_back(p);
  const FlightModel model(m);
  RunResult r = run_mission(model);
  EXPECT_EQ(r.reason, StopReason::completed) << r.message;
  return r;
}

/// q(t) of the header comment.
double closed_form_q(double t_s, bool jet_damping) {
  const double k2 = k_prop_iyy / k_prop_kg;
  const double l2 = jet_damping ? k_exit_m * k_exit_m : 0.0;
  const double i0 = k_dry_iyy + k_prop_iyy;
  const double it = k_dry_iyy + k_prop_iyy * (k_prop_kg - mass_flow_kg_s() * t_s) / k_prop_kg;
  return k_q0_rad_s * std::pow(it / i0, (l2 - k2) / k2);
}

TEST(JetDamping, PitchRateInAConstantFlowBurnFollowsTheClosedForm) {
  // dopri5 at 1e-10 tolerances; with jet damping the rate falls to 0.62 q0 over the burn.
  constexpr double k_rate_tol_rad_s = 1e-9;
  for (bool jet : {true, false}) {
    const RunResult r = pitching_burn(jet);
    const auto t = r.trajectory.column("t");
    const auto q = r.trajectory.column("q");
    ASSERT_GT(t.size(), 10u);
    for (std::size_t i = 0; i < t.size(); ++i) {
      EXPECT_NEAR(q[i], closed_form_q(t[i], jet), k_rate_tol_rad_s)
          << "t = " << t[i] << " s, jet damping " << jet;
    }
  }
  // Without jet damping the shrinking inertia spins the body up (I' < 0): l = 0 in the form.
  EXPECT_GT(closed_form_q(k_burn_s, false), k_q0_rad_s);
  EXPECT_LT(closed_form_q(k_burn_s, true), 0.7 * k_q0_rad_s);
}

/// Planar motion in the initial body x-z plane: state (x, z, vx, vz, theta), theta the pitch
/// turned since the start (q = theta'), body x = (cos theta, -sin theta), body z = (sin theta,
/// cos theta) in initial body axes.
std::array<double, 2> planar_displacement_m(double t_end_s, bool jet_damping) {
  using State = std::array<double, 5>;
  const double mdot = mass_flow_kg_s();
  auto rate = [&](double t, const State& s) {
    const double mass = k_dry_kg + k_prop_kg - mdot * t;
    const double q = closed_form_q(t, jet_damping);
    const double f_jet_z = jet_damping ? -2.0 * mdot * k_exit_m * q : 0.0;
    const double c = std::cos(s[4]), sn = std::sin(s[4]);
    const double ax = (k_thrust_n * c + f_jet_z * sn) / mass;
    const double az = (-k_thrust_n * sn + f_jet_z * c) / mass;
    return State{s[2], s[3], ax, az, q};
  };
  State s{};
  constexpr int k_steps = 20000;  // RK4 error ~ (h = 5e-4 s)^4: far below the tolerance
  const double h = t_end_s / k_steps;
  for (int i = 0; i < k_steps; ++i) {
    const double t = i * h;
    auto add = [](const State& a, const State& b, double f) {
      State o;
      for (int k = 0; k < 5; ++k) o[k] = a[k] + f * b[k];
      return o;
    };
    const State k1 = rate(t, s);
    const State k2 = rate(t + h / 2, add(s, k1, h / 2));
    const State k3 = rate(t + h / 2, add(s, k2, h / 2));
    const State k4 = rate(t + h, add(s, k3, h));
    for (int k = 0; k < 5; ++k) s[k] += h / 6 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
  }
  return {s[0], s[1]};
}

TEST(JetDamping, CoriolisForceDeflectsThePathAsTheClosedFormRates) {
  // The vehicle starts at lat 0, lon 0 with body axes along NED: body x = north = ECI +z,
  // body z = down = ECI -x (no earth rotation).
  constexpr double k_position_tol_m = 1e-4;  // the jet force alone moves it ~0.2 m here
  for (bool jet : {true, false}) {
    const RunResult r = pitching_burn(jet);
    const auto x = r.trajectory.column("eci_x"), z = r.trajectory.column("eci_z");
    const double along_m = z.back() - z.front();
    const double down_m = -(x.back() - x.front());
    const auto expected = planar_displacement_m(r.trajectory.column("t").back(), jet);
    EXPECT_NEAR(along_m, expected[0], k_position_tol_m) << "jet damping " << jet;
    EXPECT_NEAR(down_m, expected[1], k_position_tol_m) << "jet damping " << jet;
  }
}

}  // namespace
}  // namespace simspace::sim
