// RobotTracker: alpha-beta prediction of the tag's centre and edge, a region
// of interest around it, decode first, appearance second, full frame when lost.
#include "engine/tracking/robot_tracker.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/common/stopwatch.h"
#include "engine/tracking/tag_appearance.h"
#include "engine/tracking/tag_family.h"

namespace nadir {
namespace {

// The ROI detector decodes without decimation below this edge (decimation
// by 2 misses tags under ~2x the decode minimum); above it the user's setting.
constexpr double kFineDetectorBelowEdgePx = 48.0;
// Velocity gain of the alpha-beta filter (positions trust the measurement).
constexpr double kVelocityGain = 0.5;

double norm(cv::Point2d p) { return std::hypot(p.x, p.y); }

}  // namespace

const char* to_string(TrackState state) {
  switch (state) {
    case TrackState::kDecoded:
      return "decoded";
    case TrackState::kTracked:
      return "tracked";
    case TrackState::kPredicted:
      return "predicted";
    case TrackState::kLost:
      return "lost";
  }
  return "lost";
}

struct RobotTracker::Impl {
  RobotTrackerParams params;
  TagDetector full;
  std::optional<TagDetector> fine;
  double context_ratio = 1.3;

  // Track state at the last find (decoded or tracked).
  bool have_track = false;
  int id = -1;
  cv::Point2d center, velocity;      // px, px/s
  double edge = 0, edge_rate = 0;    // px, px/s
  TagCorners corners_from_center{};  // at `edge`
  double found_time = 0, decoded_time = 0, confidence = 0;
  int misses = 0;
  std::optional<TagAppearance> appearance;

  // Statistics.
  int frames = 0, n_decoded = 0, n_tracked = 0, n_predicted = 0, n_lost = 0;
  double latency_sum = 0, latency_max = 0;

  Impl(TagDetector d, RobotTrackerParams p) : params(std::move(p)), full(std::move(d)) {}

  TagCorners corners_at(cv::Point2d c, double e) const {
    TagCorners out;
    const double k = edge > 0 ? e / edge : 1.0;
    for (int i = 0; i < 4; ++i) out[i] = c + corners_from_center[i] * k;
    return out;
  }

  // Takes a find at time t: positions from the measurement, rates updated
  // from the prediction residual.
  void update(cv::Point2d c, double e, const TagCorners& corners, double t) {
    if (have_track) {
      const double dt = t - found_time;
      if (dt > 1e-6) {
        const cv::Point2d pred = center + velocity * dt;
        velocity += (c - pred) * (kVelocityGain / dt);
        const double pred_e = edge + edge_rate * dt;
        edge_rate += (e - pred_e) * (kVelocityGain / dt);
      }
    } else {
      velocity = {0, 0};
      edge_rate = 0;
    }
    have_track = true;
    center = c;
    edge = e;
    for (int i = 0; i < 4; ++i) corners_from_center[i] = corners[i] - c;
    found_time = t;
    misses = 0;
  }

  Expected<TagDetector*> roi_detector(double predicted_edge_px) {
    if (predicted_edge_px >= kFineDetectorBelowEdgePx || full.params().quad_decimate <= 1.0f)
      return &full;
    if (!fine) {
      TagDetectorParams p = full.params();
      p.quad_decimate = 1.0f;
      p.threads = 1;  // a small region: thread start-up costs more than it saves
      auto d = TagDetector::create(p);
      if (!d) return d.error();
      fine.emplace(std::move(d).value());
    }
    return &*fine;
  }

  // The wanted tag among detections: the robot's id, nearest the prediction.
  const TagDetection* pick(const std::vector<TagDetection>& tags, cv::Point2d near) const {
    const TagDetection* best = nullptr;
    double best_d = 1e300;
    for (const TagDetection& t : tags) {
      if (params.detector.tag_id >= 0 && t.id != params.detector.tag_id) continue;
      if (params.detector.tag_id < 0 && have_track && t.id != id) continue;
      const double d = have_track ? norm(t.center_px - near) : -t.decision_margin;
      if (d < best_d) best_d = d, best = &t;
    }
    return best;
  }

  TrackResult decoded(const cv::Mat& image, const TagDetection& tag, double t) {
    const double e = std::sqrt(std::max(0.0, tag.area_px));
    update(tag.center_px, e, tag.corners_px, t);
    id = tag.id;
    decoded_time = t;
    confidence = std::min(1.0, tag.decision_margin / 60.0);
    if (params.track_appearance) {
      auto app = capture_appearance(image, tag, context_ratio);
      if (app) appearance = std::move(app).value();  // else: keep the previous one
    }
    TrackResult r;
    r.state = TrackState::kDecoded;
    r.tag_id = tag.id;
    r.center_px = tag.center_px;
    r.corners_px = tag.corners_px;
    r.area_px = tag.area_px;
    r.edge_px = e;
    r.confidence = confidence;
    r.decision_margin = tag.decision_margin;
    return r;
  }

  Expected<TrackResult> step(const cv::Mat& image, double t) {
    TrackResult r;
    const cv::Rect frame(0, 0, image.cols, image.rows);
    if (have_track) {
      const double dt = std::max(0.0, t - found_time);
      const cv::Point2d pred_c = center + velocity * dt;
      const double pred_e = std::max(1.0, edge + edge_rate * dt);
      const double grow = double(1 << std::min(misses, 3));
      const double half = grow * std::max(0.5 * params.min_roi_px, 0.5 * params.roi_scale * pred_e +
                                                                       0.5 * norm(velocity) * dt);
      const cv::Rect roi =
          cv::Rect(int(std::floor(pred_c.x - half)), int(std::floor(pred_c.y - half)),
                   int(std::ceil(2 * half)), int(std::ceil(2 * half))) &
          frame;
      r.search_px = roi;
      auto detector = roi_detector(pred_e);
      if (!detector) return detector.error();
      auto tags = (*detector)->detect(image, roi);
      if (!tags) return tags.error();
      if (const TagDetection* tag = pick(*tags, pred_c)) {
        TrackResult d = decoded(image, *tag, t);
        d.search_px = roi;
        return d;
      }
      if (params.track_appearance && appearance && pred_e >= params.min_tracked_edge_px) {
        AppearanceSearch s;
        s.predicted_center_px = pred_c;
        s.predicted_edge_px = pred_e;
        s.window_px = roi;
        const AppearanceMatch m = find_appearance(image, *appearance, s);
        if (m.found && m.correlation >= params.min_correlation &&
            std::abs(m.edge_px / pred_e - 1.0) <= params.max_edge_change &&
            m.edge_px >= params.min_tracked_edge_px && roi.contains(cv::Point(m.center_px))) {
          update(m.center_px, m.edge_px, m.corners_px, t);
          confidence = m.correlation;
          r.state = TrackState::kTracked;
          r.tag_id = id;
          r.center_px = m.center_px;
          r.corners_px = m.corners_px;
          r.area_px = corner_polygon_area_px(m.corners_px);
          r.edge_px = m.edge_px;
          r.confidence = m.correlation;
          r.correlation = m.correlation;
          r.since_decoded_s = t - decoded_time;
          return r;
        }
      }
      if (t - found_time < params.lost_after_s) {
        ++misses;
        r.state = TrackState::kPredicted;
        r.tag_id = id;
        r.center_px = pred_c;
        r.edge_px = pred_e;
        r.corners_px = corners_at(pred_c, pred_e);
        r.area_px = corner_polygon_area_px(r.corners_px);
        r.confidence = confidence * std::max(0.0, 1.0 - (t - found_time) / params.lost_after_s);
        r.since_decoded_s = t - decoded_time;
        return r;
      }
      have_track = false;  // lost: the whole frame from now on
      r.state = TrackState::kLost;
      r.since_decoded_s = t - decoded_time;
      return r;
    }
    r.full_frame = true;
    r.search_px = frame;
    auto tags = full.detect(image);
    if (!tags) return tags.error();
    if (const TagDetection* tag = pick(*tags, {0, 0})) {
      TrackResult d = decoded(image, *tag, t);
      d.full_frame = true;
      d.search_px = frame;
      return d;
    }
    r.state = TrackState::kLost;
    r.since_decoded_s = decoded_time > 0 ? t - decoded_time : 0.0;
    return r;
  }
};

Expected<RobotTracker> RobotTracker::create(const RobotTrackerParams& params) {
  auto detector = TagDetector::create(params.detector);
  if (!detector) return detector.error();
  return create(std::move(detector).value(), params);
}

Expected<RobotTracker> RobotTracker::create(TagDetector detector, RobotTrackerParams params) {
  if (!(params.lost_after_s > 0)) return Error{"robot tracker: lost_after_s must be positive"};
  if (!(params.roi_scale > 0) || params.min_roi_px < 8)
    return Error{"robot tracker: roi_scale must be positive and min_roi_px at least 8"};
  if (!(params.max_edge_change > 0) || !(params.min_tracked_edge_px > 0))
    return Error{"robot tracker: max_edge_change and min_tracked_edge_px must be positive"};
  params.detector = detector.params();
  auto info = tag_family_info(params.detector.family);
  if (!info) return info.error();
  auto impl = std::make_unique<Impl>(std::move(detector), params);
  // The ring plus 4 %: a sliver of the robot's top, never the ground.
  impl->context_ratio = info->outer_to_detection_ratio() * 1.04;
  return RobotTracker(std::move(impl));
}

RobotTracker::RobotTracker(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotTracker::RobotTracker(RobotTracker&&) noexcept = default;
RobotTracker& RobotTracker::operator=(RobotTracker&&) noexcept = default;
RobotTracker::~RobotTracker() = default;

Expected<TrackResult> RobotTracker::track(const cv::Mat& image, double time_s) {
  const Stopwatch watch;
  if (image.empty()) return Error{"robot tracker: empty image"};
  if (image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
    return Error{"robot tracker: expected an 8-bit grey, BGR or BGRA image"};
  if (!std::isfinite(time_s)) return Error{"robot tracker: non-finite frame time"};
  auto result = impl_->step(image, time_s);
  if (!result) return result;
  Impl& s = *impl_;
  result->latency_ms = watch.elapsed_ms();
  ++s.frames;
  s.latency_sum += result->latency_ms;
  s.latency_max = std::max(s.latency_max, result->latency_ms);
  switch (result->state) {
    case TrackState::kDecoded:
      ++s.n_decoded;
      break;
    case TrackState::kTracked:
      ++s.n_tracked;
      break;
    case TrackState::kPredicted:
      ++s.n_predicted;
      break;
    case TrackState::kLost:
      ++s.n_lost;
      break;
  }
  return result;
}

void RobotTracker::reset() {
  impl_->have_track = false;
  impl_->appearance.reset();
  impl_->misses = 0;
}

TrackerStats RobotTracker::stats() const {
  const Impl& s = *impl_;
  TrackerStats st;
  st.frames = s.frames;
  st.decoded = s.n_decoded;
  st.tracked = s.n_tracked;
  st.predicted = s.n_predicted;
  st.lost = s.n_lost;
  if (s.frames > 0) {
    st.mean_latency_ms = s.latency_sum / s.frames;
    st.max_latency_ms = s.latency_max;
    st.fps = st.mean_latency_ms > 0 ? 1000.0 / st.mean_latency_ms : 0.0;
    st.decode_rate = double(s.n_decoded) / s.frames;
    st.seen_rate = double(s.n_decoded + s.n_tracked) / s.frames;
  }
  return st;
}

void RobotTracker::reset_stats() {
  Impl& s = *impl_;
  s.frames = s.n_decoded = s.n_tracked = s.n_predicted = s.n_lost = 0;
  s.latency_sum = s.latency_max = 0;
}

const RobotTrackerParams& RobotTracker::params() const { return impl_->params; }

}  // namespace nadir
