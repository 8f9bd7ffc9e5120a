// The capture steps with a real stereo rig, fed here from folders of frames:
// calibration file, pairing and the stereo pipeline give the cloud the
// mission analyses; bad calibration or cameras are clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/image/image_io.h"
#include "mission/camera/camera_stereo_source.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;

TEST(CameraStereoSource, AFlatTexturedGroundComesOutAtItsDepth) {
  const std::string calib_path =
      std::string(NADIR_SOURCE_DIR) + "/assets/calibration/sim_stereo_640x480.yaml";
  auto calib = load_stereo_calibration(calib_path);
  ASSERT_TRUE(calib.ok()) << calib.error().message;
  const double f_px = calib->K1.at<double>(0, 0), depth_m = 2.5;
  const int d = int(std::lround(f_px * calib->baseline_m() / depth_m));

  // A textured plane parallel to the rig: the right view is the left one
  // shifted by the disparity of its depth.
  cv::Mat noise(480, 640 + d, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.2);
  cv::Mat left_grey = noise(cv::Rect(0, 0, 640, 480)), right_grey = noise(cv::Rect(d, 0, 640, 480));
  cv::Mat left, right;
  cv::cvtColor(left_grey, left, cv::COLOR_GRAY2BGR);
  cv::cvtColor(right_grey, right, cv::COLOR_GRAY2BGR);
  const fs::path dir = fs::temp_directory_path() / ("nadir-stereo-" + std::to_string(::getpid()));
  fs::create_directories(dir / "left");
  fs::create_directories(dir / "right");
  ASSERT_TRUE(write_png((dir / "left" / "0.png").string(), left).ok());
  ASSERT_TRUE(write_png((dir / "right" / "0.png").string(), right).ok());

  auto source = open_stereo_cameras(calib_path, (dir / "left").string(), (dir / "right").string(),
                                    CameraStereoOptions{});
  ASSERT_TRUE(source.ok()) << source.error().message;
  VehicleState vehicle;
  vehicle.pose.yaw_deg = 30;
  auto capture = (*source)->capture(vehicle);
  fs::remove_all(dir);
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  EXPECT_DOUBLE_EQ(capture->pose.yaw_deg, 30) << "the vehicle's pose when the pair came";
  EXPECT_NEAR(capture->reference_camera_right_m, -0.12, 1e-9);
  ASSERT_GT(capture->cloud.density(), 0.4);
  std::vector<float> z;
  for (const CloudPoint& p : capture->cloud.points) z.push_back(p.z_m);
  std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
  EXPECT_NEAR(z[z.size() / 2], f_px * calib->baseline_m() / d, 0.02);
}

TEST(CameraStereoSource, BadCalibrationOrCamerasAreClearErrors) {
  auto missing = open_stereo_cameras("/no/calib.yaml", "/tmp", "/tmp", {});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/no/calib.yaml"), std::string::npos);
  const std::string calib_path =
      std::string(NADIR_SOURCE_DIR) + "/assets/calibration/sim_stereo_640x480.yaml";
  auto no_camera = open_stereo_cameras(calib_path, "/dev/video98", "/dev/video99", {});
  ASSERT_FALSE(no_camera.ok());
  EXPECT_NE(no_camera.error().message.find("/dev/video98"), std::string::npos)
      << no_camera.error().message;
}

}  // namespace
}  // namespace nadir
