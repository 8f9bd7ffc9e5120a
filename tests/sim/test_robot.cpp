// Robot: the tag image from the AprilTag family, settling on the terrain
// (tilt on a slope, dropping into a ditch), driving, and hanging.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/robot.h"
#include "engine/sim/terrain.h"

namespace nadir::sim {
namespace {

std::shared_ptr<const Terrain> ground() {
  TerrainSpec t;
  t.size_m = {5, 5};
  t.noise_amplitude_m = 0.0;
  t.texel_m = 0.01;
  t.slopes.push_back({{1.2, 0.0}, {1.6, 1.2}, 90, 12});     // rises to the east
  t.ditches.push_back({{-2, -1.2}, {0, -1.2}, 1.0, 0.15});  // wider than the robot
  return std::make_shared<const Terrain>(Terrain::generate(t, 1));
}

TEST(Robot, TiltsOnSlope) {
  Expected<Robot> r = Robot::create({});
  ASSERT_TRUE(r.ok()) << r.error().message;
  r->place(ground(), 1.2, 0.0, 90);  // facing uphill
  EXPECT_NEAR(r->pose().tilt_deg, 12.0, 0.3);
  // Facing uphill: the forward axis points up the slope.
  EXPECT_NEAR(std::asin(r->pose().world_from_robot.col(0).z()) * 180 / M_PI, 12.0, 0.3);
  r->place(ground(), 1.2, 0.0, 0);  // across the slope: it rolls instead
  EXPECT_NEAR(r->pose().tilt_deg, 12.0, 0.3);
  EXPECT_NEAR(r->pose().world_from_robot.col(0).z(), 0.0, 1e-3);
}

TEST(Robot, LevelOnFlatAndDropsIntoDitch) {
  Expected<Robot> r = Robot::create({});
  ASSERT_TRUE(r.ok());
  const auto g = ground();
  r->place(g, -1.0, 1.0, 0);
  EXPECT_NEAR(r->pose().tilt_deg, 0.0, 0.1);
  EXPECT_NEAR(r->pose().base_center_m.z(), 0.0, 0.005);
  EXPECT_NEAR(r->tag_center_world().z(), 0.2, 0.005);
  r->place(g, -1.0, -1.2, 90);  // along the ditch, in its bottom
  EXPECT_LT(r->pose().base_center_m.z(), -0.09);
  // Driving out of the ditch across it climbs back to level ground.
  r->place(g, -1.0, -1.2, 0);
  for (int k = 0; k < 40; ++k) r->drive(0.5, 0, 0.1);  // 2 m north
  EXPECT_NEAR(r->pose().base_center_m.y(), 0.8, 1e-9);
  EXPECT_NEAR(r->pose().base_center_m.z(), 0.0, 0.005);
}

TEST(Robot, DriveTurnsClockwise) {
  Expected<Robot> r = Robot::create({});
  ASSERT_TRUE(r.ok());
  r->place(ground(), -1.0, 1.0, 0);
  r->drive(0, 30, 3);  // 90 deg right: now facing east
  EXPECT_NEAR(r->pose().heading_deg, 90.0, 1e-9);
  r->drive(0.2, 0, 1);
  EXPECT_NEAR(r->pose().base_center_m.x(), -0.8, 1e-9);
}

TEST(Robot, HangsBelowUav) {
  Expected<Robot> r = Robot::create({});
  ASSERT_TRUE(r.ok());
  UavPose u;
  u.position_m = {0.5, 0.2, 3.0};
  u.yaw_deg = 30;
  r->hang(u, 1.0);
  EXPECT_EQ(r->state(), RobotState::kHanging);
  EXPECT_NEAR(r->tag_center_world().z(), 2.0, 1e-12);
  EXPECT_NEAR(r->pose().heading_deg, 30.0, 1e-12);
}

TEST(Robot, RayHitsTagOnTop) {
  Expected<Robot> r = Robot::create({});
  ASSERT_TRUE(r.ok());
  r->place(ground(), -1.0, 1.0, 0);
  double t;
  Eigen::Vector3d n;
  Eigen::Vector3f a;
  ASSERT_TRUE(r->intersect({-1.0, 1.0, 2.0}, {0, 0, -1}, 10, &t, &n, &a));
  EXPECT_NEAR(t, 1.8, 0.005);
  EXPECT_GT(n.z(), 0.99);
  // The tag's outer black border: 1 cell (0.305 / 8) inside its edge.
  const double cell = 0.305 / 8;
  ASSERT_TRUE(r->intersect({-1.0 + 0.1525 - 0.5 * cell, 1.0, 2.0}, {0, 0, -1}, 10, &t, &n, &a));
  EXPECT_LT(a.x(), 0.1f);
  // Just outside the black border: white.
  ASSERT_TRUE(r->intersect({-1.0 + 0.1525 + 0.5 * cell, 1.0, 2.0}, {0, 0, -1}, 10, &t, &n, &a));
  EXPECT_GT(a.x(), 0.8f);
  // Tag corners are tag_size apart.
  const auto c = r->tag_corners_world();
  EXPECT_NEAR((c[1] - c[0]).norm(), 0.305, 1e-12);
}

TEST(Robot, RejectsUnknownFamilyAndId) {
  RobotSpec s;
  s.tag_family = "tag99h1";
  Expected<Robot> r = Robot::create(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("tag99h1"), std::string::npos);
  s.tag_family = "tag16h5";
  s.tag_id = 500;
  r = Robot::create(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("tag_id"), std::string::npos);
}

}  // namespace
}  // namespace nadir::sim
