// Pose method over cv::solvePnPGeneric(SOLVEPNP_IPPE_SQUARE), which returns
// both planar solutions with their reprojection errors.
#include "engine/tracking/tag_pose.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <vector>

namespace nadir {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// A second solution within this factor of the best reprojection error (or a
// quarter pixel) is indistinguishable from it at the detector's accuracy.
constexpr double kAmbiguityRatio = 2.0;
constexpr double kAmbiguityFloorPx = 0.25;

double tilt_of(const cv::Matx33d& r) {
  return std::acos(std::min(1.0, std::abs(r(2, 2)))) * kRadToDeg;
}

}  // namespace

Expected<TagPoseEstimate> estimate_tag_pose(const TagCorners& corners_px,
                                            const CameraIntrinsics& intrinsics, double tag_size_m) {
  Status valid = validate(intrinsics);
  if (!valid) return Error{"pose method: " + valid.error().message};
  if (!(tag_size_m > 0.0) || !std::isfinite(tag_size_m))
    return Error{"pose method: tag size must be positive"};
  for (const cv::Point2d& p : corners_px)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return Error{"pose method: non-finite corner"};
  if (corner_polygon_area_px(corners_px) < 1.0)
    return Error{"pose method: degenerate corners (area under 1 px)"};

  // The library's corner order is IPPE_SQUARE's object point order.
  const double h = tag_size_m / 2.0;
  const std::vector<cv::Point3d> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  const std::vector<cv::Point2d> image(corners_px.begin(), corners_px.end());
  // Both frames share the pixel convention, so cx, cy need no shift here.
  const cv::Matx33d k(intrinsics.fx, 0, intrinsics.cx, 0, intrinsics.fy, intrinsics.cy, 0, 0, 1);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat errors;
  try {
    cv::solvePnPGeneric(object, image, k, cv::noArray(), rvecs, tvecs, false,
                        cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(), cv::noArray(), errors);
  } catch (const cv::Exception& e) {
    return Error{"pose method: no pose for these corners (" + e.err + ")"};
  }
  if (rvecs.empty()) return Error{"pose method: no pose for these corners"};

  std::vector<double> err(rvecs.size(), 0.0);
  for (std::size_t i = 0; i < rvecs.size() && i < errors.total(); ++i)
    err[i] = errors.depth() == CV_32F ? errors.at<float>(int(i)) : errors.at<double>(int(i));
  std::size_t best = 0;
  for (std::size_t i = 1; i < rvecs.size(); ++i)
    if (err[i] < err[best]) best = i;

  TagPoseEstimate e;
  cv::Matx33d r;
  cv::Rodrigues(rvecs[best], r);
  const cv::Mat& t = tvecs[best];
  e.position_m = cv::Vec3d(t.at<double>(0), t.at<double>(1), t.at<double>(2));
  if (!(e.position_m[2] > 0.0)) return Error{"pose method: the tag would lie behind the camera"};
  e.rotation = r;
  e.range_m = cv::norm(e.position_m);
  e.offset_x_m = e.position_m[0];
  e.offset_y_m = e.position_m[1];
  e.depth_m = e.position_m[2];
  e.tilt_deg = tilt_of(r);
  e.reprojection_rms_px = err[best];
  e.alternative_tilt_deg = e.tilt_deg;
  e.alternative_position_m = e.position_m;
  for (std::size_t i = 0; i < rvecs.size(); ++i) {
    if (i == best) continue;
    cv::Matx33d r_alt;
    cv::Rodrigues(rvecs[i], r_alt);
    e.alternative_tilt_deg = tilt_of(r_alt);
    e.tilt_ambiguous = err[i] <= std::max(kAmbiguityRatio * err[best], kAmbiguityFloorPx);
    const cv::Mat& t2 = tvecs[i];
    e.alternative_position_m = cv::Vec3d(t2.at<double>(0), t2.at<double>(1), t2.at<double>(2));
  }
  return e;
}

}  // namespace nadir
