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
TEST(TrackViewModel, LastFixIsTheNewestDetectedSample) {
  std::vector<TrackSampleRecord> track = two_hz_track();  // sample 9 (t 4.5) lost, 10 detected
  EXPECT_DOUBLE_EQ(*last_fix_t_s(track), 5.0);
  track.back().detected = false;
  EXPECT_DOUBLE_EQ(*last_fix_t_s(track), 4.0);  // sample 8
  for (TrackSampleRecord& t : track) t.detected = false;
  EXPECT_FALSE(last_fix_t_s(track));
}

TEST(TrackViewModel, PathKeepsCellChangesOfDetectedSamples) {
  std::vector<TrackSampleRecord> track;
  auto add = [&](bool detected, int row, int col) {
    TrackSampleRecord s;
    s.detected = detected;
    s.cell_row = row;
    s.cell_col = col;
    track.push_back(s);
  };
  add(true, 5, 5);
  add(true, 5, 5);
  add(false, 9, 9);  // not detected: not on the path
  add(true, 4, 5);
  add(true, -1, -1);  // off the grid
  add(true, 5, 5);    // back: counted again
  const auto path = robot_path(track);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1], (GridCell{4, 5}));
  EXPECT_EQ(path[2], (GridCell{5, 5}));
}

TEST(TrackViewModel, CourseOnGridClockwiseFromUp) {
  EXPECT_FALSE(course_on_grid_deg({}));
  EXPECT_FALSE(course_on_grid_deg({{3, 3}}));
  EXPECT_NEAR(*course_on_grid_deg({{5, 3}, {4, 3}}), 0, 1e-9);    // up the grid
  EXPECT_NEAR(*course_on_grid_deg({{5, 3}, {5, 4}}), 90, 1e-9);   // right
  EXPECT_NEAR(*course_on_grid_deg({{5, 3}, {6, 3}}), 180, 1e-9);  // down
  EXPECT_NEAR(*course_on_grid_deg({{5, 3}, {5, 2}}), 270, 1e-9);  // left
  // Only the last `cells` cells count: an old detour does not.
  EXPECT_NEAR(*course_on_grid_deg({{0, 0}, {9, 9}, {9, 8}, {8, 8}}, 2), 0, 1e-9);
}

TEST(TrackViewModel, ReadoutShowsDashesNotZerosWithoutAFix) {
  MissionModel m;
  m.t_s = 5.0;
  m.track = two_hz_track();  // the newest sample (t 5.0) is detected
  TrackReadout r = track_readout(m);
  EXPECT_TRUE(r.fix);
  EXPECT_EQ(r.status, "Tag detected");
  EXPECT_EQ(r.range, "Range 2.10 m");
  EXPECT_EQ(r.fix_age, "fix 0.0 s old");

  m.track.back().detected = false;  // lost for a moment: last fix at t 4.0
  m.t_s = 6.5;
  r = track_readout(m);
  EXPECT_FALSE(r.fix);
  EXPECT_EQ(r.status, "Tag not detected");
  EXPECT_EQ(r.range, "Range --");
  EXPECT_EQ(r.offset_level, "Offset north --  east --");
  EXPECT_EQ(r.offset_camera.find("0.00"), std::string::npos);
  EXPECT_EQ(r.fix_age, "last fix 2.5 s ago (at 00:04)");

  m.robot_lost = true;  // the mission declared it lost
  m.track.back().detected = true;
  r = track_readout(m);
  EXPECT_FALSE(r.fix);
  EXPECT_EQ(r.status, "ROBOT LOST");
  EXPECT_EQ(r.range, "Range --");

  m = MissionModel{};
  m.track.push_back(TrackSampleRecord{});  // never detected
  EXPECT_EQ(track_readout(m).fix_age, "no fix yet");
}

}  // namespace nadir::ui
