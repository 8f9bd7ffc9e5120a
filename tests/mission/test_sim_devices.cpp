// The simulator behind the mission's device interfaces: the vehicle yaws and
// lowers the robot, the stereo source yields a dense cloud, and the tracker
// finds the robot's tag once it is down.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "mission/sim/sim_devices.h"

namespace nadir {
namespace {

std::unique_ptr<SimDevices> make_sim(const std::string& scene = "flat_no_cables") {
  auto sim = SimDevices::create({scene, 3, false});
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error().message);
  return sim.ok() ? std::move(sim).value() : nullptr;
}

TEST(SimDevices, UnknownSceneIsAClearError) {
  auto sim = SimDevices::create({"no_such_scene", 1, false});
  ASSERT_FALSE(sim.ok());
  EXPECT_NE(sim.error().message.find("no_such_scene"), std::string::npos) << sim.error().message;
}

TEST(SimDevices, VehicleYawsToTheCommand) {
  auto sim = make_sim();
  ASSERT_TRUE(sim);
  Vehicle& v = *sim->devices().vehicle;
  v.command_yaw(45);
  for (int i = 0; i < 100; ++i) v.step(0.1);
  EXPECT_NEAR(v.state().pose.yaw_deg, 45, 1.0);
}

TEST(SimDevices, StereoCaptureIsDense) {
  auto sim = make_sim();
  ASSERT_TRUE(sim);
  auto capture = sim->devices().stereo->capture(sim->devices().vehicle->state());
  ASSERT_TRUE(capture.ok()) << capture.error().message;
  EXPECT_GT(capture->cloud.density(), 0.6);
  EXPECT_EQ(capture->left_bgr.cols, capture->cloud.width);
}

TEST(SimDevices, LoweredRobotTouchesDownAndIsTracked) {
  auto sim = make_sim();
  ASSERT_TRUE(sim);
  Vehicle& v = *sim->devices().vehicle;
  v.command_lower(true);
  for (int i = 0; i < 400 && !v.state().robot_on_ground; ++i) v.step(0.1);
  ASSERT_TRUE(v.state().robot_on_ground);
  auto obs = sim->devices().tracker->observe(v.state());
  ASSERT_TRUE(obs.ok()) << obs.error().message;
  cv::imwrite(std::string(NADIR_BIN_DIR) + "/../sim_devices_nadir.png", obs->frame_bgr);
  ASSERT_TRUE(obs->detected);
  const double altitude = v.state().pose.altitude_m;
  EXPECT_NEAR(obs->range_m, altitude - 0.2, 0.15) << "tag on a 0.2 m robot below the UAV";
  EXPECT_LT(std::hypot(obs->north_m, obs->east_m), 0.2) << "touched down right below";
}

}  // namespace
}  // namespace nadir
