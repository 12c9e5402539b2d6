/// summary.json's event lists from typed event records (sim::EventRecord::kind), on the Delta II
/// example: nine strap-on burnouts, six of which do not end their phase.

#include "simspace/io/run_outputs.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace_testing.hpp"

namespace simspace::io {
namespace {

TEST(RunSummary, ListsEveryBurnoutWhetherOrNotItEndsAPhase) {
  const std::vector<std::string> three_dof{"simulation.dof=3"};
  const auto mission =
      load_mission(testing::source_dir() / "examples/delta2/mission.yaml", three_dof);
  const sim::FlightModel model(mission);
  const sim::RunResult r = sim::run_mission(model);
  ASSERT_EQ(r.reason, sim::StopReason::completed) << r.message;
  const nlohmann::json j = run_summary(*mission, r);
  std::set<std::string> burnt;
  int ending_a_phase = 0;
  for (const auto& b : j.at("burnouts")) {
    EXPECT_EQ(b.at("kind"), "burnout");
    burnt.insert(b.at("event").get<std::string>());
    if (b.at("ends_phase").get<bool>()) ++ending_a_phase;
  }
  // Six ground-lit and three air-lit GEMs and the core's RS-27A; the second stage's burns end
  // on time. Three of the burnouts end their phase (one per group, and the core).
  EXPECT_EQ(burnt.size(), 10u);
  EXPECT_EQ(ending_a_phase, 3);
  EXPECT_TRUE(burnt.count("burnout(gem_b3_motor)")) << j.at("burnouts").dump();
  EXPECT_TRUE(burnt.count("end.burnout(rs27a)")) << j.at("burnouts").dump();
  // Every event carries its kind; the last one ends the last phase.
  for (const auto& e : j.at("events")) EXPECT_TRUE(e.contains("kind"));
  EXPECT_EQ(j.at("events").back().at("kind"), "end_condition");
  EXPECT_TRUE(j.at("events").back().at("ends_phase").get<bool>());
}

}  // namespace
}  // namespace simspace::io
