// The pose method: the tag's full pose from its corners and the camera
// intrinsics, robust to the fronto-parallel pose flip.
#pragma once

#include <opencv2/core/matx.hpp>

#include "engine/camera/camera_intrinsics.h"
#include "engine/common/expected.h"
#include "engine/tracking/tag_detection.h"

namespace nadir {

// Camera frame: x right, y down, z along the optical axis. Tag frame: origin
// at the tag centre, x right and y down as printed, z into the tag.
struct TagPoseEstimate {
  cv::Vec3d position_m;     // tag centre in the camera frame
  double range_m = 0.0;     // |position_m|
  double offset_x_m = 0.0;  // position_m[0]
  double offset_y_m = 0.0;  // position_m[1]
  double depth_m = 0.0;     // position_m[2]
  cv::Matx33d rotation;     // camera_from_tag, of the best solution
  double tilt_deg = 0.0;    // angle between the tag normal and the optical axis
  // Seen nearly face-on, two tilts explain the corners almost equally well
  // (the pose flip). Position, range and offset barely differ between them;
  // the tilt does, so it is flagged with the other solution's tilt.
  // Position, range and offset come from the translation, which both
  // solutions share to well under 0.1% (tested).
  bool tilt_ambiguous = false;
  double alternative_tilt_deg = 0.0;
  cv::Vec3d alternative_position_m;  // the other solution's (= position_m if none)
  double reprojection_rms_px = 0.0;  // of the best solution
};

// Planar square pose (OpenCV's IPPE for squares; the exported AprilTag pose
// function needs library internals Debian does not export). tag_size_m: the
// edge between the detection corners. Error for degenerate corners, bad
// intrinsics or a non-positive size.
Expected<TagPoseEstimate> estimate_tag_pose(const TagCorners& corners_px,
                                            const CameraIntrinsics& intrinsics, double tag_size_m);

}  // namespace nadir
