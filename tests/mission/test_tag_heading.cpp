// The robot's heading from its tag: the direction from the tag's bottom edge
// to its top edge, turned by the vehicle's yaw; checked on corners and
// against the simulator's robot at touch-down.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/auto_operator.h"
#include "mission/camera/track_observation.h"
#include "mission/memory_store.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"

namespace nadir {
namespace {

// A tag upright on screen (its top edge up), turned by `screen_deg`
// clockwise about (100, 100); corners in AprilTag's order.
TagCorners turned_tag(double screen_deg) {
  const double a = screen_deg * M_PI / 180;
  const double local[4][2] = {{-10, 10}, {10, 10}, {10, -10}, {-10, -10}};  // bl br tr tl
  TagCorners c;
  for (int k = 0; k < 4; ++k)
    c[std::size_t(k)] = {100 + local[k][0] * std::cos(a) - local[k][1] * std::sin(a),
                         100 + local[k][0] * std::sin(a) + local[k][1] * std::cos(a)};
  return c;
}

TEST(TagHeading, FollowsTheTagAndTheVehicleYaw) {
  EXPECT_NEAR(tag_heading_deg(turned_tag(0), 0), 0, 1e-9);
  EXPECT_NEAR(tag_heading_deg(turned_tag(90), 0), 90, 1e-9) << "top edge to the right wing";
  EXPECT_NEAR(tag_heading_deg(turned_tag(-90), 0), 270, 1e-9);
  EXPECT_NEAR(tag_heading_deg(turned_tag(30), 45), 75, 1e-9);
  EXPECT_NEAR(tag_heading_deg(turned_tag(-30), 10), 340, 1e-9);
}

double angle_between_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180 ? 360 - d : d;
}

// The mission lowers the robot facing the vehicle's nose (yaw 45 after the
// rotation); the first tracked samples give the robot's true heading.
TEST(TagHeading, MatchesTheSimulatedRobotAtTouchDown) {
  auto sim = SimDevices::create({"flat_no_cables", 3, false});
  ASSERT_TRUE(sim.ok()) << sim.error().message;
  MemoryMissionStore store;
  ManualClock clock;
  MissionConfig config;
  config.control_period_s = 0.2;
  Mission mission((*sim)->devices(), store, clock, config, /*synchronous_work=*/true);
  ASSERT_TRUE(mission.open(sim_mission_info("test", "flat_no_cables", 3, config, **sim)));
  AutoOperator op(mission, nullptr);
  const MissionModel& m = mission.model();
  while (!is_terminal(m.state) && m.t_s < 300 && !(m.state == MissionState::Track && m.last_fix)) {
    op.act();
    clock.advance(0.1);
    mission.update();
  }
  ASSERT_TRUE(m.last_fix) << "no fix; state " << mission_state_name(m.state);
  const auto truth = (*sim)->touchdown_truth();
  ASSERT_TRUE(truth);
  ASSERT_TRUE(std::isfinite(m.last_fix->heading_deg));
  EXPECT_LT(angle_between_deg(m.last_fix->heading_deg, truth->heading_deg), 3.0)
      << "tag " << m.last_fix->heading_deg << " deg, robot " << truth->heading_deg << " deg";
}

}  // namespace
}  // namespace nadir
