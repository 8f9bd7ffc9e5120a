// Geometry of a detection's corner polygon.
#include "engine/tracking/tag_detection.h"

#include <cmath>

namespace nadir {

double corner_polygon_area_px(const TagCorners& c) {
  double twice = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const cv::Point2d& a = c[i];
    const cv::Point2d& b = c[(i + 1) % c.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) / 2.0;
}

}  // namespace nadir
