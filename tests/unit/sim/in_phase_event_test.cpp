// In-phase events (PhaseConfig::events): an item dropped at a time inside a phase leaves the
// vehicle lighter from that instant on, without ending the phase; an event whose condition
// already holds at the phase start fires there; each firing is recorded.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "free_space_mission.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::sim {
namespace {

constexpr double k_item_kg = 150.0;

std::shared_ptr<MissionConfig> coast_with_item(std::vector<PhaseEvent> events) {
  vehicle::StageConfig st;
  st.name = "stage";
  st.dry.mass_kg = 500.0;
  st.dry.inertia_cg_body_kg_m2 = Vec3(100.0, 400.0, 400.0).asDiagonal();
  vehicle::VehicleConfig vc;
  vc.stages.push_back(st);
  vehicle::ItemConfig item;
  item.name = "fairing";
  item.mass.mass_kg = k_item_kg;
  item.mass.inertia_cg_body_kg_m2 = Vec3(10.0, 20.0, 20.0).asDiagonal();
  vc.items.push_back(item);
  auto m = testing::free_space_mission(std::make_shared<vehicle::Vehicle>(vc), Dof::three);
  PhaseConfig p = testing::phase("coast", "rk4", 0.5, testing::at_phase_time(10.0));
  p.steering = std::make_shared<guidance::HoldAttitude>(guidance::HoldAttitude::at_phase_start());
  p.events = std::move(events);
  m->phases.push_back(p);
  return m;
}

PhaseEvent drop_fairing(EndCondition when) {
  PhaseEvent e;
  e.when = std::move(when);
  e.jettison = {"fairing"};
  return e;
}

TEST(InPhaseEvent, AnItemDroppedAtATimeLightensTheVehicleFromThatInstant) {
  EndCondition at4 = testing::at_phase_time(4.0);
  at4.label = "event.time_in_phase";
  const FlightModel model(coast_with_item({drop_fairing(at4)}));
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const auto fired = std::find_if(r.events.begin(), r.events.end(), [](const EventRecord& e) {
    return e.kind == EventKind::phase_event;
  });
  ASSERT_NE(fired, r.events.end());
  EXPECT_DOUBLE_EQ(fired->t_s, 4.0);
  EXPECT_FALSE(fired->ends_phase);
  EXPECT_EQ(fired->state.size(), model.layout().size);  // the separation state, for range safety
  const std::size_t mass = column_index("mass");
  EXPECT_DOUBLE_EQ(fired->sample.at(mass), 500.0);  // recorded after the drop
  EXPECT_DOUBLE_EQ(r.trajectory.rows.front().at(mass), 500.0 + k_item_kg);
  EXPECT_DOUBLE_EQ(r.trajectory.rows.back().at(mass), 500.0);
  EXPECT_DOUBLE_EQ(r.final_time_s, 10.0);  // the phase went on to its own end
  // The rows before 4 s carry the item.
  for (const auto& row : r.trajectory.rows) {
    if (row.at(0) < 4.0) {
      EXPECT_DOUBLE_EQ(row.at(mass), 500.0 + k_item_kg) << row.at(0);
    }
  }
}

TEST(InPhaseEvent, AConditionAlreadyMetAtThePhaseStartFiresThere) {
  // Altitude rising through 1,000 km, flown from 2,000 km: already above at the start.
  EndCondition above;
  above.kind = EndCondition::Kind::altitude;
  above.value = 1.0e6;
  above.direction = ode::Direction::rising;
  above.label = "event.altitude";
  const FlightModel model(coast_with_item({drop_fairing(above)}));
  const RunResult r = run_mission(model);
  ASSERT_EQ(r.reason, StopReason::completed) << r.message;
  const long fired = std::count_if(r.events.begin(), r.events.end(), [](const EventRecord& e) {
    return e.kind == EventKind::phase_event;
  });
  EXPECT_EQ(fired, 1);  // once, not again
  EXPECT_DOUBLE_EQ(r.trajectory.rows.back().at(column_index("mass")), 500.0);
  const auto e = std::find_if(r.events.begin(), r.events.end(), [](const EventRecord& ev) {
    return ev.kind == EventKind::phase_event;
  });
  EXPECT_DOUBLE_EQ(e->t_s, 0.0);
}

}  // namespace
}  // namespace simspace::sim
