// RobotTracker on seeded synthetic frames: acquisition by a full-frame
// search, then a region of interest; prediction, loss after lost_after_s and
// re-acquisition; a tag kept by its appearance below decoding size; a tag
// decoded through a cable across it.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "engine/tracking/robot_tracker.h"
#include "tests/tracking/synthetic_tag_frame.h"

namespace nadir {
namespace {

constexpr int kId = 3;
const cv::Size kSize(640, 480);

RobotTracker make_tracker(RobotTrackerParams p = {}) {
  p.detector.tag_id = kId;
  p.detector.threads = 1;
  auto t = RobotTracker::create(p);
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  return std::move(t).value();
}

cv::Mat frame_with_tag(cv::Point2d centre, double edge_px, double angle_deg, std::uint64_t seed) {
  return testing::tag_frame(kSize, "tag36h11", kId,
                            testing::square_tag_corners(centre, edge_px, angle_deg), {}, seed);
}

cv::Mat frame_without_tag(std::uint64_t seed) {
  return testing::finish_frame(testing::textured_background(kSize, seed), {}, seed);
}

double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(RobotTracker, AcquiresByAFullFrameSearchThenSearchesARegionOfInterest) {
  RobotTracker tracker = make_tracker();
  for (int k = 0; k < 20; ++k) {
    const cv::Point2d truth(200 + 4.0 * k, 220 - 2.0 * k);
    const double t = k / 30.0;
    const cv::Rect planned = tracker.next_search_px(t, kSize);
    auto r = tracker.track(frame_with_tag(truth, 50, 10 + k, 10 + k), t);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->state, TrackState::kDecoded) << k;
    EXPECT_EQ(r->tag_id, kId);
    EXPECT_LT(distance(r->center_px, truth), 1.0) << k;
    EXPECT_EQ(r->search_px & planned, r->search_px)
        << "next_search_px announced where it would read, frame " << k;
    if (k == 0) {
      EXPECT_TRUE(r->full_frame);
    } else {
      EXPECT_FALSE(r->full_frame) << k;
      EXPECT_LT(r->search_px.area(), kSize.area() / 4) << k;
      EXPECT_TRUE(r->search_px.contains(cv::Point(truth))) << k;
    }
  }
  const TrackerStats s = tracker.stats();
  EXPECT_EQ(s.frames, 20);
  EXPECT_EQ(s.decoded, 20);
  EXPECT_DOUBLE_EQ(s.decode_rate, 1.0);
  EXPECT_GT(s.fps, 0.0);
  EXPECT_GT(s.max_latency_ms, 0.0);
}

TEST(RobotTracker, PredictsThenReportsLostThenReacquires) {
  RobotTrackerParams p;
  p.lost_after_s = 0.45;  // between frames: no tie with the 0.1 s frame times
  RobotTracker tracker = make_tracker(p);
  double t = 0;
  for (int k = 0; k < 5; ++k, t += 0.1) {
    auto r = tracker.track(frame_with_tag({300 + 3.0 * k, 240}, 60, 0, k), t);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->state, TrackState::kDecoded);
  }
  // The tag disappears: predicted (fading confidence, moving on at the
  // learnt velocity) until 0.45 s after the last find, then lost.
  const double last_seen = t - 0.1;
  double previous_confidence = 1.0;
  for (int k = 0; k < 8; ++k, t += 0.1) {
    auto r = tracker.track(frame_without_tag(100 + k), t);
    ASSERT_TRUE(r.ok());
    if (t - last_seen < 0.45) {
      EXPECT_EQ(r->state, TrackState::kPredicted) << "t " << t;
      EXPECT_TRUE(r->has_position());
      EXPECT_FALSE(r->seen());
      EXPECT_LT(r->confidence, previous_confidence);
      EXPECT_GT(r->center_px.x, 312.0) << "carried on to the right";
      previous_confidence = r->confidence;
    } else {
      EXPECT_EQ(r->state, TrackState::kLost) << "t " << t;
      EXPECT_FALSE(r->has_position());
      EXPECT_TRUE(r->full_frame) << "lost: the whole frame is searched";
    }
  }
  // Back elsewhere: found by the full-frame search.
  auto r = tracker.track(frame_with_tag({120, 380}, 60, 30, 200), t);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->state, TrackState::kDecoded);
  EXPECT_TRUE(r->full_frame);
  EXPECT_LT(distance(r->center_px, {120, 380}), 1.0);
  const TrackerStats s = tracker.stats();
  EXPECT_EQ(s.predicted + s.lost, 8);
  EXPECT_GT(s.lost, 0);
}

TEST(RobotTracker, KeepsATagBelowDecodingSizeByItsAppearance) {
  // The tag shrinks from 40 px to 5 px (2 % per frame), drifting slowly:
  // decoded while it can be, then tracked, always near the truth.
  RobotTracker tracker = make_tracker();
  double edge = 40;
  int decoded = 0, tracked = 0, wrong = 0, frames = 0;
  double smallest_tracked = 1e9;
  for (int k = 0; edge > 5.0; ++k, edge /= 1.02, ++frames) {
    const cv::Point2d truth(320 + 0.5 * k, 240 - 0.3 * k);
    auto r = tracker.track(frame_with_tag(truth, edge, 15, 500 + k), k / 15.0);
    ASSERT_TRUE(r.ok());
    if (!r->seen()) continue;
    if (distance(r->center_px, truth) > std::max(2.0, 0.5 * edge)) ++wrong;
    if (r->state == TrackState::kDecoded) ++decoded;
    if (r->state == TrackState::kTracked) {
      ++tracked;
      smallest_tracked = std::min(smallest_tracked, edge);
      EXPECT_GT(r->correlation, 0.5);
    }
  }
  std::printf("%d frames: %d decoded, %d tracked (down to %.1f px), %d wrong\n", frames, decoded,
              tracked, smallest_tracked, wrong);
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(decoded, 10);
  EXPECT_GT(tracked, 20) << "kept beyond decoding size";
  EXPECT_LT(smallest_tracked, 8.0);
  EXPECT_GE(decoded + tracked, frames * 9 / 10);
}

TEST(RobotTracker, DecodesThroughACableAcrossTheTag) {
  // A dark line 0.4 cells wide (the tag's cell: 96 / 8 = 12 px) joins the
  // black border to the ground: the detector alone loses the quad.
  const cv::Point2d centre(300, 250);
  cv::Mat grey = testing::textured_background(kSize, 77);
  (void)draw_tag(grey, "tag36h11", kId, testing::square_tag_corners(centre, 96, 8));
  cv::line(grey, {180, 60}, {420, 460}, cv::Scalar(15), 5, cv::LINE_AA);
  const cv::Mat frame = testing::finish_frame(grey, {}, 77);

  TagDetectorParams dp;
  dp.tag_id = kId;
  auto plain = TagDetector::create(dp);
  ASSERT_TRUE(plain.ok());
  ASSERT_TRUE(plain->detect(frame)->empty()) << "the cable no longer hides the tag: test moot";

  RobotTrackerParams off;
  off.occluder_cell_fraction = 0;
  RobotTracker without = make_tracker(off);
  EXPECT_EQ(without.track(frame, 0.0)->state, TrackState::kLost);

  RobotTracker tracker = make_tracker();
  tracker.set_expected_edge_px(100);  // e.g. from the altitude
  auto r = tracker.track(frame, 0.0);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->state, TrackState::kDecoded);
  EXPECT_TRUE(r->occluder_removed);
  EXPECT_LT(distance(r->center_px, centre), 1.0);
  // And in the region of interest on the next frame, with no hint needed.
  auto next = tracker.track(frame, 1.0 / 30);
  ASSERT_TRUE(next.ok());
  EXPECT_EQ(next->state, TrackState::kDecoded);
  EXPECT_FALSE(next->full_frame);
  EXPECT_EQ(tracker.stats().occluded_decodes, 2);

  // Without a hint the full-frame retry cycles through 7 cell sizes, one
  // per frame: found within the cycle.
  RobotTracker unhinted = make_tracker();
  int frames_needed = 1;
  while (frames_needed <= 7 && !unhinted.track(frame, frames_needed / 30.0)->seen())
    ++frames_needed;
  EXPECT_LE(frames_needed, 7);
}

TEST(RobotTracker, ClearErrors) {
  RobotTrackerParams bad;
  bad.lost_after_s = 0;
  EXPECT_FALSE(RobotTracker::create(bad).ok());
  RobotTrackerParams bad_family;
  bad_family.detector.family = "tag99h99";
  auto e = RobotTracker::create(bad_family);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("tag99h99"), std::string::npos);
  RobotTracker tracker = make_tracker();
  EXPECT_FALSE(tracker.track(cv::Mat(), 0).ok());
  EXPECT_FALSE(tracker.track(cv::Mat(10, 10, CV_32FC1), 0).ok());
  EXPECT_FALSE(tracker.track(frame_without_tag(1), std::nan("")).ok());
}

}  // namespace
}  // namespace nadir
