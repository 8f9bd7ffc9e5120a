// Fusing the two captures: poses to a level transform, cable points out,
// both views' cables in, the fused cloud analysed.
#include "mission/fused_capture.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "engine/analysis/cable_points.h"
#include "mission/robot_cell.h"

namespace nadir {

LevelTransform capture_to_capture(const CaptureOutcome& from, const CaptureOutcome& to) {
  const CaptureGroundFrame a = capture_ground_frame(from), b = capture_ground_frame(to);
  // World east/north of a point (x, y) in `from`: cam + x right - y fwd.
  LevelTransform t;
  t.r00 = a.right_e * b.right_e + a.right_n * b.right_n;
  t.r01 = -(a.fwd_e * b.right_e + a.fwd_n * b.right_n);
  t.r10 = -(a.right_e * b.fwd_e + a.right_n * b.fwd_n);
  t.r11 = a.fwd_e * b.fwd_e + a.fwd_n * b.fwd_n;
  const double de = a.cam_e - b.cam_e, dn = a.cam_n - b.cam_n;
  t.tx_m = de * b.right_e + dn * b.right_n;
  t.ty_m = -(de * b.fwd_e + dn * b.fwd_n);
  // Depth grows with the camera's altitude above the same ground.
  t.tz_m = to.capture.pose.altitude_m - from.capture.pose.altitude_m;
  return t;
}

namespace {

std::vector<std::uint8_t> ground_only(const CaptureOutcome& c, const AnalysisParams& params) {
  return cable_point_flags(c.capture.cloud, c.analysis.grid, c.analysis.cables.cables,
                           params.cables.max_cable_width_m);
}

// `from`'s cables moved into `to`'s frame and added to `cables`: a cable
// one of `cables` already fitted is one cable, its model the
// better-supported fit's, its ground both views' (each carried across its
// own view).
void append_moved_cables(const CaptureOutcome& from, const CaptureOutcome& to,
                         std::vector<CableGround>& cables) {
  const std::size_t own = cables.size();
  const LevelTransform t = capture_to_capture(from, to);
  const GroundBox reach = cable_line_reach(to.analysis.grid);
  for (CableGround g : from.analysis.cable_grounds) {
    for (GroundPoint& p : g.below_m) {
      const std::array<double, 3> q = t.apply(p.x_m, p.y_m, 0);
      p.x_m = q[0], p.y_m = q[1];
    }
    g.line = transformed(g.line, t);
    // Sampled once across both grounds: `from`'s stretch and `to`'s, which
    // may reach beyond it.
    if (g.line.fitted) {
      GroundBox both = reach;
      for (const GroundPoint& p : g.below_m) {
        both.x_min_m = std::min(both.x_min_m, p.x_m), both.x_max_m = std::max(both.x_max_m, p.x_m);
        both.y_min_m = std::min(both.y_min_m, p.y_m), both.y_max_m = std::max(both.y_max_m, p.y_m);
      }
      g.below_m = sample_cable_line(g.line, both, kCableLineSpacingM);
    }
    const auto same =
        std::find_if(cables.begin(), cables.begin() + std::ptrdiff_t(own),
                     [&](const CableGround& c) { return same_cable(c.line, g.line); });
    if (same == cables.begin() + std::ptrdiff_t(own)) {
      cables.push_back(std::move(g));
      continue;
    }
    if (g.line.points > same->line.points) {
      same->line = g.line;
      same->height_m = g.height_m;
    }
    same->below_m.insert(same->below_m.end(), g.below_m.begin(), g.below_m.end());
    same->elevated_points += g.elevated_points;
  }
}

// Both views' cables in `second`'s frame: its own, then the first's moved.
std::vector<CableGround> both_views_cables(const CaptureOutcome& first,
                                           const CaptureOutcome& second) {
  std::vector<CableGround> cables = second.analysis.cable_grounds;
  append_moved_cables(first, second, cables);
  return cables;
}

cv::Mat bgr_of(const RgbImage& img) {
  if (img.empty()) return {};
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

std::shared_ptr<const CaptureOutcome> fuse_captures(const CaptureOutcome& first,
                                                    const CaptureOutcome& second,
                                                    const AnalysisParams& params) {
  if (first.capture.cloud.points.empty() || second.capture.cloud.points.empty()) return nullptr;
  FusedCloud fused = fuse_clouds(
      second.capture.cloud, ground_only(second, params), second.analysis.grid, first.capture.cloud,
      ground_only(first, params), capture_to_capture(first, second), params.terrain);
  auto out = std::make_shared<CaptureOutcome>();
  out->capture_index = kFusedCaptureIndex;
  out->t_s = second.t_s;
  out->capture.pose = second.capture.pose;
  out->capture.reference_camera_right_m = second.capture.reference_camera_right_m;
  out->analysis = analyze_fused_cloud(fused, params, both_views_cables(first, second));
  out->capture.left_bgr = bgr_of(fused.cloud.image);
  out->capture.cloud = std::move(fused.cloud);
  return out;
}

std::shared_ptr<const CaptureOutcome> with_other_cables(const CaptureOutcome& fused,
                                                        const OtherCables& other) {
  auto out = std::make_shared<CaptureOutcome>(fused);
  for (const CaptureOutcome* view : {other.extra_view, other.earlier_survey})
    if (view) append_moved_cables(*view, fused, out->analysis.cable_grounds);
  return out;
}

std::shared_ptr<const CaptureOutcome> fuse_mission_captures(const CaptureOutcome& first,
                                                            const CaptureOutcome& second,
                                                            const OtherCables& other,
                                                            const AnalysisParams& params) {
  auto fused = fuse_captures(first, second, params);
  if (fused && !other.empty()) fused = with_other_cables(*fused, other);
  return fused;
}

std::string fused_map_label(const OtherCables& other) {
  std::string label = "views 1 and 2";
  if (other.extra_view) label += ", with the extra view's cables";
  if (other.earlier_survey) label += ", with the earlier survey's cables";
  return label;
}

}  // namespace nadir
