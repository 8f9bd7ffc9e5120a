// Area method. With x, y the image size in pixels, F the horizontal field of
// view, A the tag's real area and p_m its pixel area:
//   H = 2 tan(F/2) d_C                 (7)  width seen at the tag's depth
//   T = (y/x) H^2 = A (x y) / p_m      (8), (10)  area seen at that depth
//   d_C = sqrt((x/y) T) / (2 tan(F/2)) (11)
//   W_p = H_p = H / x                  pixel extent in the tag plane
//   X = W_p (pos_x - x/2), Y = H_p (pos_y - y/2)   (12), (13)
//   d_m = sqrt(d_C^2 + X^2 + Y^2)      (14)
#include "engine/tracking/tag_area_range.h"

#include <cmath>

namespace nadir {

Expected<AreaRangeEstimate> estimate_range_from_area(double area_px, cv::Point2d center_px,
                                                     int width_px, int height_px, double hfov_deg,
                                                     double tag_size_m) {
  if (!(area_px > 0.0) || !std::isfinite(area_px))
    return Error{"area method: tag area must be positive, got " + std::to_string(area_px)};
  if (width_px <= 0 || height_px <= 0) return Error{"area method: image size must be positive"};
  if (!(hfov_deg > 0.0 && hfov_deg < 179.0))
    return Error{"area method: horizontal field of view must be in (0, 179) degrees"};
  if (!(tag_size_m > 0.0) || !std::isfinite(tag_size_m))
    return Error{"area method: tag size must be positive"};
  if (!std::isfinite(center_px.x) || !std::isfinite(center_px.y))
    return Error{"area method: tag centre is not finite"};

  const double x = width_px, y = height_px;
  const double two_tan = 2.0 * std::tan(hfov_deg * 3.14159265358979323846 / 360.0);
  const double tag_area_m2 = tag_size_m * tag_size_m;
  const double seen_area_m2 = tag_area_m2 * (x * y) / area_px;  // T, eq. (10)
  AreaRangeEstimate e;
  e.center_range_m = std::sqrt((x / y) * seen_area_m2) / two_tan;  // eq. (11)
  e.view_width_m = two_tan * e.center_range_m;                     // eq. (7)
  e.pixel_size_m = e.view_width_m / x;
  e.offset_x_m = e.pixel_size_m * (center_px.x - x / 2.0);  // eq. (12)
  e.offset_y_m = e.pixel_size_m * (center_px.y - y / 2.0);  // eq. (13)
  e.range_m = std::sqrt(e.center_range_m * e.center_range_m + e.offset_x_m * e.offset_x_m +
                        e.offset_y_m * e.offset_y_m);  // eq. (14)
  return e;
}

}  // namespace nadir
