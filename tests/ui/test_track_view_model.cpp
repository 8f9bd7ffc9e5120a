// The tracking panel's model: recent offsets, detection rate and sample rate over a time window.
#include <gtest/gtest.h>

#include <vector>

#include "ui/track_view_model.h"

namespace nadir::ui {
namespace {

// 11 samples at 2 Hz (t 0.0 .. 5.0); every third one (0, 3, 6, 9) lost.
std::vector<TrackSampleRecord> two_hz_track() {
  std::vector<TrackSampleRecord> track;
  for (int i = 0; i <= 10; ++i) {
    TrackSampleRecord s;
    s.t_s = 0.5 * i;
    s.detected = i % 3 != 0;
    s.north_m = 0.1 * i;
    s.east_m = -0.2 * i;
    s.range_m = 2.0 + 0.01 * i;
    track.push_back(s);
  }
  return track;
}

TEST(TrackViewModel, RecentOffsetsAreTheDetectedSamplesOfTheWindow) {
  // Window 2 s before t 5.0: samples 6..10 (t 3.0 .. 5.0), of which 7, 8, 10 were detected.
  const OffsetSeries s = recent_offsets(two_hz_track(), 2.0);
  ASSERT_EQ(s.north_m.size(), 3u);
  ASSERT_EQ(s.east_m.size(), 3u);
  ASSERT_EQ(s.range_m.size(), 3u);
  EXPECT_FLOAT_EQ(s.north_m[0], 0.7f);
  EXPECT_FLOAT_EQ(s.north_m[1], 0.8f);
  EXPECT_FLOAT_EQ(s.north_m[2], 1.0f);
  EXPECT_FLOAT_EQ(s.east_m[0], -1.4f);
  EXPECT_FLOAT_EQ(s.east_m[2], -2.0f);
  EXPECT_FLOAT_EQ(s.range_m[0], 2.07f);
  EXPECT_FLOAT_EQ(s.range_m[2], 2.10f);
}

TEST(TrackViewModel, WindowCoveringEverything) {
  const auto track = two_hz_track();
  const OffsetSeries s = recent_offsets(track, 100);
  ASSERT_EQ(s.north_m.size(), 7u);  // 11 samples, 4 lost
  EXPECT_FLOAT_EQ(s.north_m.front(), 0.1f);
  EXPECT_FLOAT_EQ(s.north_m.back(), 1.0f);
  EXPECT_DOUBLE_EQ(detection_rate(track, 100), 7.0 / 11.0);
  EXPECT_DOUBLE_EQ(sample_rate_hz(track, 100), 2.0);  // 10 intervals over 5 s
}

TEST(TrackViewModel, DetectionRateOfTheWindow) {
  const auto track = two_hz_track();
  EXPECT_DOUBLE_EQ(detection_rate(track, 2.0), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(detection_rate(track, 0.5), 1.0 / 2.0);  // samples 9 (lost) and 10
  EXPECT_DOUBLE_EQ(detection_rate(track, 0.0), 1.0);        // only the newest (detected)
}

TEST(TrackViewModel, SampleRateOfTheWindow) {
  const auto track = two_hz_track();
  EXPECT_DOUBLE_EQ(sample_rate_hz(track, 2.0), 2.0);  // 4 intervals over 2 s
  EXPECT_DOUBLE_EQ(sample_rate_hz(track, 0.0), 0.0);  // one sample: no rate
}

TEST(TrackViewModel, IrregularSamples) {
  std::vector<TrackSampleRecord> track(4);
  track[0].t_s = 0;
  track[1].t_s = 9.0;
  track[2].t_s = 9.5;
  track[3].t_s = 10.0;
  track[3].detected = true;
  // Window 1.5 s: t 9.0 .. 10.0, three samples, two intervals over 1 s.
  EXPECT_DOUBLE_EQ(sample_rate_hz(track, 1.5), 2.0);
  EXPECT_DOUBLE_EQ(detection_rate(track, 1.5), 1.0 / 3.0);
  EXPECT_EQ(recent_offsets(track, 1.5).north_m.size(), 1u);
}

TEST(TrackViewModel, NoSamples) {
  const std::vector<TrackSampleRecord> none;
  EXPECT_TRUE(recent_offsets(none, 10).north_m.empty());
  EXPECT_DOUBLE_EQ(detection_rate(none, 10), 0.0);
  EXPECT_DOUBLE_EQ(sample_rate_hz(none, 10), 0.0);
}

TEST(TrackViewModel, AllLost) {
  std::vector<TrackSampleRecord> track(3);
  for (int i = 0; i < 3; ++i) track[std::size_t(i)].t_s = i;
  EXPECT_TRUE(recent_offsets(track, 10).north_m.empty());
  EXPECT_DOUBLE_EQ(detection_rate(track, 10), 0.0);
  EXPECT_DOUBLE_EQ(sample_rate_hz(track, 10), 1.0);
}

}  // namespace
}  // namespace nadir::ui
