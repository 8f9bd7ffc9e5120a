// One decoded AprilTag in an image: what the detector reports, in one corner
// order and one image frame used by every tracking module.
#pragma once

#include <array>
#include <opencv2/core/types.hpp>

namespace nadir {

// Image frame: pixels, x to the right, y down, origin at the top-left corner
// of the top-left pixel (so the centre of pixel (i, j) is at (j + 0.5, i + 0.5)
// and a w x h image spans [0, w] x [0, h]). This is the AprilTag library's own
// convention; OpenCV's (pixel centres at integers) differs by 0.5 px.
//
// Corner order: the AprilTag library's. In the tag's own frame (the tag as
// printed, x right, y down) the corners are bottom-left, bottom-right,
// top-right, top-left, i.e. they wrap counter-clockwise as seen on screen
// (negative shoelace sum in the y-down image frame) whatever the tag's
// rotation in the image. corners[0] is the tag's bottom-left, whichever image
// position it has. The corners are those of the detection square: the outer
// edge of the black border for tag36h11/tag25h9/tag16h5, the inner square
// (5 of 9 cells) for tagStandard41h12 -- the edge "tag_size_m" refers to.
using TagCorners = std::array<cv::Point2d, 4>;

struct TagDetection {
  int id = -1;
  int hamming = 0;               // bits corrected while decoding (0 is best)
  double decision_margin = 0.0;  // mean distance of the bits to the threshold, grey levels
  cv::Point2d center_px;         // the homography's image of the tag centre
  TagCorners corners_px{};       // see the corner order above
  double area_px = 0.0;          // area of the corner polygon, square pixels
};

// Area of the polygon through the four corners (square pixels, >= 0).
double corner_polygon_area_px(const TagCorners& corners_px);

}  // namespace nadir
