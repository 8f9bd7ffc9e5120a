// One tracker result turned into what the mission records: range and offsets
// (pose method, area method when the corners give no pose), the level
// north/east position from the vehicle's attitude, the centering command,
// and the frame with the tag outlined. Shared by the simulated and the real
// nadir cameras.
#pragma once

#include <opencv2/core/mat.hpp>

#include "engine/camera/camera_intrinsics.h"
#include "engine/tracking/centering.h"
#include "engine/tracking/geo_rectify.h"
#include "engine/tracking/robot_tracker.h"
#include "mission/devices.h"

namespace nadir {

// Compass bearing (degrees, [0, 360)) of the robot's forward axis from the
// tag's corners: the direction from its bottom edge to its top edge in the
// image (image up = the vehicle's nose, right = its right wing), turned by
// the vehicle's yaw. Perspective and tilt are neglected: the camera looks
// straight down at a tag lying nearly flat.
double tag_heading_deg(const TagCorners& corners_px, double vehicle_yaw_deg);

TrackObservation observation_from_track(const TrackResult& result,
                                        const CameraIntrinsics& intrinsics, double tag_size_m,
                                        const VehicleAttitude& attitude,
                                        CenteringController& centering, double time_s,
                                        cv::Mat frame_bgr);

}  // namespace nadir
