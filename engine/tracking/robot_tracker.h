// RobotTracker: the robot's tag followed from frame to frame -- predicted,
// searched near the prediction, decoded when possible and otherwise kept by
// its dark square and last decoded appearance; full-frame search when lost.
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>

#include "engine/common/expected.h"
#include "engine/tracking/tag_detection.h"
#include "engine/tracking/tag_detector.h"

namespace nadir {

struct RobotTrackerParams {
  // The detector for full-frame searches (its tag_id is the robot's tag; -1
  // takes the best tag). Searches in a region of interest use a copy without
  // decimation while the tag is small (< 48 px), so it decodes at its limit.
  TagDetectorParams detector;
  // No detection and no verified appearance for this long: lost, full-frame
  // search from the next frame on. Predicted until then.
  double lost_after_s = 1.0;
  // Region of interest: roi_scale x the predicted edge, plus the predicted
  // motion, plus 3x the rms of recent prediction misses of decodes (the
  // camera's shake), at least min_roi_px. The appearance is searched there;
  // decoding (which checks the id) in a region doubled per frame without a
  // find.
  double roi_scale = 3.0;
  int min_roi_px = 64;
  // Beyond decoding range: keep the tag by its appearance once decoded.
  bool track_appearance = true;
  // Verification against the last decoded appearance: the correlation must
  // reach this and the edge may change by at most max_edge_change (relative)
  // from the prediction per frame. Matches are weighed by their distance
  // from the prediction (a lookalike farther out must correlate better), so
  // the threshold can sit low enough for vibration blur (0.55; 0.6 lost
  // blurred tags of ~15 px in the Table 4.3 experiment).
  double min_correlation = 0.55;
  double max_edge_change = 0.25;
  // Under this edge the appearance no longer tells the tag from clutter.
  double min_tracked_edge_px = 3.0;
  // Thin dark occluders -- a cable or the tether across the tag -- join its
  // black border to the dark ground and the detector loses the quad. A
  // search that decodes nothing is repeated on a grey closing of the region
  // (a disk, OpenCV morphology), which removes dark lines narrower than
  // occluder_cell_fraction x the tag's cell and keeps the cells themselves
  // (0.85 decoded 47 of 48 simulated frames with a cable across the tag,
  // none decoded without). 0 turns the retry off.
  double occluder_cell_fraction = 0.85;
};

enum class TrackState {
  kDecoded,    // decoded this frame (id checked)
  kTracked,    // not decoded, but its appearance verified near the prediction
  kPredicted,  // not seen this frame; the constant-velocity prediction
  kLost,       // not seen for lost_after_s (or never): no position
};
const char* to_string(TrackState state);

struct TrackResult {
  TrackState state = TrackState::kLost;
  int tag_id = -1;
  cv::Point2d center_px;    // TagDetection's image frame
  TagCorners corners_px{};  // TagDetection's corner order
  double area_px = 0.0;     // corner polygon
  double edge_px = 0.0;     // sqrt(area_px)
  // Decoded: min(1, decision margin / 60); tracked: the correlation;
  // predicted: the last confidence fading to 0 at lost_after_s; lost: 0.
  double confidence = 0.0;
  double decision_margin = 0.0;   // decoded only
  double correlation = 0.0;       // tracked only
  bool full_frame = false;        // searched the whole frame
  bool occluder_removed = false;  // decoded only after removing thin dark lines
  cv::Rect search_px;             // where it searched
  double since_decoded_s = 0.0;   // time since the last decode (0 when decoded now)
  double latency_ms = 0.0;        // processing time of this frame (wall clock)
  bool has_position() const { return state != TrackState::kLost; }
  bool seen() const { return state == TrackState::kDecoded || state == TrackState::kTracked; }
};

// Over the frames since the tracker was created or reset_stats().
struct TrackerStats {
  int frames = 0, decoded = 0, tracked = 0, predicted = 0, lost = 0;
  int occluded_decodes = 0;      // decoded after removing an occluder (counted in decoded)
  double fps = 0.0;              // 1000 / mean latency: frames per second of processing
  double mean_latency_ms = 0.0;  // per frame
  double max_latency_ms = 0.0;
  double decode_rate = 0.0;  // decoded / frames
  double seen_rate = 0.0;    // (decoded + tracked) / frames
};

class RobotTracker {
 public:
  // Error for bad detector parameters or a non-positive lost_after_s.
  static Expected<RobotTracker> create(const RobotTrackerParams& params);
  // With an existing detector (its parameters replace params.detector).
  static Expected<RobotTracker> create(TagDetector detector, RobotTrackerParams params);

  RobotTracker(RobotTracker&&) noexcept;
  RobotTracker& operator=(RobotTracker&&) noexcept;
  ~RobotTracker();

  // One frame (CV_8UC1, CV_8UC3 BGR or CV_8UC4) taken at time_s (the frame's
  // timestamp; only differences matter, they must not decrease). Error for
  // a bad image or a detector failure.
  Expected<TrackResult> track(const cv::Mat& image, double time_s);

  // The pixels a frame taken at time_s will be read in: the region of
  // interest around the prediction with a margin for the tag's ring (empty
  // when the prediction has left the frame), or the whole frame when there
  // is no track (or it is about to be declared lost). Pixels outside it are
  // not read -- a simulator may draw only this region.
  cv::Rect next_search_px(double time_s, cv::Size frame_size) const;

  // The tag's expected edge (px) while there is no track, e.g. from the
  // altitude or the tether length: sizes the occlusion retry of full-frame
  // searches. 0 (the default): unknown, the retry cycles through cells of
  // 4 to 32 px (steps of sqrt(2)) over successive frames.
  void set_expected_edge_px(double edge_px);

  // Forget the track (the next frame is a full-frame search).
  void reset();
  TrackerStats stats() const;
  void reset_stats();
  const RobotTrackerParams& params() const;

 private:
  struct Impl;
  explicit RobotTracker(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace nadir
