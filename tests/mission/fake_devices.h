// Deterministic fake devices for mission tests: a vehicle that yaws at a
// fixed rate and lowers at a fixed speed, a stereo source that builds
// synthetic clouds in which a cable parallel to the baseline is unseen, and
// a tracker that reports the robot wherever the test puts it.
#pragma once

#include <cmath>
#include <opencv2/core.hpp>
#include <string>

#include "mission/devices.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir::testing {

class FakeVehicle : public VehicleLink {
 public:
  double yaw_rate_deg_s = 20;
  double lower_speed_m_s = 0.5;
  double ground_at_tether_m = 2.0;
  bool yaw_stuck = false;

  VehicleState state() const override { return state_; }
  void command_yaw(double yaw_deg) override { state_.commanded_yaw_deg = yaw_deg; }
  void command_lower(bool lower) override { lowering_ = lower; }
  void command_retract() override { lowering_ = false; }
  // Moves there at once: the tests are about the mission, not flight.
  void command_centering(double north_m, double east_m) override {
    last_centering_north_m = north_m;
    last_centering_east_m = east_m;
    state_.pose.east_m += east_m;
    state_.pose.north_m += north_m;
  }
  void step(double dt_s) override {
    if (!yaw_stuck) {
      double error = std::remainder(state_.commanded_yaw_deg - state_.pose.yaw_deg, 360.0);
      const double step = yaw_rate_deg_s * dt_s;
      state_.pose.yaw_deg += std::abs(error) < step ? error : std::copysign(step, error);
    }
    if (lowering_ && !state_.robot_on_ground) {
      state_.pose.tether_m += lower_speed_m_s * dt_s;
      if (state_.pose.tether_m >= ground_at_tether_m) state_.robot_on_ground = true;
    }
  }
  double last_centering_north_m = 0, last_centering_east_m = 0;

 private:
  VehicleState state_ = [] {
    VehicleState s;
    s.pose.altitude_m = 2.5;
    s.link = {true, 0, 10, 0, 0, 0, 0, true, true, "GUIDED", "fake"};
    return s;
  }();
  bool lowering_ = false;

 public:
  // The link as a test wants it (lost, out of GUIDED, ...).
  void set_link(bool ok, bool guided = true) {
    state_.link_ok = ok;
    state_.link.guided = guided;
  }
};

// One elevated cable of world bearing `cable_bearing_deg`; stereo misses it
// when it lies within 15 deg of the baseline in the image.
class FakeStereoSource : public StereoSource {
 public:
  double cable_bearing_deg = 90;  // east-west: parallel to the baseline at yaw 0
  bool has_cable = true;
  bool fail_next = false;
  int captures = 0;

  Expected<StereoCapture> capture(const VehicleState& v) override {
    if (fail_next) {
      fail_next = false;
      return Error{"stereo camera: no frame within 1000 ms"};
    }
    ++captures;
    SyntheticScene scene;
    scene.width = 320;
    scene.height = 240;
    scene.altitude_m = v.pose.altitude_m;
    scene.ground_height_m = platform(0.35, -0.4, 0.7, 0.4, 0.15);
    if (has_cable) {
      const double orientation = std::fmod(cable_bearing_deg - v.pose.yaw_deg + 90 + 720, 180.0);
      const double from_baseline = std::min(orientation, 180 - orientation);
      scene.cables.push_back({.center_x_m = -0.3,
                              .center_y_m = 0.0,
                              .orientation_deg = orientation,
                              .height_m = 0.8,
                              .invisible = from_baseline < 15});
    }
    StereoCapture c;
    c.cloud = make_synthetic_cloud(scene);
    c.left_bgr = cv::Mat(scene.height, scene.width, CV_8UC3, cv::Scalar(90, 90, 90));
    c.right_bgr = c.left_bgr.clone();
    c.pose = v.pose;
    return c;
  }
};

class FakeTrackSource : public TrackSource {
 public:
  bool detected = true;
  bool lost_camera = false;
  double north_m = 0, east_m = 0, range_m = 2.0;

  Expected<TrackObservation> observe(const VehicleState&) override {
    if (lost_camera) return Error{"/dev/video0: no such device (unplugged?)"};
    TrackObservation o;
    o.detected = detected;
    o.north_m = north_m;
    o.east_m = east_m;
    o.range_m = range_m;
    return o;
  }
};

}  // namespace nadir::testing
