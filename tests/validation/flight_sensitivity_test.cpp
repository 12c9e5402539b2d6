/// Sensitivities of whole flights from one run (sim/flight_sensitivity.hpp) against central
/// differences of whole runs (run_mission) with a step study: the SLV-3 mission of the
/// optimisation examples, with design parameters whose effects cross its staging events, its
/// phase ending on an altitude, its burnouts and its coast to apogee.

#include "simspace/sim/flight_sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_parameters.hpp"
#include "simspace/io/sensitivity_missions.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"
#include "studied_differences.hpp"

namespace simspace::sim {
namespace {

/// Agreement asked of the sensitivities against the studied central differences.
constexpr double k_rel_tol = 1e-6;
/// Absolute allowances over a design's typical change (Design::scale_si).
constexpr double k_allowance_m = 1e-3;
constexpr double k_allowance_m_s = 1e-6;
constexpr double k_allowance_s = 1e-5;

struct Design {
  std::string key;
  double scale_si;  ///< a typical change: the step study's largest step and the f_p step's unit
};

/// The mission with its design keys, and the two missions of each parameter.
struct Flights {
  std::unique_ptr<io::MissionParameters> parameters;
  VecX nominal;
  io::SensitivityMissions missions;
};

/// The optimisation example's fixed-step runs (rk4 at 0.5 s, the coast at 5 s) in 3-DOF; in
/// 6-DOF the attitude dynamics need 0.05 s (at 5 s the spinning coast diverges). Events are
/// located to 1e-12 s so that the differences see no bracket noise.
std::vector<std::string> run_settings(int dof) {
  if (dof == 6) {
    return {"simulation.dof=6", "simulation.integrator={method: rk4, step: 0.05 s}",
            "simulation.event_tolerance=1e-12 s"};
  }
  return {"simulation.dof=3", "simulation.integrator={method: rk4, step: 0.5 s}",
          "simulation.event_tolerance=1e-12 s", "phases[8].integrator={step: 5 s}"};
}

std::unique_ptr<FlightModel> model_at(io::MissionParameters& p, const VecX& values) {
  return std::make_unique<FlightModel>(p.apply(std::span<const double>(values.data(),
                                                                      values.size())));
}

Flights make_setup(const std::string& mission, const std::vector<std::string>& settings,
                   const std::vector<Design>& designs) {
  Flights s;
  std::vector<std::string> keys;
  std::vector<double> steps;
  for (const Design& d : designs) {
    keys.push_back(d.key);
    steps.push_back(1e-5 * d.scale_si);
  }
  s.parameters = std::make_unique<io::MissionParameters>(
      io::load_config(testing::source_dir() / mission, settings), keys, "flight_sensitivity_test");
  s.nominal = VecX(static_cast<Eigen::Index>(designs.size()));
  for (std::size_t i = 0; i < designs.size(); ++i) {
    s.nominal[static_cast<Eigen::Index>(i)] = s.parameters->value_si(i);
  }
  s.missions = io::sensitivity_missions(
      *s.parameters, std::span<const double>(s.nominal.data(), designs.size()), steps);
  return s;
}

/// (final state, final time) of a whole run at `values`.
VecX run_end(io::MissionParameters& p, const VecX& values) {
  const auto model = model_at(p, values);
  const RunResult r = run_mission(*model);
  EXPECT_EQ(r.reason, StopReason::completed);
  VecX out(r.final_state.size() + 1);
  out << r.final_state, r.final_time_s;
  return out;
}

/// Central differences of run_end along parameter i with a step study: steps scale x 1e-1 ..
/// 1e-5; of two neighbouring steps whose estimates agree best, the finer one's.
VecX studied_differences(io::MissionParameters& p, const VecX& nominal, Eigen::Index i,
                         double scale) {
  std::vector<VecX> estimates;
  for (double f : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    const double h = f * scale;
    VecX hi = nominal, lo = nominal;
    hi[i] += h;
    lo[i] -= h;
    estimates.push_back((run_end(p, hi) - run_end(p, lo)) / (2.0 * h));
  }
  return testing::studied_estimate(estimates);
}

void check_against_differences(const std::string& mission, const std::vector<std::string>& settings,
                               const std::vector<Design>& designs) {
  Flights s = make_setup(mission, settings, designs);
  const std::string dof = settings.front();
  const SensitivityRunResult r = fly_sensitivities(*s.missions.nominal, s.missions.parameters);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const RunResult plain = run_mission(*s.missions.nominal);
  EXPECT_NEAR(r.final.t, plain.final_time_s, 1e-9);
  EXPECT_LE((r.final.x - plain.final_state).norm(), 1e-6 * plain.final_state.norm());
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    const VecX fd = studied_differences(*s.parameters, s.nominal, j, designs[i].scale_si);
    VecX sens(fd.size());
    sens << r.final.dx.col(j), r.final.dt[j];
    // The state's components have different units: compare position, velocity, time apart.
    const int n = static_cast<int>(r.final.x.size());
    auto part = [&](const VecX& v, int from, int count) { return v.segment(from, count); };
    // 1e-6 relative, plus an absolute allowance for derivatives that are nought in truth
    // (the launch time's effect on the final time: the flight is the same in the rotating
    // frame), where both sides are rounding: a millimetre, a micrometre per second and ten
    // microseconds over the design's typical change.
    for (auto [from, count, name, allowance] :
         {std::tuple{0, 3, "position", k_allowance_m}, std::tuple{3, 3, "velocity", k_allowance_m_s},
          std::tuple{n, 1, "time", k_allowance_s}}) {
      const double ref = part(fd, from, count).norm();
      EXPECT_LE((part(sens, from, count) - part(fd, from, count)).norm(),
                k_rel_tol * ref + allowance / designs[i].scale_si)
          << dof << ": d(" << name << ")/d(" << designs[i].key << "): "
          << part(sens, from, count).transpose() << " vs " << part(fd, from, count).transpose();
    }
  }
}

const std::vector<Design>& slv3_designs() {
  static const std::vector<Design> d = {
      {"vehicle.items[0].mass", 10.0},                     // payload [kg]: every phase
      {"phases[1].guidance.pitch_kick.angle", 0.0174533},  // [rad], crosses every staging
      {"phases[5].guidance.pitch_rate.rate", 0.001745},    // [rad/s], stage 2
      {"phases[8].guidance.hold_attitude.yaw", 0.0174533},  // [rad], the coast to apogee
  };
  return d;
}

constexpr const char* k_slv3 = "examples/optimize/slv3_400km_mission.yaml";

/// The terminal columns of the chain-rule test.
const std::vector<const char*>& terminal_columns() {
  static const std::vector<const char*> c = {"orbit_a", "orbit_e", "orbit_i", "perigee_altitude",
                                             "propellant"};
  return c;
}

TEST(FlightSensitivity, Slv3In3DofMatchesCentralDifferencesOfWholeRuns) {
  check_against_differences(k_slv3, run_settings(3), slv3_designs());
}

TEST(FlightSensitivity, Slv3In6DofMatchesCentralDifferencesOfWholeRuns) {
  check_against_differences(k_slv3, run_settings(6), slv3_designs());
}

/// Delta II: nine strap-ons, a linear-tangent first burn with a free duration, a coast, a
/// second burn held at a free attitude; the launch azimuth and the launch time (the earth's
/// rotation angle at the epoch) move every phase.
const std::vector<Design>& delta2_designs() {
  static const std::vector<Design> d = {
      {"vehicle.items[0].mass", 100.0},
      {"phases[1].guidance.pitch_kick.angle", 0.0174533},
      {"phases[8].guidance.pitch_rate.rate", 1.745e-4},
      {"phases[10].guidance.linear_tangent.a", 0.1},
      {"phases[10].end.time_in_phase", 10.0},
      {"phases[11].guidance.hold_attitude.yaw", 0.0174533},
      {"phases[12].end.time_in_phase", 1.0},
      {"launch.azimuth", 0.0174533},
      {"environment.rotation_angle_at_epoch", 0.0174533},
  };
  return d;
}

constexpr const char* k_delta2 = "examples/delta2/mission.yaml";

TEST(FlightSensitivity, Delta2In3DofMatchesCentralDifferencesOfWholeRuns) {
  check_against_differences(k_delta2,
                            {"simulation.dof=3", "simulation.integrator={method: rk4, step: 0.5 s}",
                             "simulation.event_tolerance=1e-12 s"},
                            delta2_designs());
}

TEST(FlightSensitivity, Delta2In6DofMatchesCentralDifferencesOfWholeRuns) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "about 4 minutes under AddressSanitizer; the other three cover its code";
#endif
  // Without the kick angle: in 6-DOF the pitch-over ends where the controlled alpha_p crosses
  // its value almost tangentially, and the differences of that end time grow as 1/h (55, 51,
  // -70, -1,280, -13,380 s/rad at h = 1e-3 .. 1e-7 rad): no derivative to compare with.
  std::vector<Design> designs = delta2_designs();
  designs.erase(designs.begin() + 1);
  check_against_differences(k_delta2,
                            {"simulation.dof=6", "simulation.integrator={method: rk4, step: 0.05 s}",
                             "simulation.event_tolerance=1e-12 s"},
                            designs);
}

}  // namespace
}  // namespace simspace::sim

namespace simspace::sim {
namespace {

/// The terminal and path values an optimisation problem names, read from a whole run: the
/// final row's orbit_a, orbit_e, orbit_i, perigee_altitude and propellant, and the largest
/// qbar on the output grid (1 s).
VecX run_values(io::MissionParameters& p, const VecX& values) {
  const auto model = model_at(p, values);
  const RunResult r = run_mission(*model);
  const std::vector<double>& last = r.trajectory.rows.back();
  VecX out(6);
  for (int k = 0; k < 5; ++k) out[k] = last.at(column_index(terminal_columns()[k]));
  double q_max = -1.0;
  for (const std::vector<double>& row : r.trajectory.rows) {
    const double t = row[column_index("t")];
    if (t == std::round(t)) q_max = std::max(q_max, row[column_index("qbar")]);
  }
  out[5] = q_max;
  return out;
}

/// Scales of the values of run_values (SI), those of the optimisation example's constraints.
constexpr double k_value_scales[6] = {1e4, 1e-3, 0.0174533, 1e4, 100.0, 1e4};

TEST(FlightSensitivity, TerminalElementsAndThePathMaximumOfQFollowByTheChainRule) {
  const std::vector<Design>& designs = slv3_designs();
  Flights s = make_setup(k_slv3, run_settings(3), designs);
  SensitivityRunOptions o;
  for (const char* c : terminal_columns()) o.columns.push_back(column_index(c));
  o.columns.push_back(column_index("qbar"));
  o.grid_samples = true;
  const SensitivityRunResult r = fly_sensitivities(*s.missions.nominal, s.missions.parameters, o);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  ASSERT_FALSE(r.samples.empty());
  const ColumnTangents& end = r.phase_end_columns.back();
  const ColumnTangents* top = &r.samples.front();
  for (const ColumnTangents& c : r.samples) {
    if (c.values[5] > top->values[5]) top = &c;
  }
  const VecX nominal_values = run_values(*s.parameters, s.nominal);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(end.values[static_cast<std::size_t>(k)], nominal_values[k], 1e-6 * std::abs(nominal_values[k]) + 1e-9);
  EXPECT_EQ(top->values[5], nominal_values[5]);
  EXPECT_GT(top->values[5], 50e3);  // a real maximum of q [Pa]

  for (std::size_t i = 0; i < designs.size(); ++i) {
    const Eigen::Index j = static_cast<Eigen::Index>(i);
    std::vector<VecX> estimates;
    for (double f : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
      const double h = f * designs[i].scale_si;
      VecX hi = s.nominal, lo = s.nominal;
      hi[j] += h;
      lo[j] -= h;
      estimates.push_back((run_values(*s.parameters, hi) - run_values(*s.parameters, lo)) /
                          (2.0 * h));
    }
    for (int k = 0; k < 6; ++k) {
      const double fd = testing::studied_component(estimates, k);  // the step study per value
      const double sens = k < 5 ? end.d(k, j) : top->d(5, j);
      // 1e-6 relative, plus 1e-9 of the value's scale in the optimisation example (10 km,
      // 1e-3, 1 deg, 10 km, 100 kg, 10 kPa) per typical change of the design: for the
      // propellant left at the end, nought in truth (the last motor burns out).
      EXPECT_NEAR(sens, fd, k_rel_tol * std::abs(fd) + 1e-9 * k_value_scales[k] / designs[i].scale_si)
          << "d(" << (k < 5 ? terminal_columns()[k] : "max qbar") << ")/d(" << designs[i].key
          << ")";
    }
  }
}

}  // namespace
}  // namespace simspace::sim
