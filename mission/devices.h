// The hardware a mission drives, as interfaces: the vehicle link (UAV, winch
// and the robot on its tether: vehicle_link.h), the stereo rig and the nadir
// tracking camera.
// The simulator implements them all (mission/sim_devices.h); real devices
// plug into the same interfaces.
#pragma once

#include <limits>
#include <opencv2/core.hpp>

#include "engine/cloud/point_cloud.h"
#include "engine/common/expected.h"
#include "mission/mission_records.h"
#include "mission/vehicle_link.h"

namespace nadir {

struct StereoCapture {
  cv::Mat left_bgr, right_bgr;
  PointCloud cloud;
  VehiclePoseRecord pose;  // where the vehicle was when the pair was taken
  // Where the reference (left) camera sits along the vehicle's right axis,
  // from the vehicle's position: -baseline/2 for a rig centred on it.
  double reference_camera_right_m = 0;
  double stereo_ms = 0;
};

class StereoSource {
 public:
  virtual ~StereoSource() = default;
  // Blocking (the mission calls it from a worker): take a pair and match it.
  virtual Expected<StereoCapture> capture(const VehicleState& vehicle) = 0;
};

// What the nadir camera's tracker saw of the robot in one frame.
struct TrackObservation {
  bool detected = false;
  double range_m = 0;                     // camera to tag
  double offset_x_m = 0, offset_y_m = 0;  // camera frame (x right, y down)
  double north_m = 0, east_m = 0;         // level, north-aligned, from the UAV
  // Compass bearing of the robot's forward axis (the tag's top edge faces
  // it); NaN when the tag was not seen.
  double heading_deg = std::numeric_limits<double>::quiet_NaN();
  double latency_ms = 0;
  // The centering correction for the UAV (deadband, low-pass, rate limit).
  double command_north_m = 0, command_east_m = 0;
  cv::Mat frame_bgr;  // the frame, for the console (may be empty)
};

class TrackSource {
 public:
  virtual ~TrackSource() = default;
  // An Error means the camera is lost (the mission raises an alarm and goes on).
  virtual Expected<TrackObservation> observe(const VehicleState& vehicle) = 0;
};

}  // namespace nadir
