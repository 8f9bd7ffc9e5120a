// Geo-rectification: the tag's camera-frame position turned into north/east/
// down offsets in a level, north-aligned frame below the UAV, from its attitude.
#pragma once

#include <opencv2/core/matx.hpp>

namespace nadir {

// Aerospace convention: body frame x forward (nose), y right, z down; the
// attitude is body-to-level as R = Rz(yaw) * Ry(pitch) * Rx(roll) (ZYX,
// intrinsic yaw, then pitch, then roll). Positive roll = right wing down,
// positive pitch = nose up, yaw = heading clockwise from north. Degrees.
struct VehicleAttitude {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  double yaw_deg = 0.0;
};

// The nadir camera is mounted looking straight down with image up = nose and
// image right = right wing: camera x = body y, camera y = -body x, camera z =
// body z.
struct LevelOffset {
  double north_m = 0.0;
  double east_m = 0.0;
  double down_m = 0.0;        // height of the UAV above the tag
  double horizontal_m = 0.0;  // sqrt(north^2 + east^2): how far off centre
};

cv::Matx33d level_from_body(const VehicleAttitude& attitude);
LevelOffset rectify_to_level(const cv::Vec3d& tag_in_camera_m, const VehicleAttitude& attitude);

}  // namespace nadir
