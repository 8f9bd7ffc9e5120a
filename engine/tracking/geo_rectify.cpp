// Camera -> body -> level rotations of the geo-rectification.
#include "engine/tracking/geo_rectify.h"

#include <cmath>

namespace nadir {

cv::Matx33d level_from_body(const VehicleAttitude& a) {
  const double k = 3.14159265358979323846 / 180.0;
  const double cr = std::cos(a.roll_deg * k), sr = std::sin(a.roll_deg * k);
  const double cp = std::cos(a.pitch_deg * k), sp = std::sin(a.pitch_deg * k);
  const double cy = std::cos(a.yaw_deg * k), sy = std::sin(a.yaw_deg * k);
  const cv::Matx33d rz(cy, -sy, 0, sy, cy, 0, 0, 0, 1);
  const cv::Matx33d ry(cp, 0, sp, 0, 1, 0, -sp, 0, cp);
  const cv::Matx33d rx(1, 0, 0, 0, cr, -sr, 0, sr, cr);
  return rz * ry * rx;
}

LevelOffset rectify_to_level(const cv::Vec3d& c, const VehicleAttitude& attitude) {
  const cv::Vec3d body(-c[1], c[0], c[2]);
  const cv::Vec3d ned = level_from_body(attitude) * body;
  LevelOffset out;
  out.north_m = ned[0];
  out.east_m = ned[1];
  out.down_m = ned[2];
  out.horizontal_m = std::hypot(ned[0], ned[1]);
  return out;
}

}  // namespace nadir
