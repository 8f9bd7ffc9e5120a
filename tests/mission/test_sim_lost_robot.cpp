// A whole simulated mission whose robot is driven out of the nadir camera's
// view while tracking: the ROBOT LOST warning, the UAV's hold and search in
// the archive, and the robot found again by the search.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mission/alarm_keys.h"
#include "mission/auto_operator.h"
#include "mission/memory_store.h"
#include "mission/sim/sim_devices.h"

namespace nadir {
namespace {

// The robot is driven 2.5 m north-east at 1 m/s, out of the nadir camera's
// view and past the corners of the old pattern, which ended at the first
// corner beyond the 2 m radius: that one never found it (nor 5 of 16 cases
// over 8 headings at 2.0 and 2.5 m); the corners pulled onto the circle
// find all 16 (README, "A lost robot").
TEST(SimLostRobot, DrivenOutOfViewItIsSearchedForAndFoundAgain) {
  auto sim = SimDevices::create({"flat_no_cables", 3, false});
  ASSERT_TRUE(sim.ok()) << sim.error().message;
  MemoryMissionStore store;
  ManualClock clock;
  MissionConfig config;
  config.operator_name = "sim";
  config.control_period_s = 0.2;
  Mission mission((*sim)->devices(), store, clock, config, /*synchronous_work=*/true);
  ASSERT_TRUE(mission.open(MissionInfo{}).ok());
  const MissionModel& m = mission.model();
  SimDevices* devices = sim->get();
  AutoOperator op(mission, nullptr);
  const auto step = [&] {
    clock.advance(0.1);
    mission.update();
  };
  while (m.state != MissionState::Track && !is_terminal(m.state) && m.t_s < 600) {
    op.act();
    step();
  }
  ASSERT_EQ(m.state, MissionState::Track);
  for (int i = 0; i < 20; ++i) step();
  ASSERT_TRUE(m.last_fix.has_value()) << "the tag is seen after touch-down";

  // Turned 45 deg, then faster than the UAV's centering may follow
  // (0.3 m/s), then it stops. (Straight ahead or back, 2.5 m from this
  // site, the pattern misses it: experiment-search, README "A lost robot".)
  devices->drive_robot(0, 90);
  for (int i = 0; i < 5; ++i) step();
  devices->drive_robot(1.0, 0);
  for (int i = 0; i < 25; ++i) step();
  devices->drive_robot(0, 0);
  for (int i = 0; i < 50 && !m.robot_lost; ++i) step();
  ASSERT_TRUE(m.robot_lost) << "out of view";
  EXPECT_FALSE(m.track.back().detected);
  EXPECT_GT(m.last_fix->range_m, 1.0) << "the last fix keeps its numbers, the sample has none";
  const Alarm* lost = m.alarms.open_with_key(alarm_key::kTrackLost);
  ASSERT_NE(lost, nullptr);
  EXPECT_EQ(lost->severity, AlarmSeverity::Warning);
  const int lost_id = lost->id;  // the list grows: no pointer into it past here

  for (int i = 0; i < 600 && m.robot_lost; ++i) step();
  EXPECT_FALSE(m.robot_lost) << "the search found the robot";
  EXPECT_TRUE(m.alarms.find(lost_id)->cleared);

  int holds = 0, legs = 0, ended = 0;
  for (const EventRecord& e : store.mission(mission.mission_id()).events) {
    if (e.kind != "robot_search") continue;
    const std::string phase = nlohmann::json::parse(e.data_json)["phase"];
    holds += phase == "holding";
    legs += phase == "leg";
    ended += phase == "ended";
  }
  EXPECT_EQ(holds, 1);
  EXPECT_GE(legs, 1) << "the hold alone did not find it: the robot drove on";
  EXPECT_EQ(ended, 1);
}

}  // namespace
}  // namespace nadir
