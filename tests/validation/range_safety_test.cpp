// Range safety on the SLV-3 and Delta II examples (3-DOF): the vacuum and drag-included IIP of
// every trajectory row against an independent tight reference, and the jettisoned parts' impacts.
//
// The reference flies the same thrust-free dynamics (safety::ballistic_acceleration: the
// mission's J2 gravity, and for the drag IIP its US76 atmosphere and the vehicle's axial drag)
// with the project's own Dormand-Prince integrator (ode::make_stepper("dopri5")) at tolerances
// of 1e-12, and locates the ellipsoid crossing by bisection on that integrator's dense output
// to 1e-9 s: an integrator, a step control and a root finder independent of the predictor's.

#include "simspace/safety/range_safety.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <string>
#include <vector>

#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/ode/stepper.hpp"
#include "simspace/ode/system.hpp"
#include "simspace/safety/drag_models.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

/// The acceptance bounds: vacuum IIP within 50 m of the reference at every row where an
/// impact exists, drag-included IIP within 200 m.
constexpr double k_vacuum_tol_m = 50.0;
constexpr double k_drag_tol_m = 200.0;
/// Reference integration: dopri5 tolerances and the bisection's time resolution.
constexpr double k_reference_tol = 1e-12;
constexpr double k_reference_time_tol_s = 1e-9;

/// A mission example flown in 3-DOF, keeping its checkpoints.
struct Flown {
  io::MissionBuild build;
  sim::RunResult result;
};

Flown fly_example(const std::string& name) {
  const auto file = testing::source_dir() / "examples" / name / "mission.yaml";
  const std::string dof[] = {"simulation.dof=3"};
  Flown f{io::build_mission_parts(io::load_config(file, dof)), {}};
  sim::RunOptions options;
  options.keep_checkpoints = true;
  f.result = sim::run_mission(sim::FlightModel(f.build.mission), options);
  return f;
}

/// The thrust-free body as an ode::System: x = [r_eci, v_eci].
class ReferenceSystem final : public ode::System {
 public:
  ReferenceSystem(const safety::BallisticEnvironment& env, const safety::DragModel* drag,
                  double mass_kg)
      : env_(env), drag_(drag), mass_kg_(mass_kg) {}
  int dimension() const override { return 6; }
  void derivatives(double t, const VecX& x, VecX& dxdt) override {
    dxdt.head<3>() = x.segment<3>(3);
    dxdt.tail<3>() =
        safety::ballistic_acceleration(env_, drag_, mass_kg_, t, x.head<3>(), x.segment<3>(3));
  }

 private:
  const safety::BallisticEnvironment& env_;
  const safety::DragModel* drag_;
  double mass_kg_;
};

/// The ECEF position [m] where the reference flight from `s` meets the ellipsoid; NaN when it
/// does not within `max_duration_s`.
Vec3 reference_impact_ecef(const safety::BallisticEnvironment& env, const safety::DragModel* drag,
                           double mass_kg, const safety::BallisticState& s, double max_duration_s) {
  ReferenceSystem sys(env, drag, mass_kg);
  ode::StepperOptions o;
  o.abs_tol = k_reference_tol;
  o.rel_tol = k_reference_tol;
  o.step_s = 1.0;
  o.min_step_s = 1e-12;
  auto stepper = ode::make_stepper("dopri5", o);
  VecX x0(6);
  x0 << s.r_eci_m, s.v_eci_m_s;
  stepper->initialize(sys, s.t_s, x0);
  const double t_end = s.t_s + max_duration_s;
  while (stepper->t() < t_end) {
    stepper->step(sys, t_end);
    if (safety::ellipsoid_function(stepper->x().head<3>(), env.shape) > 0) continue;
    double lo = stepper->t_previous(), hi = stepper->t();
    VecX x(6);
    while (hi - lo > k_reference_time_tol_s) {
      const double mid = 0.5 * (lo + hi);
      stepper->interpolate(mid, x);
      (safety::ellipsoid_function(x.head<3>(), env.shape) > 0 ? lo : hi) = mid;
    }
    stepper->interpolate(hi, x);
    const double era = math::earth_rotation_angle_rad(hi, env.rotation_rate_rad_s,
                                                      env.rotation_angle_at_epoch_rad);
    return math::dcm_ecef_from_eci(era) * Vec3(x.head<3>());
  }
  return Vec3::Constant(std::nan(""));
}

/// The largest distance [m] between the predictor's impacts of `trace` and the reference's,
/// over the rows where an impact exists; `compared` counts them.
double worst_iip_error_m(const Flown& f, const std::vector<safety::IipSample>& trace, bool drag,
                         int& compared) {
  const sim::MissionConfig& m = *f.build.mission;
  const safety::BallisticEnvironment env = safety::ballistic_environment(m.environment);
  const std::size_t k_mass = sim::column_index("mass");
  double worst = 0.0;
  compared = 0;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const safety::ImpactPoint& p = trace[i].impact;
    if (!p.exists) continue;
    const auto& row = f.result.trajectory.rows[i];
    const safety::BallisticState s = safety::row_state(m, row);
    const vehicle::AeroModel* aero = nullptr;
    for (std::size_t ph = f.result.trajectory.phase_of_row[i] + 1; ph-- > 0 && drag;) {
      if ((aero = m.phases[ph].aero.get()) != nullptr) break;
    }
    const std::unique_ptr<safety::AxialDrag> model =
        aero != nullptr ? std::make_unique<safety::AxialDrag>(*aero) : nullptr;
    const Vec3 ref =
        reference_impact_ecef(env, model.get(), row[k_mass], s, p.time_of_flight_s + 600.0);
    worst = std::max(worst, (ref - p.r_ecef_m).norm());
    ++compared;
  }
  return worst;
}

class RangeSafetySlv3 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { flown_ = new Flown(fly_example("slv3")); }
  static void TearDownTestSuite() { delete flown_; }
  static safety::ImpactPredictor predictor() {
    const sim::MissionConfig& m = *flown_->build.mission;
    return {safety::ballistic_environment(m.environment), m.launch.site};
  }
  static Flown* flown_;
};
Flown* RangeSafetySlv3::flown_ = nullptr;

TEST_F(RangeSafetySlv3, VacuumIipOfEveryRowIsWithin50mOfATightReference) {
  const auto trace =
      safety::vacuum_iip_trace(predictor(), *flown_->build.mission, flown_->result.trajectory);
  int compared = 0;
  const double worst = worst_iip_error_m(*flown_, trace, false, compared);
  RecordProperty("worst_vacuum_iip_error_m", std::to_string(worst));
  // Every row up to the fourth stage's burn comes down (suborbital): ~380 of them.
  EXPECT_GT(compared, 300);
  EXPECT_LT(worst, k_vacuum_tol_m);
  // In orbit at the end: the last row has no impact.
  EXPECT_FALSE(trace.back().impact.exists);
}

TEST_F(RangeSafetySlv3, DragIipOfEveryRowIsWithin200mOfATightReference) {
  const auto trace =
      safety::drag_iip_trace(predictor(), *flown_->build.mission, flown_->result.trajectory);
  int compared = 0;
  const double worst = worst_iip_error_m(*flown_, trace, true, compared);
  RecordProperty("worst_drag_iip_error_m", std::to_string(worst));
  EXPECT_GT(compared, 300);
  EXPECT_LT(worst, k_drag_tol_m);
}

/// The impacts of `parts` in their separation order are ordered down-range.
void expect_down_range_order(const std::vector<safety::PartImpact>& parts) {
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (parts[i].separation_time_s > parts[i - 1].separation_time_s) {
      EXPECT_GT(parts[i].impact.range_m, parts[i - 1].impact.range_m) << parts[i].part;
    }
  }
}

TEST_F(RangeSafetySlv3, SpentStagesAndTheHeatShieldLandDownRange) {
  const auto parts = safety::fly_jettisoned_parts(predictor(), *flown_->build.mission,
                                                  flown_->result, flown_->build.range_safety);
  ASSERT_EQ(parts.size(), 4u);  // stage1, stage2 with heat_shield, stage3
  for (const auto& p : parts) {
    ASSERT_TRUE(p.impact.exists) << p.part;
    EXPECT_TRUE(p.footprint.computed) << p.part;
  }
  // Plausible ranges [km]: stage 1 drops at 49 s (~30 km up, ~1.4 km/s): tens of km; stage 2 at
  // 91 s (~110 km up, ~3 km/s): ~1000 km; stage 3 at ~380 s near the 310 km apogee: ~2600 km.
  EXPECT_GT(parts[0].impact.range_m, 20e3);
  EXPECT_LT(parts[0].impact.range_m, 300e3);
  EXPECT_GT(parts[1].impact.range_m, 500e3);
  EXPECT_LT(parts[1].impact.range_m, 1500e3);
  EXPECT_GT(parts[3].impact.range_m, 1500e3);
  EXPECT_LT(parts[3].impact.range_m, 4000e3);
  // The heat shield (light, draggy) falls short of stage 2, dropped with it.
  EXPECT_EQ(parts[2].part, "heat_shield");
  EXPECT_LT(parts[2].impact.range_m, parts[1].impact.range_m);
  EXPECT_GT(parts[2].impact.time_of_flight_s, parts[1].impact.time_of_flight_s);
  expect_down_range_order({parts[0], parts[1], parts[3]});
}

TEST(RangeSafetyDelta2, BoostersCoreAndFairingLandDownRange) {
  const Flown f = fly_example("delta2");
  const sim::MissionConfig& m = *f.build.mission;
  const safety::ImpactPredictor predictor(safety::ballistic_environment(m.environment),
                                          m.launch.site);
  const auto parts = safety::fly_jettisoned_parts(predictor, m, f.result, f.build.range_safety);
  ASSERT_EQ(parts.size(), 11u);  // nine GEM-40s, the core, the fairing
  for (const auto& p : parts) ASSERT_TRUE(p.impact.exists) << p.part;
  // Ground-lit boosters (66-67 s) within ~50 km, air-lit (131 s) a few hundred km, the core
  // (270 s) thousands of km down-range.
  EXPECT_LT(parts[0].impact.range_m, 50e3);
  EXPECT_GT(parts[6].impact.range_m, 200e3);
  EXPECT_LT(parts[6].impact.range_m, 1000e3);
  EXPECT_GT(parts[9].impact.range_m, 2000e3);
  expect_down_range_order({parts[0], parts[3], parts[6], parts[9]});
}

TEST(RangeSafetyCli, TheSlv3RunWritesImpactsAndAGroundTrackThatParse) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "simspace_range_safety_cli";
  std::filesystem::remove_all(out);
  const std::string cmd =
      fmt::format("'{}' run '{}' --dof 3 -q -o '{}'", testing::cli_path().string(),
                  (testing::source_dir() / "examples/slv3/mission.yaml").string(), out.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"trajectory.csv", "summary.json", "impacts.csv", "ground_track.geojson",
                        "ground_track.kml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  const nlohmann::json geo = nlohmann::json::parse(std::ifstream(out / "ground_track.geojson"));
  EXPECT_EQ(geo["type"], "FeatureCollection");
  // The first point of the ground track is the launch site, 13.72 N 80.23 E: [lon, lat].
  const auto& first = geo["features"][0]["geometry"]["coordinates"][0];
  EXPECT_NEAR(first[0].get<double>(), 80.23, 1e-6);
  EXPECT_NEAR(first[1].get<double>(), 13.72, 1e-6);
  pugi::xml_document kml;
  ASSERT_TRUE(kml.load_file((out / "ground_track.kml").c_str()));
  EXPECT_TRUE(kml.child("kml").child("Document"));
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(summary["impacts"].size(), 4u);
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("iip_vacuum_latitude [deg]"), std::string::npos);
  EXPECT_NE(header.find("iip_drag_range [m]"), std::string::npos);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace simspace
