// World: the robot lowered on the tether from the hovering UAV touches down
// on the terrain below and takes its tilt; then it drives over the terrain.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/world.h"

namespace nadir::sim {
namespace {

SceneSpec slope_scene() {
  SceneSpec s;
  s.terrain.size_m = {3, 3};
  s.terrain.noise_amplitude_m = 0;
  s.terrain.texel_m = 0.01;
  s.terrain.slopes.push_back({{0.0, 0.0}, {1.6, 1.6}, 90, 8});  // rises to the east
  s.uav.altitude_m = 2.5;
  s.uav.sway_enabled = false;
  s.uav.winch_speed_m_s = 0.5;
  s.robot_placement.state = RobotState::kHanging;
  return s;
}

TEST(World, LoweredRobotTouchesDownAndTiltsWithTheGround) {
  Expected<World> w = World::build(slope_scene());
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_EQ(w->robot.state(), RobotState::kHanging);
  const double top0 = w->robot.tag_center_world().z();
  EXPECT_NEAR(top0, 2.5, 1e-9) << "hangs right below the UAV on a zero tether";
  w->uav.command_tether(5.0);  // more than enough to reach the ground
  double t_down = -1;
  for (int k = 0; k < 1000 && t_down < 0; ++k) {
    w->step(0.01);
    if (w->robot.state() == RobotState::kHanging) {
      // Hanging: the tether length sets the height, less what the swing
      // (at most 1 deg off the vertical) lifts it by.
      const double tether_m = w->uav.tether_m();
      EXPECT_NEAR(w->robot.tag_center_world().z(), 2.5 - tether_m,
                  tether_m * (1 - std::cos(M_PI / 180)) + 1e-9);
    } else {
      t_down = w->uav.time_s();
    }
  }
  ASSERT_EQ(w->robot.state(), RobotState::kOnGround);
  EXPECT_NEAR(w->robot.pose().tilt_deg, 8.0, 0.3);
  const Eigen::Vector3d base = w->robot.pose().base_center_m;
  EXPECT_NEAR(base.z(), w->terrain->height_m(base.x(), base.y()), 0.01);
  EXPECT_GT(base.z(), 0.05) << "landed on the ramp, above the datum";
  // Lowered at 0.5 m/s from 2.5 m to the ground under it: seconds, not instantly.
  EXPECT_NEAR(t_down, (2.5 - 0.2 - base.z()) / 0.5, 0.05);
  // Further steps leave it on the ground; it drives east up the slope.
  w->robot.place(w->terrain, base.x(), base.y(), 90);
  for (int k = 0; k < 20; ++k) {
    w->step(0.05);
    w->robot.drive(0.3, 0, 0.05);
  }
  EXPECT_EQ(w->robot.state(), RobotState::kOnGround);
  EXPECT_GT(w->robot.pose().base_center_m.z(),
            base.z() + 0.3 * 1.0 * std::tan(8 * M_PI / 180) - 0.01);
}

}  // namespace
}  // namespace nadir::sim
