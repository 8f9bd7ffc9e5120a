// OrbitCamera: projection of cloud points after reset, yaw, pan and zoom; angle limits; version.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ui/orbit_camera.h"

namespace nadir::ui {
namespace {

// 1 / tan(25 deg): the projection's focal factor for the 50 deg field of view.
const double kF = 1 / std::tan(25 * std::numbers::pi / 180);

// Looking at (0, 0, 2) from 2 m: the capture camera's own viewpoint.
OrbitCamera camera_at_origin() {
  OrbitCamera cam;
  cam.reset(0, 0, 2, 2);
  return cam;
}

TEST(OrbitCamera, ResetLooksDownTheCaptureAxis) {
  const OrbitCamera cam = camera_at_origin();
  const auto target = cam.project(0, 0, 2, 1.0);
  EXPECT_NEAR(target[0], 0, 1e-6);
  EXPECT_NEAR(target[1], 0, 1e-6);
  EXPECT_GT(target[2], -1);
  EXPECT_LT(target[2], 1);
  // x right stays right, y down (image rows) goes down the screen.
  const auto right = cam.project(1, 0, 2, 1.0);
  EXPECT_NEAR(right[0], kF / 2, 1e-5);  // 1 m at 2 m eye distance
  EXPECT_NEAR(right[1], 0, 1e-6);
  const auto down = cam.project(0, 1, 2, 1.0);
  EXPECT_NEAR(down[0], 0, 1e-6);
  EXPECT_NEAR(down[1], -kF / 2, 1e-5);
  // Twice as wide a view halves the horizontal position.
  EXPECT_NEAR(cam.project(1, 0, 2, 2.0)[0], kF / 4, 1e-5);
  // A point 1 m nearer the camera looks twice as far out.
  EXPECT_NEAR(cam.project(1, 0, 1, 1.0)[0], kF, 1e-5);
  // ... and nearer in depth.
  EXPECT_LT(cam.project(0, 0, 1, 1.0)[2], target[2]);
  EXPECT_EQ(cam.yaw_deg(), 0);
  EXPECT_EQ(cam.pitch_deg(), 0);
  EXPECT_EQ(cam.roll_deg(), 0);
  EXPECT_EQ(cam.distance_m(), 2);
}

TEST(OrbitCamera, YawOrbitsAroundTheTarget) {
  OrbitCamera cam = camera_at_origin();
  cam.rotate(90, 0);
  EXPECT_EQ(cam.yaw_deg(), 90);
  // The target stays in the centre; the point 1 m right of it is now in
  // line with it, the point 1 m nearer the camera moved to the right.
  EXPECT_NEAR(cam.project(0, 0, 2, 1.0)[0], 0, 1e-6);
  EXPECT_NEAR(cam.project(1, 0, 2, 1.0)[0], 0, 1e-5);
  EXPECT_NEAR(cam.project(0, 0, 1, 1.0)[0], kF / 2, 1e-5);
}

TEST(OrbitCamera, RollTurnsTheImage) {
  OrbitCamera cam = camera_at_origin();
  cam.rotate(0, 0, 90);
  const auto p = cam.project(1, 0, 2, 1.0);
  EXPECT_NEAR(std::hypot(p[0], p[1]), kF / 2, 1e-5);  // same distance from the centre
  EXPECT_NEAR(p[0], 0, 1e-5);                         // a quarter turn away
}

TEST(OrbitCamera, AnglesWrapAndPitchIsLimited) {
  OrbitCamera cam = camera_at_origin();
  cam.rotate(350, 0);
  cam.rotate(20, 0);
  EXPECT_NEAR(cam.yaw_deg(), 10, 1e-9);
  cam.rotate(180, 0);
  EXPECT_NEAR(cam.yaw_deg(), -170, 1e-9);
  cam.rotate(0, 100);
  EXPECT_EQ(cam.pitch_deg(), 89);
  cam.rotate(0, -300);
  EXPECT_EQ(cam.pitch_deg(), -89);
  cam.rotate(0, 0, -185);
  EXPECT_NEAR(cam.roll_deg(), 175, 1e-9);
}

TEST(OrbitCamera, PanByHalfAViewHeightMovesTheTargetToTheEdge) {
  OrbitCamera cam = camera_at_origin();
  cam.pan(0.5, 0);
  EXPECT_NEAR(cam.project(0, 0, 2, 1.0)[0], 1.0, 1e-5);
  EXPECT_NEAR(cam.project(0, 0, 2, 1.0)[1], 0.0, 1e-6);
  cam.pan(-0.5, 0.25);
  EXPECT_NEAR(cam.project(0, 0, 2, 1.0)[0], 0.0, 1e-5);
  EXPECT_NEAR(cam.project(0, 0, 2, 1.0)[1], 0.5, 1e-5);
}

TEST(OrbitCamera, ZoomIsLimitedToOnePercentAndHundredTimes) {
  OrbitCamera cam = camera_at_origin();
  cam.zoom(0.5);
  EXPECT_DOUBLE_EQ(cam.distance_m(), 1.0);
  EXPECT_NEAR(cam.project(1, 0, 2, 1.0)[0], kF, 1e-5);  // half the distance: twice the size
  cam.zoom(1e-6);
  EXPECT_DOUBLE_EQ(cam.distance_m(), 0.02);
  cam.zoom(1e9);
  EXPECT_DOUBLE_EQ(cam.distance_m(), 200);
  // The far plane follows the distance: the target stays visible.
  const auto far = cam.project(0, 0, 2, 1.0);
  EXPECT_GT(far[2], -1);
  EXPECT_LT(far[2], 1);
}

TEST(OrbitCamera, ResetUndoesEverything) {
  OrbitCamera cam = camera_at_origin();
  cam.rotate(30, 40, 50);
  cam.pan(0.3, 0.1);
  cam.zoom(3);
  cam.reset(0, 0, 2, 2);
  EXPECT_EQ(cam.yaw_deg(), 0);
  EXPECT_EQ(cam.pitch_deg(), 0);
  EXPECT_EQ(cam.roll_deg(), 0);
  EXPECT_EQ(cam.distance_m(), 2);
  EXPECT_NEAR(cam.project(1, 0, 2, 1.0)[0], kF / 2, 1e-5);
  OrbitCamera tiny;
  tiny.reset(0, 0, 0, 0);
  EXPECT_DOUBLE_EQ(tiny.distance_m(), 1e-3);
}

TEST(OrbitCamera, VersionChangesWithEveryChange) {
  OrbitCamera cam;
  const unsigned v0 = cam.version();
  cam.reset(0, 0, 2, 2);
  EXPECT_EQ(cam.version(), v0 + 1);
  cam.rotate(5, 0);
  EXPECT_EQ(cam.version(), v0 + 2);
  cam.pan(0.1, 0);
  EXPECT_EQ(cam.version(), v0 + 3);
  cam.zoom(0.9);
  EXPECT_EQ(cam.version(), v0 + 4);
  const unsigned before = cam.version();
  (void)cam.project(0, 0, 2, 1.0);
  (void)cam.view_projection(1.0);
  EXPECT_EQ(cam.version(), before);  // reading does not change the view
}

TEST(OrbitCamera, ViewProjectionIsColumnMajorPerspective) {
  const OrbitCamera cam = camera_at_origin();
  const Mat4 m = cam.view_projection(1.0);
  // Perspective: clip w = -z_eye, i.e. the third row of the bottom row block.
  EXPECT_FLOAT_EQ(m[3], 0);
  EXPECT_FLOAT_EQ(m[7], 0);
  EXPECT_FLOAT_EQ(m[11], 1);  // cloud z grows away from the eye: w = z - 2 + 2
  EXPECT_NEAR(m[15], 0, 1e-6);
  EXPECT_NEAR(m[0], kF, 1e-5);
  EXPECT_NEAR(m[5], -kF, 1e-5);  // image rows point down
}

}  // namespace
}  // namespace nadir::ui
