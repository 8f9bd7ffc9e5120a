// RobotTracker: alpha-beta prediction of the tag's centre and edge, a region
// of interest around it, decode first, appearance second, full frame when lost.
#include "engine/tracking/robot_tracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "engine/common/stopwatch.h"
#include "engine/tracking/tag_appearance.h"
#include "engine/tracking/tag_family.h"

namespace nadir {
namespace {

// The ROI detector decodes without decimation below this edge (decimation
// by 2 misses tags under ~2x the decode minimum); above it the user's setting.
// Either way with one thread: a region is small, and a second thread cost
// more in hand-overs (about 66 context switches a frame) than it saved.
constexpr double kFineDetectorBelowEdgePx = 48.0;
// Full-frame acquisition first searches quads at this many times the user's
// decimation (a quarter of the pixels at the default); a tag found there is
// decoded again at full resolution in a region around it, as the next frame
// would be. Only when that finds nothing is the whole frame searched at the
// user's decimation (small, far tags).
constexpr float kAcquisitionDecimationFactor = 2.0f;
// Gains of the alpha-beta filter: positions trust the measurement, the
// velocity and the edge's rate of change learn slowly (the robot moves
// smoothly in the image; what jumps from frame to frame is the camera's
// shake, which the search region absorbs instead).
constexpr double kVelocityGain = 0.2;
constexpr double kEdgeRateGain = 0.1;
// An appearance match's size moves the edge by this fraction of its miss.
constexpr double kTrackedEdgeGain = 0.3;
// The edge changes by at most this fraction of itself per second (50 %/s:
// the robot's range halving or doubling within 2 s).
constexpr double kMaxEdgeRate = 0.5;
// Cell sizes the occlusion retry of a full-frame search cycles through when
// the tag's size is unknown: 4 px x sqrt(2)^k, k < kRetryCells (to 32 px).
constexpr int kRetryCells = 7;
// Weight of the newest prediction miss in its running mean square, and how
// many of its rms the search region adds around the prediction: a camera
// that shakes (sway, vibration) gets a wider region, a steady one a tight one.
constexpr double kResidualGain = 0.2;
constexpr double kResidualGate = 3.0;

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
  std::optional<TagDetector> fine, region_detector,
      coarse;  // regions below / above 48 px; acquisition
  double context_ratio = 1.3;
  int border_cells = 8;      // cells across the detection edge
  double expected_edge = 0;  // hint for full-frame searches, px (0: unknown)
  int lost_retries = 0;      // full-frame occlusion retries so far
  cv::Mat grey_buffer, closed_buffer;

  // Track state at the last find (decoded or tracked).
  bool have_track = false;
  int id = -1;
  cv::Point2d center, velocity;      // px, px/s
  double residual_sq = 0;            // mean square prediction miss, px^2 (jitter, vibration)
  double edge = 0, edge_rate = 0;    // px, px/s
  TagCorners corners_from_center{};  // at `edge`
  double found_time = 0, decoded_time = 0, confidence = 0;
  int misses = 0;
  std::optional<TagAppearance> appearance;

  // Statistics.
  int frames = 0, n_decoded = 0, n_tracked = 0, n_predicted = 0, n_lost = 0, n_occluded = 0;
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
  // decoded: the detector's corners are exact; an appearance match's size
  // is noisy (blur, a few pixels) and only nudges the edge.
  void update(cv::Point2d c, double e, const TagCorners& corners, double t, bool decoded) {
    double new_edge = e;
    if (have_track) {
      const double dt = t - found_time;
      if (dt > 1e-6) {
        const cv::Point2d pred = center + velocity * dt;
        // Learnt from decodes only (an appearance match on clutter must not
        // widen the region that lets it match clutter again) one frame
        // after the last find (the shake between frames, not a long
        // extrapolation).
        const double miss = norm(c - pred);
        if (decoded && misses == 0)
          residual_sq = (1 - kResidualGain) * residual_sq + kResidualGain * miss * miss;
        velocity += (c - pred) * (kVelocityGain / dt);
        const double pred_e = std::max(1.0, edge + edge_rate * dt);
        if (!decoded) new_edge = pred_e + kTrackedEdgeGain * (e - pred_e);
        edge_rate += (new_edge - pred_e) * (kEdgeRateGain / dt);
        const double max_rate = kMaxEdgeRate * new_edge;
        edge_rate = std::clamp(edge_rate, -max_rate, max_rate);
      }
    } else {
      velocity = {0, 0};
      edge_rate = 0;
      residual_sq = 0;
    }
    have_track = true;
    center = c;
    edge = new_edge;
    const double k = e > 0 ? new_edge / e : 1.0;
    for (int i = 0; i < 4; ++i) corners_from_center[i] = (corners[i] - c) * k;
    found_time = t;
    misses = 0;
  }

  // A one-thread copy of the full-frame detector with the given decimation.
  static Expected<TagDetector*> variant(std::optional<TagDetector>& slot, const TagDetector& base,
                                        float quad_decimate) {
    if (!slot) {
      TagDetectorParams p = base.params();
      p.quad_decimate = quad_decimate;
      p.threads = 1;
      auto d = TagDetector::create(p);
      if (!d) return d.error();
      slot.emplace(std::move(d).value());
    }
    return &*slot;
  }

  Expected<TagDetector*> roi_detector(double predicted_edge_px) {
    const float decimate = full.params().quad_decimate;
    if (predicted_edge_px >= kFineDetectorBelowEdgePx || decimate <= 1.0f)
      return variant(region_detector, full, decimate);
    return variant(fine, full, 1.0f);
  }

  // Acquisition at reduced resolution: the coarse pass over the whole frame,
  // then the region around what it found at full resolution. nullopt when
  // the coarse pass finds nothing.
  Expected<std::optional<TagDetection>> acquire_coarse(const cv::Mat& image) {
    const float decimate =
        std::min(16.0f, full.params().quad_decimate * kAcquisitionDecimationFactor);
    auto detector = variant(coarse, full, decimate);
    if (!detector) return detector.error();
    auto tags = (*detector)->detect(image);
    if (!tags) return tags.error();
    const TagDetection* tag = pick(*tags, {0, 0});
    if (!tag) return std::optional<TagDetection>{};
    const double e = std::sqrt(std::max(0.0, tag->area_px));
    const double half = std::max(0.5 * params.min_roi_px, 0.5 * params.roi_scale * e);
    const cv::Rect region =
        cv::Rect(int(std::floor(tag->center_px.x - half)), int(std::floor(tag->center_px.y - half)),
                 int(std::ceil(2 * half)), int(std::ceil(2 * half))) &
        cv::Rect(0, 0, image.cols, image.rows);
    auto fine_detector = roi_detector(e);
    if (!fine_detector) return fine_detector.error();
    auto refined = (*fine_detector)->detect(image, region);
    if (!refined) return refined.error();
    const TagDetection* best = pick(*refined, tag->center_px);
    return std::optional<TagDetection>(best ? *best : *tag);
  }

  // Detections in `region` once dark lines narrower than the occluder
  // fraction of a cell are closed over (grey closing with a disk: a cell
  // holds a disk one cell across whatever its rotation, a square kernel
  // would erase cells turned by 45 deg), in frame coordinates. Empty when
  // the kernel would be under 3 px.
  Expected<std::vector<TagDetection>> detect_without_occluders(TagDetector& detector,
                                                               const cv::Mat& image,
                                                               const cv::Rect& region,
                                                               double cell_px) {
    const int k = int(std::lround(params.occluder_cell_fraction * cell_px)) | 1;
    const cv::Rect r = region & cv::Rect(0, 0, image.cols, image.rows);
    if (k < 3 || r.width < 8 || r.height < 8) return std::vector<TagDetection>{};
    const cv::Mat view = image(r);
    const cv::Mat* grey = &view;
    if (image.channels() != 1) {
      cv::cvtColor(view, grey_buffer,
                   image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
      grey = &grey_buffer;
    }
    cv::morphologyEx(*grey, closed_buffer, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    auto tags = detector.detect(closed_buffer);
    if (!tags) return tags;
    const cv::Point2d offset(r.x, r.y);
    for (TagDetection& t : *tags) {
      t.center_px += offset;
      for (cv::Point2d& p : t.corners_px) p += offset;
    }
    return tags;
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
    update(tag.center_px, e, tag.corners_px, t, true);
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

  struct Prediction {
    cv::Point2d center;
    double edge = 0;
    cv::Rect gate;  // where the tag should be: the appearance is searched here
    cv::Rect roi;   // the gate grown after misses: decoding searches here
  };
  // Where the tag should be at t and where to search for it; none without
  // a track or once it is lost_after_s old.
  std::optional<Prediction> predict(double t, cv::Size size) const {
    if (!have_track || t - found_time >= params.lost_after_s) return std::nullopt;
    const double dt = std::max(0.0, t - found_time);
    Prediction p;
    p.center = center + velocity * dt;
    p.edge = std::max(1.0, edge + edge_rate * dt);
    const double half = std::max(0.5 * params.min_roi_px,
                                 0.5 * params.roi_scale * p.edge + 0.5 * norm(velocity) * dt +
                                     kResidualGate * std::sqrt(residual_sq));
    const auto square = [&](double h) {
      return cv::Rect(int(std::floor(p.center.x - h)), int(std::floor(p.center.y - h)),
                      int(std::ceil(2 * h)), int(std::ceil(2 * h))) &
             cv::Rect(0, 0, size.width, size.height);
    };
    p.gate = square(half);
    // Decoding verifies the id, so it may look wider after misses; the
    // appearance cannot tell the tag from clutter that far out.
    p.roi = square(half * double(1 << std::min(misses, 3)));
    return p;
  }

  Expected<TrackResult> step(const cv::Mat& image, double t) {
    TrackResult r;
    const cv::Rect frame(0, 0, image.cols, image.rows);
    const std::optional<Prediction> prediction = predict(t, image.size());
    if (have_track && !prediction) have_track = false;        // lost: search the whole frame now
    if (prediction && prediction->roi.area() == 0) ++misses;  // predicted out of the frame
    if (prediction && prediction->roi.area() > 0) {
      const cv::Point2d pred_c = prediction->center;
      const double pred_e = prediction->edge;
      const cv::Rect roi = prediction->roi;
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
      if (params.occluder_cell_fraction > 0) {
        tags = detect_without_occluders(**detector, image, roi, pred_e / border_cells);
        if (!tags) return tags.error();
        if (const TagDetection* tag = pick(*tags, pred_c)) {
          TrackResult d = decoded(image, *tag, t);
          d.search_px = roi;
          d.occluder_removed = true;
          return d;
        }
      }
      if (params.track_appearance && appearance && pred_e >= params.min_tracked_edge_px) {
        AppearanceSearch s;
        s.predicted_center_px = pred_c;
        s.predicted_edge_px = pred_e;
        s.window_px = prediction->gate;
        s.prior_sigma_px = std::max({std::sqrt(residual_sq), 0.5 * pred_e, 2.0});
        const AppearanceMatch m = find_appearance(image, *appearance, s);
        if (m.found && m.correlation >= params.min_correlation &&
            std::abs(m.edge_px / pred_e - 1.0) <= params.max_edge_change &&
            m.edge_px >= params.min_tracked_edge_px &&
            prediction->gate.contains(cv::Point(m.center_px))) {
          update(m.center_px, m.edge_px, m.corners_px, t, false);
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
      ++misses;
    }
    if (prediction) {
      r.state = TrackState::kPredicted;
      r.tag_id = id;
      r.center_px = prediction->center;
      r.edge_px = prediction->edge;
      r.corners_px = corners_at(prediction->center, prediction->edge);
      r.area_px = corner_polygon_area_px(r.corners_px);
      r.confidence = confidence * std::max(0.0, 1.0 - (t - found_time) / params.lost_after_s);
      r.since_decoded_s = t - decoded_time;
      return r;
    }
    r.full_frame = true;
    r.search_px = frame;
    auto acquired = acquire_coarse(image);
    if (!acquired) return acquired.error();
    if (*acquired) {
      TrackResult d = decoded(image, **acquired, t);
      d.full_frame = true;
      d.search_px = frame;
      return d;
    }
    auto tags = full.detect(image);
    if (!tags) return tags.error();
    bool closed = false;
    if (tags->empty() && params.occluder_cell_fraction > 0) {
      // Unknown size: cells of 4 to 32 px in steps of sqrt(2), one per frame
      // (one of them is within the kernel's working range of any cell).
      const double cell = expected_edge > 0
                              ? expected_edge / border_cells
                              : 4.0 * std::pow(std::sqrt(2.0), lost_retries++ % kRetryCells);
      tags = detect_without_occluders(full, image, frame, cell);
      if (!tags) return tags.error();
      closed = true;
    }
    if (const TagDetection* tag = pick(*tags, {0, 0})) {
      TrackResult d = decoded(image, *tag, t);
      d.full_frame = true;
      d.search_px = frame;
      d.occluder_removed = closed;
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
  if (!(params.occluder_cell_fraction >= 0) || params.occluder_cell_fraction > 2)
    return Error{"robot tracker: occluder_cell_fraction must be in [0, 2]"};
  params.detector = detector.params();
  auto info = tag_family_info(params.detector.family);
  if (!info) return info.error();
  auto impl = std::make_unique<Impl>(std::move(detector), params);
  // The ring plus 4 %: a sliver of the robot's top, never the ground.
  impl->context_ratio = info->outer_to_detection_ratio() * 1.04;
  impl->border_cells = std::max(1, info->border_width_cells);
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
      s.n_occluded += result->occluder_removed ? 1 : 0;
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

cv::Rect RobotTracker::next_search_px(double time_s, cv::Size frame_size) const {
  const cv::Rect frame(0, 0, frame_size.width, frame_size.height);
  const auto p = impl_->predict(time_s, frame_size);
  if (!p) return frame;
  if (p->roi.area() == 0) return {};
  // A tag found in the region lies inside it (the detector and the
  // template need all of it), its centre ~0.5 edge in; its appearance and
  // the dark-square fit read up to 0.65 and 0.8 edge around that centre.
  const int m = int(std::ceil(0.3 * p->edge)) + 2;
  return cv::Rect(p->roi.x - m, p->roi.y - m, p->roi.width + 2 * m, p->roi.height + 2 * m) & frame;
}

void RobotTracker::set_expected_edge_px(double edge_px) {
  impl_->expected_edge = std::isfinite(edge_px) && edge_px > 0 ? edge_px : 0.0;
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
  st.occluded_decodes = s.n_occluded;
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
  s.frames = s.n_decoded = s.n_tracked = s.n_predicted = s.n_lost = s.n_occluded = 0;
  s.latency_sum = s.latency_max = 0;
}

const RobotTrackerParams& RobotTracker::params() const { return impl_->params; }

}  // namespace nadir
