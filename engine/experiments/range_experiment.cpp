// Table 4.3 in the synthetic nadir view. A frame counts as found when the
// reported centre is within max(2 px, half an edge) of the truth.
#include "engine/experiments/range_experiment.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/camera/camera_intrinsics.h"
#include "engine/experiments/synthetic_nadir_view.h"
#include "engine/tracking/robot_tracker.h"
#include "engine/tracking/tag_detector.h"

namespace nadir {
namespace {

struct Motion {
  const RangeExperimentOptions& o;
  bool vibration;
  CameraTilt at(double t) const {
    const double ws = 2 * CV_PI / o.sway_period_s, A = o.sway_amplitude_deg;
    CameraTilt c{A * (0.7 * std::sin(ws * t + 0.3) + 0.3 * std::sin(2.3 * ws * t + 1.1)),
                 A * (0.7 * std::sin(ws * 0.93 * t + 2.0) + 0.3 * std::sin(2.3 * ws * t + 0.4))};
    if (vibration) {
      const double w = 2 * CV_PI * o.vibration_frequency_hz, V = o.vibration_amplitude_deg;
      c.about_x_deg += V * (0.8 * std::sin(w * t + 0.7) + 0.4 * std::sin(1.37 * w * t + 2.1));
      c.about_y_deg +=
          V * (0.8 * std::sin(1.09 * w * t + 1.3) + 0.4 * std::sin(1.61 * w * t + 0.2));
    }
    return c;
  }
  std::vector<CameraTilt> exposure(double t) const {
    if (!vibration || o.blur_samples < 2) return {at(t)};
    std::vector<CameraTilt> s;
    for (int k = 0; k < o.blur_samples; ++k)
      s.push_back(at(t + (double(k) / (o.blur_samples - 1) - 0.5) * o.exposure_ms * 1e-3));
    return s;
  }
};

cv::Point2d centre_of(const TagCorners& c) { return (c[0] + c[1] + c[2] + c[3]) * 0.25; }

bool close_to(cv::Point2d found, cv::Point2d truth, double edge_px) {
  const cv::Point2d d = found - truth;
  return std::hypot(d.x, d.y) <= std::max(2.0, 0.5 * edge_px);
}

}  // namespace

Expected<RangeCellResult> run_range_cell(int width_px, int height_px, double hfov_deg,
                                         bool vibration, const RangeExperimentOptions& o) {
  auto camera = CameraIntrinsics::from_hfov(width_px, height_px, hfov_deg);
  if (!camera) return camera.error();
  SyntheticNadirScene scene;
  scene.camera = *camera;
  scene.family = o.family;
  scene.tag_size_m = o.tag_size_m;
  scene.robot_top_m = o.tag_size_m * 0.40 / 0.305;
  scene.noise_sigma = o.noise_sigma;
  scene.seed = o.seed;
  auto view = SyntheticNadirView::create(scene);
  if (!view) return view.error();
  const Motion motion{o, vibration};
  RangeCellResult res;
  res.width_px = width_px;
  res.height_px = height_px;
  res.hfov_deg = hfov_deg;
  res.vibration = vibration;
  const double f = camera->fx;
  // The robot a little off the axis, slowly turning: nothing is axis-aligned.
  auto placement = [&](double d, double t) {
    return TagPlacement{0.03 * d, -0.02 * d, d, 10.0 + 2.0 * t};
  };

  // Decoded range: fresh detections without decimation (the detector's best)
  // in a window around the tag -- the same decode as a full-frame search at
  // a fraction of its cost.
  {
    TagDetectorParams p;
    p.family = o.family;
    p.tag_id = 0;
    p.quad_decimate = 1.0f;
    p.threads = 1;
    auto detector = TagDetector::create(p);
    if (!detector) return detector.error();
    double t = 0;
    std::uint32_t frame = 0;
    // Coarse steps (10 %) to the first failing window, then back to the last
    // passing distance and on in fine steps (decoded_step) to the limit.
    const double fine = o.decoded_step, coarse = std::max(fine, 0.10);
    double step = coarse;
    for (double d = f * o.tag_size_m / o.start_edge_px;;) {
      int found = 0;
      double edge = 0;
      for (int i = 0; i < o.frames_per_window; ++i, t += 1.0 / o.camera_fps) {
        const auto tilts = motion.exposure(t);
        const TagPlacement place = placement(d, t);
        const TagCorners truth = view->project_tag(place, motion.at(t));
        const cv::Point2d c = centre_of(truth);
        edge = std::sqrt(corner_polygon_area_px(truth));
        const int half = int(edge) + 32;  // the tag, its ring and the sway
        const cv::Rect win(int(c.x) - half, int(c.y) - half, 2 * half, 2 * half);
        const cv::Rect clipped = win & cv::Rect(0, 0, width_px, height_px);
        const cv::Mat patch = view->render(place, tilts, frame++, clipped);
        auto tags = detector->detect(patch);
        if (!tags) return tags.error();
        for (const TagDetection& tag : *tags)
          if (close_to(tag.center_px + cv::Point2d(clipped.x, clipped.y), c, edge)) {
            ++found;
            break;
          }
      }
      if (found < o.min_found_per_window) {
        if (step == fine || res.decoded_range_m == 0) break;
        step = fine;  // refine from the last distance that passed
        d = res.decoded_range_m * (1.0 + step);
        continue;
      }
      res.decoded_range_m = d;
      res.decoded_edge_px = edge;
      if (edge < 2.0) break;
      d *= 1.0 + step;
    }
  }

  // Tracked range: acquired close, carried outwards frame by frame.
  {
    RobotTrackerParams p;
    p.detector.family = o.family;
    p.detector.tag_id = 0;
    auto tracker = RobotTracker::create(p);
    if (!tracker) return tracker.error();
    double d = f * o.tag_size_m / o.start_edge_px, t = 0;
    std::uint32_t frame = 0;
    bool acquired = false;
    // Only the pixels the tracker will read are drawn (the rest of the
    // buffer is never looked at).
    cv::Mat image(height_px, width_px, CV_8UC1, cv::Scalar(0));
    for (int window = 0; window < 10000; ++window) {
      int found = 0;
      double far_m = 0, far_edge = 0;
      for (int i = 0; i < o.frames_per_window; ++i, t += 1.0 / o.camera_fps) {
        if (acquired && found + (o.frames_per_window - i) < o.min_found_per_window)
          break;  // this window can no longer pass
        const TagPlacement place = placement(d, t);
        const TagCorners truth = view->project_tag(place, motion.at(t));
        const double edge = std::sqrt(corner_polygon_area_px(truth));
        const cv::Rect region = tracker->next_search_px(t, image.size());
        if (region.area() > 0)
          view->render(place, motion.exposure(t), frame, region).copyTo(image(region));
        ++frame;
        auto r = tracker->track(image, t);
        if (!r) return r.error();
        ++res.tracked_frames;
        if (r->seen() && close_to(r->center_px, centre_of(truth), edge)) {
          ++found;
          acquired = true;
          far_m = d, far_edge = edge;
        }
        if (acquired) d *= 1.0 + o.tracked_step;  // the robot starts away once it is seen
      }
      if (!acquired) {
        if (window >= 2) break;  // never acquired, even close
        continue;
      }
      if (found < o.min_found_per_window) break;
      res.tracked_range_m = far_m;
      res.tracked_edge_px = far_edge;
      if (far_edge < 1.5) break;
    }
    const TrackerStats s = tracker->stats();
    res.tracker_mean_latency_ms = s.mean_latency_ms;
    res.tracker_max_latency_ms = s.max_latency_ms;
  }
  return res;
}

}  // namespace nadir
