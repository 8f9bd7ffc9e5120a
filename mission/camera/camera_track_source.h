// CameraTrackSource: the mission's nadir camera over any FrameSource (a V4L2
// device, reconnecting with backoff, or a folder of frames): each observation
// takes the next frame, tracks the robot's tag and reports where it is.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "engine/camera/camera_intrinsics.h"
#include "engine/camera/frame_source.h"
#include "engine/tracking/centering.h"
#include "engine/tracking/robot_tracker.h"
#include "mission/devices.h"

namespace nadir {

struct CameraTrackOptions {
  double hfov_deg = 60;          // used when no intrinsics file is given
  double tag_size_m = 0.305;     // the robot's tag, edge between the detection corners
  double frame_timeout_s = 0.5;  // a frame must come within this (else "camera lost")
};

class CameraTrackSource : public TrackSource {
 public:
  CameraTrackSource(std::unique_ptr<FrameSource> frames, RobotTracker tracker,
                    CameraTrackOptions options);
  Expected<TrackObservation> observe(const VehicleState& vehicle) override;

 private:
  std::unique_ptr<FrameSource> frames_;
  RobotTracker tracker_;
  CameraTrackOptions options_;
  CenteringController centering_;
  std::optional<CameraIntrinsics> intrinsics_;  // from the first frame's size
};

// The nadir camera named on the command line: "/dev/videoN" opens V4L2 with
// reconnection (unplugging it mid-mission is "camera lost", then it comes
// back), anything else a folder or file of frames (looping).
Expected<std::unique_ptr<TrackSource>> open_nadir_camera(const std::string& device_or_path,
                                                         const CameraTrackOptions& options);

}  // namespace nadir
