// The in-process simulated vehicle keeps its semantics (lower until
// touch-down) and gains a retract and absolute moves, each an event.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/sim/sim_devices.h"

namespace nadir {
namespace {

TEST(SimVehicle, RetractLiftsTheRobotAndStowsIt) {
  auto sim = SimDevices::create({"mission_default", 1, false});
  ASSERT_TRUE(sim);
  VehicleLink& v = *(*sim)->devices().vehicle;
  v.command_lower(true);
  for (int i = 0; i < 300 && !v.state().robot_on_ground; ++i) v.step(0.1);
  ASSERT_TRUE(v.state().robot_on_ground);
  const double down_m = v.state().pose.tether_m;
  for (int i = 0; i < 20; ++i) v.step(0.1);
  EXPECT_NEAR(v.state().pose.tether_m, down_m, 1e-9);  // the winch stopped at touch-down

  v.command_retract();
  bool lifted = false;
  for (int i = 0; i < 300 && v.state().pose.tether_m > 0; ++i) {
    v.step(0.1);
    lifted |= !v.state().robot_on_ground;
  }
  EXPECT_TRUE(lifted);
  EXPECT_FALSE(v.state().robot_on_ground);
  EXPECT_NEAR(v.state().pose.tether_m, 0, 1e-9);

  const auto events = v.take_link_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].command, VehicleCommand::WinchLower);
  EXPECT_EQ(events[1].command, VehicleCommand::WinchRetract);
  for (const auto& e : events) EXPECT_EQ(e.kind, LinkEventKind::Accepted);
  EXPECT_TRUE(v.take_link_events().empty());
}

TEST(SimVehicle, MovesToAnAbsolutePositionAndReportsAPerfectLink) {
  auto sim = SimDevices::create({"mission_default", 1, false});
  ASSERT_TRUE(sim);
  VehicleLink& v = *(*sim)->devices().vehicle;
  v.command_move_to(0.5, -0.25);
  for (int i = 0; i < 40; ++i) v.step(0.1);
  EXPECT_NEAR(v.state().pose.north_m, 0.5, 1e-9);
  EXPECT_NEAR(v.state().pose.east_m, -0.25, 1e-9);
  const VehicleState s = v.state();
  EXPECT_TRUE(link_usable(s));
  EXPECT_EQ(s.link.endpoint, "in-process");
  EXPECT_NEAR(s.time_s, 4.0, 1e-6);
  // Small centering corrections are no events; moves are.
  v.command_centering(0.01, 0.0);
  const auto events = v.take_link_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].command, VehicleCommand::Move);
}

}  // namespace
}  // namespace nadir
