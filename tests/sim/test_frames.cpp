// Frames of the simulator: world <-> camera round trips, the camera axes of
// a nadir view, and how yaw maps to line orientation in the image.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"

namespace nadir::sim {
namespace {

TEST(Frames, WorldCameraRoundTrip) {
  UavPose pose;
  pose.position_m = {0.3, -1.2, 2.5};
  pose.yaw_deg = 37;
  pose.pitch_deg = 2.5;
  pose.roll_deg = -1.5;
  const CameraPose cam = nadir_camera_pose(pose, {0.05, 0.02, 0.1});
  const Eigen::Vector3d p(1.0, 2.0, 0.1);
  const Eigen::Vector3d back = camera_to_world(cam, world_to_camera(cam, p));
  EXPECT_LT((back - p).norm(), 1e-12);
  EXPECT_NEAR(cam.world_from_camera.determinant(), 1.0, 1e-12);
}

TEST(Frames, LevelNadirCameraAxes) {
  UavPose pose;
  pose.position_m = {0, 0, 2};
  const CameraPose cam = nadir_camera_pose(pose);
  // Optical axis straight down, image right = east, image up = north (nose).
  EXPECT_LT((cam.world_from_camera.col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
  EXPECT_LT((cam.world_from_camera.col(0) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((cam.world_from_camera.col(1) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  // A point north of the vehicle images above the centre.
  const Pinhole ph = pinhole_from_hfov(640, 480, 50);
  const Eigen::Vector2d px = ph.project(world_to_camera(cam, {0, 0.5, 0}));
  EXPECT_LT(px.y(), ph.cy_px - 10);
  EXPECT_NEAR(px.x(), ph.cx_px, 1e-9);
  // Yaw 90 (nose east): north is now to the image left.
  pose.yaw_deg = 90;
  const Eigen::Vector2d px90 = ph.project(world_to_camera(nadir_camera_pose(pose), {0, 0.5, 0}));
  EXPECT_LT(px90.x(), ph.cx_px - 10);
}

TEST(Frames, PositivePitchLooksForward) {
  UavPose pose;
  pose.position_m = {0, 0, 2};
  pose.pitch_deg = 10;  // nose up: a down-looking camera sees ahead of the vehicle
  const CameraPose cam = nadir_camera_pose(pose);
  EXPECT_GT(cam.world_from_camera.col(2).y(), 0.1);  // the belly swings forward (north)
}

TEST(Frames, StereoRigBaselineAlongImageX) {
  UavPose pose;
  pose.position_m = {1, 2, 3};
  pose.yaw_deg = 45;
  const CameraPose l = stereo_left_pose(pose, 0.24), r = stereo_right_pose(pose, 0.24);
  const Eigen::Vector3d in_left = world_to_camera(l, r.position_m);
  EXPECT_NEAR(in_left.x(), 0.24, 1e-12);
  EXPECT_NEAR(in_left.y(), 0.0, 1e-12);
  EXPECT_NEAR(in_left.z(), 0.0, 1e-12);
}

TEST(Frames, NorthSouthLineOrientation) {
  UavPose pose;
  pose.position_m = {0, 0, 2.5};
  const Eigen::Vector3d north(0, 1, 0), origin(0.2, 0.1, 0);
  EXPECT_NEAR(image_orientation_deg(nadir_camera_pose(pose), origin, north), 90.0, 1e-9);
  pose.yaw_deg = 45;
  EXPECT_NEAR(image_orientation_deg(nadir_camera_pose(pose), origin, north), 45.0, 1e-9);
  EXPECT_NEAR(orientation_of_bearing_deg(0, 45), 45.0, 1e-12);
  // East-west: parallel to the baseline at yaw 0.
  EXPECT_NEAR(orientation_of_bearing_deg(90, 0), 0.0, 1e-12);
}

TEST(Frames, YawChangeMovesOrientationByMinusYaw) {
  UavPose a, b;
  a.position_m = b.position_m = {0, 0, 2.5};
  a.yaw_deg = 10;
  b.yaw_deg = 55;
  const double dyaw = b.yaw_deg - a.yaw_deg;
  for (double bearing : {0.0, 17.0, 63.0, 90.0, 131.0, 179.0}) {
    const Eigen::Vector3d d = bearing_direction(bearing);
    const double oa = image_orientation_deg(nadir_camera_pose(a), {0, 0, 0}, d);
    const double ob = image_orientation_deg(nadir_camera_pose(b), {0, 0, 0}, d);
    EXPECT_NEAR(wrap_orientation_deg(oa + expected_orientation_change_deg(dyaw)), ob, 1e-9);
    EXPECT_NEAR(bearing_of_orientation_deg(oa, a.yaw_deg), wrap_orientation_deg(bearing), 1e-9);
  }
  EXPECT_NEAR(expected_orientation_change_deg(45), -45, 1e-12);
  EXPECT_NEAR(expected_orientation_change_deg(-45), 45, 1e-12);
}

}  // namespace
}  // namespace nadir::sim
