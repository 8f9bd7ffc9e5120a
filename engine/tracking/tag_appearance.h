// A decoded tag's appearance (its dark square and white ring, as last seen)
// and the search for it in a window: how a tag too small to decode is kept.
#pragma once

#include <opencv2/core/mat.hpp>

#include "engine/common/expected.h"
#include "engine/tracking/tag_detection.h"

namespace nadir {

// The grey patch around a decoded tag, in TagDetection's image frame.
struct TagAppearance {
  cv::Mat patch;                // CV_8UC1: the tag, its ring and a sliver of the robot's top
  cv::Point2d center_in_patch;  // the tag centre, patch pixels (corner-origin frame)
  double edge_px = 0.0;         // sqrt(area) of the detection square when captured
  TagCorners corners_from_center_px{};  // corners minus the centre, when captured
};

// context_ratio: patch edge / detection edge; the family's outer/detection
// ratio (1.25 for tag36h11) plus a little, so the white ring is included.
// Error when the tag is not inside the image.
Expected<TagAppearance> capture_appearance(const cv::Mat& image, const TagDetection& tag,
                                           double context_ratio);

struct AppearanceSearch {
  cv::Point2d predicted_center_px;
  double predicted_edge_px = 0.0;
  cv::Rect window_px;  // where to look (clipped to the image)
  // How far from predicted_center_px the tag may plausibly be (px, one
  // sigma): matches farther out must correlate better to win (0.02 of
  // correlation per sigma squared). 0: every position in the window counts
  // the same.
  double prior_sigma_px = 0.0;
  // The dark-square quad fit (Otsu threshold, outer contour, 4-vertex
  // polygon) refines centre, corners and size when the tag spans at least this.
  double min_quad_edge_px = 8.0;
};

struct AppearanceMatch {
  bool found = false;
  double correlation = 0.0;  // normalised cross-correlation with the appearance, [-1, 1]
  cv::Point2d center_px;
  double edge_px = 0.0;  // sqrt of the corner polygon's area
  TagCorners corners_px{};
  bool quad_fitted = false;  // corners from the dark square (else: the scaled appearance)
  int pyramid_level = 0;     // matched at 1 / 2^level of the image resolution
};

// Normalised correlation (cv::matchTemplate, TM_CCOEFF_NORMED) of the
// appearance scaled to 0.92, 1 and 1.08 of the predicted edge, on the
// pyramid level where the tag spans <= 24 px, the best position weighed by
// the prior; sub-pixel peak and scale by parabola fits. `correlation` is the
// raw one at the chosen position. found = false when the window cannot hold the template.
// Rotation is not searched: the appearance keeps its decoded orientation.
AppearanceMatch find_appearance(const cv::Mat& image, const TagAppearance& appearance,
                                const AppearanceSearch& search);

}  // namespace nadir
