// Drawing AprilTags into images (anti-aliased, by supersampling): test
// frames, the detection-threshold experiment, benchmarks and the simulator.
#pragma once

#include <opencv2/core/mat.hpp>
#include <string>

#include "engine/common/expected.h"
#include "engine/tracking/tag_detection.h"

namespace nadir {

// The tag's bitmap, one pixel per cell (CV_8UC1, 0 black / 255 white),
// total_width_cells square.
Expected<cv::Mat> tag_bitmap(const std::string& family, int id);

struct TagRenderStyle {
  double black = 20.0;   // grey level of black cells
  double white = 235.0;  // grey level of white cells
  int supersample = 8;   // sub-pixels per pixel edge (reduced for huge tags)
};

// Draws tag `id` of `family` into the CV_8UC1 image so that its detection
// corners land on corners_px (TagDetection's order and image frame). The rest
// of the bitmap (the outer ring) follows the same homography. Pixels outside
// the tag keep their values; partly covered pixels are blended.
Status draw_tag(cv::Mat& grey, const std::string& family, int id, const TagCorners& corners_px,
                const TagRenderStyle& style = {});

}  // namespace nadir
