// `simspace design` on its two examples (docs/design.md): the vehicle and mission it writes,
// flown as `simspace run` flies them in 6-DOF, reach the target orbit within the
// requirements' tolerances and keep every limit; levels.csv records each level's design and
// its 6-DOF miss.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/design/design_job.hpp"
#include "simspace/design/level3_problem.hpp"
#include "simspace/design/vehicle_text.hpp"
#include "simspace/design/requirements.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_flight.hpp"
#include "simspace/io/mission_problem.hpp"
#include "simspace/sim/trajectory.hpp"
#include "simspace/staging/staging.hpp"
#include "simspace_testing.hpp"

namespace simspace::testing {
namespace {

namespace fs = std::filesystem;
constexpr double k_deg = constants::k_deg;

// A whole design flies thousands of runs: about 30 times slower under AddressSanitizer (the
// liquid example took 636 s there, measured), too slow for the sanitizer pass of the suite.
// These tests run in the other builds; the known answers and the corpus's small design run
// in every build.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool k_whole_designs = false;
#else
constexpr bool k_whole_designs = true;
#endif
#define SIMSPACE_SKIP_UNDER_SANITIZER() \
  if (!k_whole_designs) GTEST_SKIP() << "a whole design: run in the release build"
// The acceptance band for the written design flown in 6-DOF.
constexpr double k_orbit_tol_m = 2000.0;
constexpr double k_inclination_tol_rad = 0.05 * k_deg;

struct Flown {
  sim::RunResult run;
  double perigee_m = 0.0, apogee_m = 0.0, inclination_rad = 0.0, max_q_pa = 0.0;
};

/// Flies `mission` as `simspace run` would (its own dof: 6).
Flown fly(const fs::path& mission) {
  const io::ConfigNode root = io::load_config(mission);
  Flown f;
  f.run = io::fly_mission(io::build_mission_parts(root)).result;
  const std::vector<double>& last = f.run.trajectory.rows.back();
  f.perigee_m = last[sim::column_index("perigee_altitude")];
  f.apogee_m = last[sim::column_index("apogee_altitude")];
  f.inclination_rad = last[sim::column_index("orbit_i")];
  for (double q : f.run.trajectory.column("qbar")) {
    if (std::isfinite(q)) f.max_q_pa = std::max(f.max_q_pa, q);
  }
  return f;
}

struct Designed {
  design::DesignRequirements req;
  design::DesignResult result;
  fs::path dir;
};

Designed design_example(const std::string& name) {
  Designed d;
  d.req = design::read_requirements(source_dir() / "examples" / "design" / (name + ".yaml"));
  d.dir = fs::temp_directory_path() / ("simspace_design_" + name);
  fs::remove_all(d.dir);
  d.result = design::run_design(d.req, d.dir, [](const std::string&) {});
  return d;
}

void expect_on_target(const Designed& d, const Flown& f) {
  ASSERT_EQ(f.run.status, sim::RunStatus::completed) << f.run.message;
  EXPECT_NEAR(f.perigee_m, d.req.target.perigee_altitude_m, k_orbit_tol_m);
  EXPECT_NEAR(f.apogee_m, d.req.target.apogee_altitude_m, k_orbit_tol_m);
  EXPECT_NEAR(f.inclination_rad, d.req.target.inclination_rad, k_inclination_tol_rad);
  if (d.req.limits.max_dynamic_pressure_pa) {
    EXPECT_LE(f.max_q_pa, 1.002 * *d.req.limits.max_dynamic_pressure_pa);  // level 3's tolerance
  }
}

TEST(DesignSlv3Class, TheWrittenDesignReachesTheOrbitIn6DofWhereLevel1sMissesIt) {
  SIMSPACE_SKIP_UNDER_SANITIZER();
  const Designed d = design_example("slv3_class");
  ASSERT_TRUE(d.result.met) << d.result.message;
  expect_on_target(d, fly(d.dir / "mission.yaml"));
  // Level 1's vehicle on the template's first-guess steering misses by hundreds of km.
  const design::LevelRecord& level1 = d.result.records.front();
  ASSERT_EQ(level1.level, "1");
  EXPECT_GT(level1.miss.largest_miss_m(), 100e3);
  // The cycles make the vehicle lighter than level 1's and still carry the payload.
  const auto& summary_file = d.dir / "summary.json";
  ASSERT_TRUE(fs::exists(summary_file));
  ASSERT_TRUE(fs::exists(d.dir / "levels.csv"));
  double final_liftoff = 0.0, final_payload = 0.0;
  for (const design::LevelRecord& r : d.result.records) {
    if (r.step == "trajectory" && r.cycle == d.result.final_cycle) {
      final_liftoff = r.liftoff_mass_kg;
      final_payload = r.payload_kg;
    }
  }
  EXPECT_LT(final_liftoff, 0.9 * level1.liftoff_mass_kg);
  EXPECT_GE(final_payload, d.req.payload_kg - d.req.payload_tolerance_kg);
  // Cycling the two algorithms beats one trajectory step followed by one profile step (the
  // first profile record): measured 10,500.7 kg against 17,603.4 kg.
  double one_pass_each = 0.0;
  for (const design::LevelRecord& r : d.result.records) {
    if (r.step == "profile") {
      one_pass_each = r.liftoff_mass_kg;
      break;
    }
  }
  EXPECT_LT(final_liftoff, 0.8 * one_pass_each);

  // The paper's level 3 (method of multipliers, sensitivity-directed inner search, multipliers
  // estimated at the start) on the written design's own 6-DOF problem, from the same start as
  // SLSQP: the payloads agree within 0.1 % (measured: 41.0225 kg in 456 runs against 41.0225 kg
  // in 64).
  const fs::path file = d.dir / "level3" / ("cycle" + std::to_string(d.result.final_cycle) + "_trajectory2.yaml");
  ASSERT_TRUE(fs::exists(file));
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string slsqp = "  method: \"nlopt:LD_SLSQP\"\n";
  ASSERT_NE(text.find(slsqp), std::string::npos);
  text.replace(text.find(slsqp), slsqp.size(),
               "  method: multipliers\n  minimiser: sensitivity_directed\n"
               "  initial_multipliers: least_squares\n  max_outer: 20\n  multiplier_tol: 1e-3\n");
  const io::ConfigNode root = io::parse_config(text, file);
  const std::shared_ptr<io::MissionProblem> problem = io::load_mission_problem(root, file);
  root.require_all_used();
  const trajopt::MissionNlpResult sd = trajopt::solve_mission_nlp(problem->nlp, problem->options, {});
  EXPECT_LE(sd.best.max_violation, 1.0);
  constexpr double k_level3_agreement = 1e-3;  // the 0.1 %
  EXPECT_NEAR(sd.values_si[0], final_payload, k_level3_agreement * final_payload);
}

TEST(DesignTwoStageLiquid, TheWrittenDesignReachesTheOrbitIn6DofWithItsPropellantReserve) {
  SIMSPACE_SKIP_UNDER_SANITIZER();
  const Designed d = design_example("two_stage_liquid");
  ASSERT_TRUE(d.result.met) << d.result.message;
  const Flown f = fly(d.dir / "mission.yaml");
  expect_on_target(d, f);
  double left = 0.0;
  for (double kg : f.run.propellant_left_kg) left += kg;
  EXPECT_GE(left, *d.req.limits.min_propellant_reserve_kg - 0.5);  // level 3's tolerance
}

}  // namespace
}  // namespace simspace::testing

namespace simspace::testing {
namespace {

constexpr double k_known_answer_tol_kg = 0.1;  // the bar

/// The analytic optimum of eq. 41-43 for the free-space requirements.
staging::StagingResult free_space_optimum(const design::DesignRequirements& req) {
  staging::StagingProblem sp;
  sp.payload_kg = req.payload_kg;
  sp.ideal_velocity_m_s = *req.target.speed_m_s;
  for (const design::StageRequirement& s : req.stages) {
    sp.stages.push_back({constants::k_g0_m_s2 * s.isp_vacuum_s, s.structural_ratio});
  }
  return staging::min_liftoff_mass_staging(sp);
}

design::DesignRequirements free_space_requirements(const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path fixtures = source_dir() / "tests" / "fixtures" / "design";
  for (const char* f : {"free_space.yaml", "free_space_mission.yaml"}) fs::copy_file(fixtures / f, dir / f);
  return design::read_requirements(dir / "free_space.yaml");
}

TEST(DesignKnownAnswer, WithoutGravityDragOrLossesEveryLevelIsTheAnalyticStagingOptimum) {
  const fs::path dir = fs::temp_directory_path() / "simspace_design_free_space";
  const design::DesignRequirements req = free_space_requirements(dir);
  const staging::StagingResult optimum = free_space_optimum(req);
  ASSERT_EQ(optimum.status, staging::StagingStatus::optimal);
  const design::DesignResult r = design::run_design(req, dir / "out", [](const std::string&) {});
  ASSERT_TRUE(r.met) << r.message;
  for (const design::LevelRecord& rec : r.records) {
    if (rec.step == "profile") continue;  // sized, not flown: its trajectory step follows
    EXPECT_NEAR(rec.liftoff_mass_kg, optimum.liftoff_mass_kg, k_known_answer_tol_kg)
        << "level " << rec.level << " cycle " << rec.cycle << " " << rec.step;
    EXPECT_NEAR(rec.payload_kg, req.payload_kg, k_known_answer_tol_kg);
  }
}

TEST(DesignKnownAnswer, TheProfileStepFromAnUnevenSplitFindsTheAnalyticOptimum) {
  const fs::path dir = fs::temp_directory_path() / "simspace_design_free_space_split";
  design::DesignRequirements req = free_space_requirements(dir);
  req.profile_step = 0.5;
  const staging::StagingResult optimum = free_space_optimum(req);
  // Stage 1 10 % heavier and stage 2 10 % lighter than the optimum, structure by the ratios.
  std::vector<design::StageMasses> m;
  for (std::size_t j = 0; j < 2; ++j) {
    const double eps = req.stages[j].structural_ratio;
    const double mp = optimum.stages[j].propellant_kg * (j == 0 ? 1.1 : 0.9);
    m.push_back({mp, eps / (1.0 - eps) * mp});
  }
  fs::create_directories(dir / "out" / "level3");
  fs::copy_file(dir / "free_space_mission.yaml", dir / "out" / "mission_template.yaml");
  {
    std::ofstream(dir / "out" / "vehicle.yaml") << design::vehicle_text(req, m, req.payload_kg, "test");
    std::ofstream(dir / "out" / "mission.yaml") << "include: [mission_template.yaml]\n";
  }
  design::LevelRecord start;
  start.stages = m;
  start.payload_kg = req.payload_kg;
  design::Level3State state = design::start_level3(req, start);
  double liftoff = 0.0;
  for (int cycle = 1; cycle <= 4; ++cycle) {
    const design::LevelRecord p = design::level3_step(req, dir / "out", cycle, state, [](const std::string&) {},
                                                      design::Level3Step::profile, 1);
    liftoff = p.liftoff_mass_kg;
    std::ofstream(dir / "out" / "vehicle.yaml") << design::vehicle_text(req, state.stages, req.payload_kg, "test");
  }
  EXPECT_NEAR(liftoff, optimum.liftoff_mass_kg, k_known_answer_tol_kg);
  for (std::size_t j = 0; j < 2; ++j) {
    EXPECT_NEAR(state.stages[j].propellant_kg, optimum.stages[j].propellant_kg, k_known_answer_tol_kg);
  }
}

}  // namespace
}  // namespace simspace::testing

namespace simspace::testing {
namespace {

/// The corpus's small two-stage design with `threads` threads per gradient.
design::DesignResult small_design(int threads) {
  const fs::path dir = fs::temp_directory_path() / ("simspace_design_threads_" + std::to_string(threads));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path base = source_dir() / "tests" / "corpus" / "base";
  fs::copy_file(base / "design_mission.yaml", dir / "design_mission.yaml");
  std::ifstream in(base / "design.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string pass = "  - {dof: 3}";
  text.replace(text.find(pass), pass.size(), "  - {dof: 3, solver: {threads: " + std::to_string(threads) + "}}");
  std::ofstream(dir / "design.yaml") << text;
  return design::run_design(design::read_requirements(dir / "design.yaml"), dir / "out",
                            [](const std::string&) {});
}

TEST(DesignThreads, OneAndTwoThreadsGiveTheSameDesignBitForBit) {
  SIMSPACE_SKIP_UNDER_SANITIZER();
  const design::DesignResult one = small_design(1);
  const design::DesignResult two = small_design(2);
  ASSERT_EQ(one.records.size(), two.records.size());
  for (std::size_t i = 0; i < one.records.size(); ++i) {
    EXPECT_EQ(one.records[i].liftoff_mass_kg, two.records[i].liftoff_mass_kg) << i;
    EXPECT_EQ(one.records[i].payload_kg, two.records[i].payload_kg) << i;
    EXPECT_EQ(one.records[i].runs, two.records[i].runs) << i;
  }
}

}  // namespace
}  // namespace simspace::testing
