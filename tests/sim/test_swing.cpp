// The hanging robot's swing on the tether (issue 10): it touches down off the
// point under the UAV by the swing angle x the hanging length, the same for a
// seed, and right under the UAV with the swing switched off.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/swing.h"
#include "engine/sim/world.h"

namespace nadir::sim {
namespace {

SceneSpec flat_scene(std::uint32_t seed) {
  SceneSpec s;
  s.seed = seed;
  s.terrain.size_m = {3, 3};
  s.terrain.noise_amplitude_m = 0;
  s.terrain.texel_m = 0.02;
  s.uav.altitude_m = 2.5;
  s.uav.winch_speed_m_s = 0.5;
  s.robot_placement.state = RobotState::kHanging;
  return s;
}

struct Touchdown {
  Eigen::Vector2d offset_m{0, 0};  // base centre from under the UAV
  double hanging_m = 0;            // line and robot at the touch-down step
};

Touchdown lower_to_ground(const SceneSpec& spec) {
  Expected<World> w = World::build(spec);
  EXPECT_TRUE(w.ok()) << w.error().message;
  if (!w.ok()) return {};
  w->uav.command_tether(5.0);  // more than enough to reach the ground
  Touchdown out;
  for (int k = 0; k < 1000 && w->robot.state() == RobotState::kHanging; ++k) {
    w->step(0.01);
    out.hanging_m = w->uav.tether_m() + w->robot.spec().size_m.z();
  }
  EXPECT_EQ(w->robot.state(), RobotState::kOnGround);
  out.offset_m = w->robot.pose().base_center_m.head<2>() - w->uav.pose().position_m.head<2>();
  return out;
}

TEST(Swing, StaysWithinItsAmplitudeAndKeepsThePendulumsPeriod) {
  Swing swing(7);
  const double length_m = 2.0, period_s = 2 * M_PI * std::sqrt(length_m / 9.81);
  const Eigen::Vector2d start = swing.angle_deg(1.0);
  double largest_deg = 0;
  for (int k = 0; k < 100; ++k) {
    swing.step(period_s / 100, length_m);
    largest_deg = std::max(largest_deg, swing.angle_deg(1.0).norm());
  }
  EXPECT_LE(largest_deg, 1.0 + 1e-12);
  EXPECT_NEAR(largest_deg, 1.0, 0.01) << "the ellipse's major axis is the amplitude";
  EXPECT_NEAR((swing.angle_deg(1.0) - start).norm(), 0.0, 1e-9) << "back after one period";
}

TEST(Swing, TouchesDownOffTheVerticalWithinAmplitudeTimesLength) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const Touchdown t = lower_to_ground(flat_scene(seed));
    const double bound_m = t.hanging_m * std::sin(1.0 * M_PI / 180);
    // The flattest ellipse is 0.2 of the amplitude across: never plumb.
    EXPECT_GT(t.offset_m.norm(), 0.2 * bound_m - 1e-6) << "seed " << seed;
    EXPECT_LE(t.offset_m.norm(), bound_m + 1e-9) << "seed " << seed;
  }
}

TEST(Swing, SameSeedSameTouchdownOtherSeedElsewhere) {
  const Touchdown a = lower_to_ground(flat_scene(3)), b = lower_to_ground(flat_scene(3));
  EXPECT_EQ(a.offset_m.x(), b.offset_m.x());
  EXPECT_EQ(a.offset_m.y(), b.offset_m.y());
  const Touchdown c = lower_to_ground(flat_scene(4));
  EXPECT_GT((c.offset_m - a.offset_m).norm(), 1e-4);
}

TEST(Swing, SwitchedOffTouchesDownRightBelow) {
  SceneSpec off = flat_scene(3);
  off.uav.swing_enabled = false;
  EXPECT_LT(lower_to_ground(off).offset_m.norm(), 1e-12);
  SceneSpec still = flat_scene(3);
  still.uav.swing_amplitude_deg = 0;
  EXPECT_LT(lower_to_ground(still).offset_m.norm(), 1e-12);
}

TEST(Swing, AmplitudeScalesTheOffset) {
  SceneSpec wide = flat_scene(5);
  wide.uav.swing_amplitude_deg = 3.0;
  const Touchdown t1 = lower_to_ground(flat_scene(5)), t3 = lower_to_ground(wide);
  // Same phase history (the rate depends on the length only): 3x as far,
  // to within the step the wider swing's higher base touches down later.
  EXPECT_NEAR(t3.offset_m.norm() / t1.offset_m.norm(), 3.0, 0.1);
}

// The renderer draws the robot from its pose: hanging, the tag is off the
// UAV's vertical by the line's length x the swing, and the box tilts with it.
TEST(Swing, HangingRobotIsWhereTheLineSwungIt) {
  Expected<World> w = World::build(flat_scene(2));
  ASSERT_TRUE(w.ok()) << w.error().message;
  w->uav.command_tether(1.5);
  for (int k = 0; k < 400; ++k) w->step(0.01);
  ASSERT_EQ(w->robot.state(), RobotState::kHanging);
  const double swing_rad = w->swing_deg().norm() * M_PI / 180;
  ASSERT_GT(swing_rad, 0);
  const Eigen::Vector3d tag = w->robot.tag_center_world(), uav = w->uav.pose().position_m;
  EXPECT_NEAR((tag - uav).head<2>().norm(), 1.5 * std::sin(swing_rad), 1e-9);
  EXPECT_NEAR(uav.z() - tag.z(), 1.5 * std::cos(swing_rad), 1e-9);
  EXPECT_NEAR(w->robot.pose().tilt_deg, swing_rad * 180 / M_PI, 1e-9);
}

}  // namespace
}  // namespace nadir::sim
