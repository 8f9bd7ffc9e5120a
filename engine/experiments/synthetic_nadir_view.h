// A minimal nadir-camera renderer for the tracking experiments: a textured
// ground, the robot's light top and its tag, projected through a pinhole that
// may tilt during the exposure (sway, vibration blur); fast at any resolution.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "engine/camera/camera_intrinsics.h"
#include "engine/common/expected.h"
#include "engine/tracking/tag_detection.h"

namespace nadir {

struct SyntheticNadirScene {
  CameraIntrinsics camera;
  std::string family = "tag36h11";
  int tag_id = 0;
  double tag_size_m = 0.305;  // detection edge
  double robot_top_m = 0.40;  // light square around the tag (the robot's top); 0 = none
  double robot_top_grey = 190.0;
  double optics_blur_sigma_px = 0.6;
  double noise_sigma = 2.0;  // grey levels
  std::uint64_t seed = 1;
};

// The tag centre in the level camera frame (x right, y down, z = depth,
// metres), its rotation about the optical axis, and the camera's tilt.
struct TagPlacement {
  double x_m = 0.0, y_m = 0.0, depth_m = 2.0;
  double rotation_deg = 0.0;
};
struct CameraTilt {
  double about_x_deg = 0.0, about_y_deg = 0.0;  // small rotations of the camera
};

class SyntheticNadirView {
 public:
  static Expected<SyntheticNadirView> create(const SyntheticNadirScene& scene);

  // Corners of the tag (library order, TagDetection's frame) for a tilt.
  TagCorners project_tag(const TagPlacement& tag, const CameraTilt& tilt) const;

  // A CV_8UC1 frame, or only `region` of it (empty = whole frame): the robot
  // drawn at the middle sub-frame tilt and smeared along the path its centre
  // takes over all of them (one tilt = no motion blur; tilts of a fraction
  // of a degree move its image as a whole, so any number of sub-frames
  // costs the same), optics blur and fresh noise seeded by frame_index. The
  // ground does not move.
  cv::Mat render(const TagPlacement& tag, const std::vector<CameraTilt>& subframes,
                 std::uint32_t frame_index, cv::Rect region = {}) const;

  const SyntheticNadirScene& scene() const { return scene_; }

 private:
  SyntheticNadirView(SyntheticNadirScene scene, cv::Mat ground, double outer_ratio);
  std::vector<cv::Point2d> project_square(const TagPlacement& tag, const CameraTilt& tilt,
                                          double edge_m) const;
  SyntheticNadirScene scene_;
  cv::Mat ground_;      // CV_8UC1, the whole frame
  double outer_ratio_;  // printed tag edge / detection edge
};

}  // namespace nadir
