// The explicit guidance in flight (docs/guidance.md, "Explicit guidance"): the Delta II
// 7920-class example with its second stage guided (examples/delta2/mission_guided.yaml), in
// 3-DOF and 6-DOF, nominal and with every motor's thrust scaled by -3 % and +3 %, and the same
// two-burn mission to 700 km. No steering constant or burn time is tuned: the guidance
// computes them at every cycle.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

constexpr double k_deg = constants::k_deg;
/// The figures: the target orbit within 1 km in perigee and apogee and 0.01 deg in
/// inclination nominally, within 2 km with the thrust dispersed by 3 % and for the two-burn
/// mission to 700 km.
constexpr double k_nominal_km = 1.0;
constexpr double k_dispersed_km = 2.0;
constexpr double k_inclination_deg = 0.01;
/// The guidance's own precision at cut-off: its tolerance is 1 m and 1 mm/s, and the cut-off
/// is located to 1e-6 s; 0.1 km is far above that and far below a guidance error.
constexpr double k_cutoff_km = 0.1;
/// The open-loop mission with 3 % less or more thrust misses its orbit by more than this.
constexpr double k_open_loop_miss_km = 10.0;
/// The number of stages of examples/delta2/vehicle.yaml (one motor each).
constexpr int k_stages = 11;

struct Orbit {
  double perigee_km, apogee_km, inclination_deg;
};

Orbit orbit_of(const sim::EventRecord& e) {
  return {e.sample.at(sim::column_index("perigee_altitude")) / 1e3,
          e.sample.at(sim::column_index("apogee_altitude")) / 1e3,
          e.sample.at(sim::column_index("orbit_i")) / k_deg};
}

std::vector<std::string> with_thrust_scale(std::vector<std::string> overrides, double k) {
  for (int s = 0; s < k_stages; ++s) {
    overrides.push_back("vehicle.stages[" + std::to_string(s) +
                        "].motors[0].thrust_scale=" + std::to_string(k));
  }
  return overrides;
}

sim::RunResult fly(const char* file, const std::vector<std::string>& overrides) {
  const sim::FlightModel model(
      io::load_mission(testing::source_dir() / "examples/delta2" / file, overrides));
  return sim::run_mission(model);
}

/// The guidance cut-offs of a run, in order.
std::vector<sim::EventRecord> cutoffs(const sim::RunResult& r) {
  std::vector<sim::EventRecord> out;
  std::copy_if(r.events.begin(), r.events.end(), std::back_inserter(out),
               [](const sim::EventRecord& e) { return e.kind == sim::EventKind::guidance_cutoff; });
  return out;
}

void expect_orbit(const Orbit& o, const Orbit& target, double tol_km, const std::string& label) {
  std::printf("%s: %.3f x %.3f km, %.4f deg\n", label.c_str(), o.perigee_km, o.apogee_km,
              o.inclination_deg);
  EXPECT_NEAR(o.perigee_km, target.perigee_km, tol_km) << label;
  EXPECT_NEAR(o.apogee_km, target.apogee_km, tol_km) << label;
  EXPECT_NEAR(o.inclination_deg, target.inclination_deg, k_inclination_deg) << label;
}

const Orbit k_target{600.0, 600.0, 35.0};

TEST(ExplicitGuidanceFlight, Delta2ReachesItsOrbitInThreeAndSixDof) {
  for (const char* dof : {"simulation.dof=3", "simulation.dof=6"}) {
    const sim::RunResult r = fly("mission_guided.yaml", {dof});
    ASSERT_EQ(r.reason, sim::StopReason::completed) << dof << ": " << r.message;
    ASSERT_EQ(cutoffs(r).size(), 2u) << "both burns end on the guidance's cut-off";
    expect_orbit(orbit_of(r.events.back()), k_target, k_nominal_km, dof);
  }
}

TEST(ExplicitGuidanceFlight, TheFairingGoesWhereTheHeatFluxFallsThroughItsLimit) {
  // mission_guided.yaml drops the fairing inside the core's last phase by an in-phase event
  // on rho v^3 / 2 = 1135 W/m^2 (falling); still air: the air speed is the relative speed.
  const sim::RunResult r = fly("mission_guided.yaml", {"simulation.dof=3"});
  const auto e = std::find_if(r.events.begin(), r.events.end(), [](const sim::EventRecord& ev) {
    return ev.kind == sim::EventKind::phase_event;
  });
  ASSERT_NE(e, r.events.end()) << r.message;
  EXPECT_EQ(e->phase, "core_alone");
  const double rho = e->sample.at(sim::column_index("density"));
  const double v = e->sample.at(sim::column_index("v_relative"));
  constexpr double k_located = 1e-6;  // the event time tolerance 1e-6 s, at ~-0.5 %/s
  EXPECT_NEAR(0.5 * rho * v * v * v, 1135.0, k_located * 1135.0);
  EXPECT_GT(e->sample.at(sim::column_index("altitude")), 100.0e3);
}

TEST(ExplicitGuidanceFlight, VelocityLossesBalanceEachPhasesSpeedChange) {
  // d|v|/dt = ideal - gravity - drag - steering - pressure, less the control and
  // jet-damping forces along v; the trapezoid over 1 s rows errs by ~h^2 |d2 rate / dt2|.
  for (const char* dof : {"simulation.dof=3", "simulation.dof=6"}) {
    const sim::RunResult r = fly("mission_guided.yaml", {dof});
    ASSERT_EQ(r.velocity_losses.size(), 13u) << "one entry per phase";
    double gravity = 0.0;
    for (const sim::VelocityLosses& l : r.velocity_losses) {
      const double balance = l.ideal_m_s - l.gravity_m_s - l.drag_m_s - l.steering_m_s -
                             l.pressure_m_s;
      const double tol = 1.0 + 2e-3 * l.ideal_m_s;
      EXPECT_NEAR(balance, l.inertial_speed_change_m_s, tol) << dof << " " << l.phase;
      gravity += l.gravity_m_s;
    }
    // The coast to apogee loses to gravity exactly what it loses in speed.
    const sim::VelocityLosses& coast = r.velocity_losses[11];
    EXPECT_EQ(coast.phase, "coast");
    EXPECT_NEAR(coast.gravity_m_s, -coast.inertial_speed_change_m_s, 0.05);
    EXPECT_DOUBLE_EQ(coast.ideal_m_s, 0.0);
    EXPECT_GT(gravity, 1000.0);  // an ascent to orbit: ~1.5 km/s of gravity loss
  }
}

TEST(ExplicitGuidanceFlight, TheCutOffMeetsTheOsculatingTarget) {
  // With the osculating apsides aimed at (no coast correction), the state at the first
  // cut-off is on the 185 x 600 km transfer orbit to the guidance's precision.
  const sim::RunResult r =
      fly("mission_guided.yaml",
          {"simulation.dof=3", "phases[10].guidance.explicit.target.apsides=osculating"});
  const auto c = cutoffs(r);
  ASSERT_FALSE(c.empty()) << r.message;
  expect_orbit(orbit_of(c.front()), {185.0, 600.0, 35.0}, k_cutoff_km, "first cut-off");
}

TEST(ExplicitGuidanceFlight, ThrustDispersedByThreePercentStillReachesTheOrbit) {
  for (double k : {0.97, 1.03}) {
    for (const char* dof : {"simulation.dof=3", "simulation.dof=6"}) {
      const std::string label = std::string(dof) + ", thrust x " + std::to_string(k);
      const sim::RunResult guided = fly("mission_guided.yaml", with_thrust_scale({dof}, k));
      ASSERT_EQ(guided.reason, sim::StopReason::completed) << label << ": " << guided.message;
      expect_orbit(orbit_of(guided.events.back()), k_target, k_dispersed_km, "guided " + label);
      // The open-loop mission, the same dispersion: tens of km off, or no orbit at all.
      const sim::RunResult open = fly("mission.yaml", with_thrust_scale({dof}, k));
      const Orbit o = orbit_of(open.events.back());
      std::printf("open loop %s: %.1f x %.1f km (%s)\n", label.c_str(), o.perigee_km,
                  o.apogee_km, sim::to_string(open.reason).c_str());
      EXPECT_GT(std::max(std::abs(o.perigee_km - 600.0), std::abs(o.apogee_km - 600.0)),
                k_open_loop_miss_km)
          << label;
    }
  }
}

TEST(ExplicitGuidanceFlight, TwoBurnsToSevenHundredKilometres) {
  // Transfer to 185 x 700 km, coast to apogee, circularise at 700 km: both burns cut off by
  // the guidance.
  for (const char* dof : {"simulation.dof=3", "simulation.dof=6"}) {
    const sim::RunResult r =
        fly("mission_guided.yaml", {dof, "phases[10].guidance.explicit.target.apogee_altitude=700 km",
                                    "phases[12].guidance.explicit.target.perigee_altitude=700 km",
                                    "phases[12].guidance.explicit.target.apogee_altitude=700 km"});
    ASSERT_EQ(r.reason, sim::StopReason::completed) << dof << ": " << r.message;
    ASSERT_EQ(cutoffs(r).size(), 2u) << dof;
    expect_orbit(orbit_of(r.events.back()), {700.0, 700.0, 35.0}, k_dispersed_km,
                 std::string(dof) + " to 700 km");
  }
}

/// The final mass of a run [kg] (the last event's sample).
double final_mass_kg(const sim::RunResult& r) {
  return r.events.back().sample.at(sim::column_index("mass"));
}

TEST(ExplicitGuidanceFlight, GuidedFromTheCoreAcrossTheStagingReachesTheOrbit) {
  // mission_guided_across.yaml engages the guidance in the core's burn above 120 km, looking
  // across the separation coast to the second stage's first burn (explicit.through). Its
  // steering of the core is the guidance's, not the open-loop pitch rate's, so the second
  // stage arrives with more propellant left: measured +163 kg in 3-DOF and +154 kg in
  // 6-DOF (5062.4 / 4899.6 kg and 5076.7 / 4922.8 kg). Required: at least 100 kg more, the
  // orbit as closely as with the second stage guided alone, and with the thrust of every
  // motor dispersed by 3 % within 2 km.
  constexpr double k_min_gain_kg = 100.0;
  for (const char* dof : {"simulation.dof=3", "simulation.dof=6"}) {
    const sim::RunResult across = fly("mission_guided_across.yaml", {dof});
    ASSERT_EQ(across.reason, sim::StopReason::completed) << dof << ": " << across.message;
    ASSERT_EQ(cutoffs(across).size(), 2u) << dof;
    expect_orbit(orbit_of(across.events.back()), k_target, k_nominal_km,
                 std::string(dof) + " guided from the core");
    const sim::RunResult stage2_only = fly("mission_guided.yaml", {dof});
    EXPECT_GT(final_mass_kg(across), final_mass_kg(stage2_only) + k_min_gain_kg) << dof;
    std::printf("%s: final mass %.1f kg guided from the core, %.1f kg from the second stage\n",
                dof, final_mass_kg(across), final_mass_kg(stage2_only));
  }
  for (double k : {0.97, 1.03}) {
    const std::string label = "3-DOF guided from the core, thrust x " + std::to_string(k);
    const sim::RunResult r =
        fly("mission_guided_across.yaml", with_thrust_scale({"simulation.dof=3"}, k));
    ASSERT_EQ(r.reason, sim::StopReason::completed) << label << ": " << r.message;
    expect_orbit(orbit_of(r.events.back()), k_target, k_dispersed_km, label);
  }
}

TEST(ExplicitGuidanceFlight, ALookAcrossToAPhaseThatIsNotLaterIsRefusedAtLoad) {
  const auto load = [](const std::string& through) {
    const std::vector<std::string> set{"phases[core_guided].guidance.explicit.through=" + through};
    return io::load_mission(testing::source_dir() / "examples/delta2/mission_guided_across.yaml",
                            set);
  };
  EXPECT_NO_THROW(load("stage2_burn1"));
  for (const char* bad : {"lift_off", "stage_separation", "no_such_phase"}) {
    try {
      load(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("through"), std::string::npos) << e.what();
      std::printf("through: %s -> %s\n", bad, e.what());
    }
  }
}

}  // namespace
}  // namespace simspace
