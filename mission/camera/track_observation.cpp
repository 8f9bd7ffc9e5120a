// Pose first (it holds for a tilted or off-centre tag), the thesis' area
// method as the fallback.
#include "mission/camera/track_observation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/tracking/tag_area_range.h"
#include "engine/tracking/tag_pose.h"

namespace nadir {
namespace {

void outline_tag(cv::Mat& frame, const TrackResult& r) {
  if (frame.empty() || !r.seen()) return;
  std::vector<cv::Point> outline;
  for (const cv::Point2d& p : r.corners_px)
    outline.emplace_back(int(std::lround(p.x - 0.5)), int(std::lround(p.y - 0.5)));
  const cv::Scalar colour =
      r.state == TrackState::kDecoded ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 255, 255);
  cv::polylines(frame, outline, true, colour, 2, cv::LINE_AA);
}

// The heading as an arrow from the tag's centre beyond its top edge.
void draw_heading(cv::Mat& frame, const TrackResult& r) {
  if (frame.empty() || !r.seen()) return;
  const cv::Point2d top = 0.5 * (r.corners_px[2] + r.corners_px[3]);
  const cv::Point2d tip = r.center_px + 1.6 * (top - r.center_px);
  const auto px = [](cv::Point2d p) {
    return cv::Point(int(std::lround(p.x - 0.5)), int(std::lround(p.y - 0.5)));
  };
  // Outlined, so it reads on the tag's white as on the ground, and as thick
  // as the frame is wide: the console shows it scaled down to a third.
  const int width = std::max(3, frame.cols / 160);
  cv::arrowedLine(frame, px(r.center_px), px(tip), cv::Scalar(0, 0, 0), width + 4, cv::LINE_AA, 0,
                  0.3);
  cv::arrowedLine(frame, px(r.center_px), px(tip), cv::Scalar(0, 210, 255), width, cv::LINE_AA, 0,
                  0.3);
}

}  // namespace

double tag_heading_deg(const TagCorners& c, double vehicle_yaw_deg) {
  const cv::Point2d up = 0.5 * (c[2] + c[3]) - 0.5 * (c[0] + c[1]);
  // Image x = right wing, image -y = nose.
  const double relative_deg = std::atan2(up.x, -up.y) * 180 / M_PI;
  const double h = std::fmod(vehicle_yaw_deg + relative_deg, 360.0);
  return h < 0 ? h + 360 : h;
}

TrackObservation observation_from_track(const TrackResult& result,
                                        const CameraIntrinsics& intrinsics, double tag_size_m,
                                        const VehicleAttitude& attitude,
                                        CenteringController& centering, double time_s,
                                        cv::Mat frame_bgr) {
  TrackObservation obs;
  if (result.seen()) {
    bool ranged = false;
    cv::Vec3d position;
    if (auto pose = estimate_tag_pose(result.corners_px, intrinsics, tag_size_m)) {
      position = pose->position_m;
      obs.range_m = pose->range_m;
      ranged = true;
    } else if (auto area =
                   estimate_range_from_area(result.area_px, result.center_px, intrinsics.width,
                                            intrinsics.height, intrinsics.hfov_deg(), tag_size_m)) {
      position = cv::Vec3d(area->offset_x_m, area->offset_y_m, area->center_range_m);
      obs.range_m = area->range_m;
      ranged = true;
    }
    if (ranged) {
      const LevelOffset level = rectify_to_level(position, attitude);
      obs.detected = true;
      obs.offset_x_m = position[0];
      obs.offset_y_m = position[1];
      obs.north_m = level.north_m;
      obs.east_m = level.east_m;
      obs.heading_deg = tag_heading_deg(result.corners_px, attitude.yaw_deg);
    }
  }
  const CenteringCommand cmd = obs.detected ? centering.update(obs.north_m, obs.east_m, time_s)
                                            : centering.update_lost(time_s);
  obs.command_north_m = cmd.north_m;
  obs.command_east_m = cmd.east_m;
  outline_tag(frame_bgr, result);
  draw_heading(frame_bgr, result);
  obs.frame_bgr = std::move(frame_bgr);
  return obs;
}

}  // namespace nadir
