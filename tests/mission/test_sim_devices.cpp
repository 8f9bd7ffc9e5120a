// The simulator behind the mission's device interfaces: the vehicle yaws and
// lowers the robot, the stereo source yields a dense cloud, and the tracker
// finds the robot's tag once it is down, off the vertical by the swing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/image/image_io.h"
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
  VehicleLink& v = *sim->devices().vehicle;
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
  VehicleLink& v = *sim->devices().vehicle;
  v.command_lower(true);
  for (int i = 0; i < 400 && !v.state().robot_on_ground; ++i) v.step(0.1);
  ASSERT_TRUE(v.state().robot_on_ground);
  auto obs = sim->devices().tracker->observe(v.state());
  ASSERT_TRUE(obs.ok()) << obs.error().message;
  (void)write_png(std::string(NADIR_BIN_DIR) + "/../sim_devices_nadir.png", obs->frame_bgr);
  ASSERT_TRUE(obs->detected);
  const double altitude = v.state().pose.altitude_m;
  EXPECT_NEAR(obs->range_m, altitude - 0.2, 0.15) << "tag on a 0.2 m robot below the UAV";
  EXPECT_LT(std::hypot(obs->north_m, obs->east_m), 0.2) << "touched down right below";
  // ... off the vertical by the tether's swing: within 1 deg of line and robot
  // (at most the altitude), and never plumb (engine/sim/swing.h).
  const std::optional<sim::RobotPose> touchdown = sim->touchdown_truth();
  ASSERT_TRUE(touchdown);
  const double offset_m = std::hypot(touchdown->base_center_m.x() - v.state().pose.east_m,
                                     touchdown->base_center_m.y() - v.state().pose.north_m);
  EXPECT_GT(offset_m, 0.001);
  EXPECT_LE(offset_m, altitude * std::sin(M_PI / 180));
}

// The default mission scene: the site lies under a suspended cable, which
// crosses the tag in the nadir view. The robot drives off (0.9 m, more than
// the view's half height); the tracker must keep it, decoding through the
// cable, and its centering command -- flown by the vehicle, as the mission
// does -- must keep the robot in view, calmly.
TEST(SimDevices, RobotUnderACableIsTrackedWhileItDrives) {
  auto sim = make_sim("mission_default");
  ASSERT_TRUE(sim);
  VehicleLink& v = *sim->devices().vehicle;
  TrackSource& tracker = *sim->devices().tracker;
  v.command_yaw(45);
  for (int i = 0; i < 60; ++i) v.step(0.1);
  v.command_lower(true);
  for (int i = 0; i < 400 && !v.state().robot_on_ground; ++i) v.step(0.1);
  ASSERT_TRUE(v.state().robot_on_ground);
  sim->drive_robot(0.15, 0);
  int detected = 0, samples = 0;
  double max_command = 0, slowest_ms = 0, total_ms = 0, last_command_step = 0;
  double prev_n = 0, prev_e = 0;
  for (int k = 0; k < 12; ++k) {
    for (int i = 0; i < 5; ++i) v.step(0.1);  // the auto mission's 0.5 s period
    auto obs = tracker.observe(v.state());
    ASSERT_TRUE(obs.ok()) << obs.error().message;
    ++samples;
    detected += obs->detected;
    if (k == 0)
      (void)write_png(std::string(NADIR_BIN_DIR) + "/../sim_devices_cable.png", obs->frame_bgr);
    EXPECT_EQ(obs->frame_bgr.size(), cv::Size(1280, 720)) << "the console gets whole frames";
    if (obs->detected) {
      EXPECT_NEAR(obs->range_m, v.state().pose.altitude_m - 0.2, 0.15);
    }
    max_command = std::max(max_command, std::hypot(obs->command_north_m, obs->command_east_m));
    last_command_step = std::hypot(obs->command_north_m - prev_n, obs->command_east_m - prev_e);
    EXPECT_LE(last_command_step, 0.3 * 0.5 + 1e-9) << "rate limit 0.3 m/s";
    prev_n = obs->command_north_m, prev_e = obs->command_east_m;
    v.command_centering(obs->command_north_m, obs->command_east_m);
    if (k > 0) {  // the first frame is a full-frame search
      slowest_ms = std::max(slowest_ms, obs->latency_ms);
      total_ms += obs->latency_ms;
    }
  }
  std::printf("detected %d of %d, mean latency %.0f ms after acquisition (max %.0f ms)\n", detected,
              samples, total_ms / (samples - 1), slowest_ms);
  EXPECT_GE(detected, samples * 9 / 10);
  EXPECT_GT(max_command, 0.15) << "the robot drove ~0.8 m off: the UAV is asked to follow";
}

}  // namespace
}  // namespace nadir
