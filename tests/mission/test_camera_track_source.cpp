// The nadir camera over a folder of frames (the same path as a V4L2 device):
// the robot's position from real tracking, the centering command, and clear
// errors for a missing device or folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "engine/experiments/synthetic_nadir_view.h"
#include "engine/image/image_io.h"
#include "mission/camera/camera_track_source.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;

TEST(CameraTrackSource, FindsTheRobotInRecordedFramesAndCommandsCentering) {
  const fs::path dir = fs::temp_directory_path() / ("nadir-frames-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  SyntheticNadirScene scene;
  scene.camera = *CameraIntrinsics::from_hfov(640, 480, 60);
  auto view = SyntheticNadirView::create(scene);
  ASSERT_TRUE(view.ok()) << view.error().message;
  // The robot 0.4 m to the camera's right (x) and 0.2 m behind (y) at 2 m.
  for (int i = 0; i < 4; ++i)
    ASSERT_TRUE(write_png((dir / ("frame" + std::to_string(i) + ".png")).string(),
                          view->render({0.4, 0.2, 2.0, 10.0}, {CameraTilt{}}, std::uint32_t(i)))
                    .ok());

  CameraTrackOptions options;
  options.hfov_deg = 60;
  auto source = open_nadir_camera(dir.string(), options);
  ASSERT_TRUE(source.ok()) << source.error().message;
  VehicleState vehicle;  // level, nose north: camera right = east, image down = south
  TrackObservation obs;
  // The folder loops at its nominal 15 frames/s: two seconds of frames, so
  // the centering's filter and rate limit have settled on the offset.
  for (int i = 0; i < 30; ++i) {
    auto o = (*source)->observe(vehicle);
    ASSERT_TRUE(o.ok()) << o.error().message;
    obs = *o;
  }
  fs::remove_all(dir);
  ASSERT_TRUE(obs.detected);
  EXPECT_NEAR(obs.offset_x_m, 0.4, 0.03);
  EXPECT_NEAR(obs.offset_y_m, 0.2, 0.03);
  EXPECT_NEAR(obs.east_m, 0.4, 0.03);
  EXPECT_NEAR(obs.north_m, -0.2, 0.03);
  EXPECT_NEAR(obs.range_m, std::sqrt(4 + 0.16 + 0.04), 0.05);
  EXPECT_GT(obs.command_east_m, 0) << "fly towards the robot";
  EXPECT_LT(obs.command_north_m, 0);
  EXPECT_FALSE(obs.frame_bgr.empty());
}

TEST(CameraTrackSource, AMissingDeviceOrFolderIsAClearError) {
  auto folder = open_nadir_camera("/no/such/folder", {});
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("/no/such/folder"), std::string::npos);
  // A V4L2 device opens lazily (it may be plugged in later): the first
  // observation says what is wrong, and the mission raises "camera lost".
  auto device = open_nadir_camera("/dev/video99", {});
  ASSERT_TRUE(device.ok());
  auto o = (*device)->observe(VehicleState{});
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.error().message.find("/dev/video99"), std::string::npos) << o.error().message;
}

}  // namespace
}  // namespace nadir
