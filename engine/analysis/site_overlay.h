// The picture the thesis' viewer showed, as an image: the reference image
// with acceptable cells green, others red, the largest region teal, drop-offs
// inside it as red borders, cables red (primary) and purple (secondary), and
// the recommended site. A map without cables of its own (two views fused)
// shows the ground under the cables it keeps clear of as red dots.
#pragma once

#include <opencv2/core.hpp>

#include "engine/analysis/site_analysis.h"

namespace nadir {

// Colours of the overlay (BGR), shared with the console's views.
namespace overlay_colors {
inline const cv::Scalar kAcceptable{60, 200, 60};
inline const cv::Scalar kUnacceptable{50, 50, 220};
inline const cv::Scalar kLargestRegion{200, 200, 0};  // teal
inline const cv::Scalar kDropOff{0, 0, 255};
inline const cv::Scalar kPrimaryCable{0, 0, 255};
inline const cv::Scalar kSecondaryCable{200, 40, 160};  // purple
inline const cv::Scalar kSite{255, 255, 255};
}  // namespace overlay_colors

// BGR image of the cloud's size; a cloud without an image gets a grey
// rendering of its depth as the background.
cv::Mat draw_site_overlay(const PointCloud& cloud, const SiteAnalysis& analysis);

// The reference image (or depth rendering) alone, BGR.
cv::Mat cloud_background(const PointCloud& cloud);

}  // namespace nadir
