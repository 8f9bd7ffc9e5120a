// The thesis' area method (chapter 4.1, equations 7-14): range and offsets of
// a tag from its pixel area, the image size and the horizontal field of view.
#pragma once

#include <opencv2/core/types.hpp>

#include "engine/common/expected.h"

namespace nadir {

// Assumes a tag parallel to the image plane, square pixels and the optical
// axis through the image centre; no intrinsics needed.
struct AreaRangeEstimate {
  double range_m = 0.0;         // camera to tag centre, eq. (14)
  double center_range_m = 0.0;  // d_C: camera to the tag plane along the axis, eq. (11)
  double offset_x_m = 0.0;      // eq. (12), tag centre right of the image centre
  double offset_y_m = 0.0;      // eq. (13), tag centre below the image centre
  double pixel_size_m = 0.0;    // W_p = H_p: one pixel's extent in the tag plane
  double view_width_m = 0.0;    // H, eq. (7): the width seen in the tag plane
};

// area_px: the tag's pixel area (TagDetection::area_px); center_px in
// TagDetection's frame (image centre = (width/2, height/2)); tag_size_m: the
// edge between the detection corners. Error for non-positive or non-finite
// inputs.
Expected<AreaRangeEstimate> estimate_range_from_area(double area_px, cv::Point2d center_px,
                                                     int width_px, int height_px, double hfov_deg,
                                                     double tag_size_m);

}  // namespace nadir
