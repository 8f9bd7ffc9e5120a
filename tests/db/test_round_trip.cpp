// Every record type goes into the archive and comes back exactly (blobs byte
// for byte, doubles bit for bit), in order, with the mission's summary.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "db/archive_reader.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::TempDir;

TEST(ArchiveRoundTrip, EveryRecordTypeComesBackExactly) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  MissionInfo info = test::sample_info();
  info.seed = std::numeric_limits<std::uint64_t>::max();
  std::vector<EventRecord> events = {
      test::sample_event(0.0, EventKind::Transition, "Capture1", "Capturing the terrain"),
      test::sample_event(1.5, EventKind::Alarm, "Capture2", "Hidden cable near cell (4, 7) ⚠"),
      test::sample_event(2.0, EventKind::Acknowledge, "Capture2", "Acknowledged by Ana"),
      test::sample_event(2.5, EventKind::Decision, "ChooseSite", "Site (3, 9) accepted"),
      test::sample_event(3.0, EventKind::Override, "ChooseSite", "Override: tether check"),
      test::sample_event(3.5, EventKind::Note, "Lower", std::string("nul\0byte", 8)),
      test::sample_event(4.0, EventKind::Transition, "Track", "Tracking the robot"),
      test::sample_event(9.75, EventKind::Alarm, "Track", "Track lost"),
  };
  events[1].data_json = R"({"severity":"warning","repeats":3})";
  const CaptureRecord capture1 = test::sample_capture(1, 11, 200000);
  CaptureRecord capture2 = test::sample_capture(2, 22, 1000);
  capture2.right_png.clear();  // empty blobs stay empty (not NULL)
  AnalysisRecord analysis;
  analysis.capture_index = 1;
  analysis.t_s = 0.1 + 0.2;  // not representable exactly: must round-trip bit for bit
  analysis.params_json = R"({"grid":30})";
  analysis.result_json = R"({"cells":[[1,2],[3,4]],"site":{"row":3,"col":9}})";

  std::int64_t id = 0;
  std::vector<std::uint64_t> seqs;
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok()) << store.error().message;
    auto begun = (*store)->begin_mission(info);
    ASSERT_TRUE(begun.ok()) << begun.error().message;
    id = *begun;
    seqs.push_back((*store)->record_event(id, events[0]));
    seqs.push_back((*store)->record_capture(id, capture1));
    seqs.push_back((*store)->record_analysis(id, analysis));
    for (std::size_t i = 1; i < events.size(); ++i) {
      seqs.push_back((*store)->record_event(id, events[i]));
      if (i == 3) seqs.push_back((*store)->record_capture(id, capture2));
    }
    for (int i = 0; i < 5; ++i)
      seqs.push_back((*store)->record_track_sample(id, test::sample_track(5.0 + i)));
    for (std::size_t i = 1; i < seqs.size(); ++i) EXPECT_EQ(seqs[i], seqs[i - 1] + 1);
    ASSERT_TRUE((*store)->flush().ok());
    EXPECT_EQ((*store)->durable_sequence(), seqs.back());
    EXPECT_EQ((*store)->last_error(), "");
  }

  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto m = reader->load_mission(id);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->info.name, info.name);
  EXPECT_EQ(m->info.operator_name, info.operator_name);
  EXPECT_EQ(m->info.scene, info.scene);
  EXPECT_EQ(m->info.seed, info.seed);
  EXPECT_EQ(m->info.config_json, info.config_json);
  EXPECT_EQ(m->info.wall_time_utc, info.wall_time_utc);
  EXPECT_EQ(m->outcome, "in progress");
  EXPECT_EQ(m->last_state, "Track");

  ASSERT_EQ(m->events.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventRecord& got = m->events[i].event;
    EXPECT_EQ(got.t_s, events[i].t_s);
    EXPECT_EQ(got.wall_time_utc, events[i].wall_time_utc);
    EXPECT_EQ(got.kind, events[i].kind);
    EXPECT_EQ(got.state, events[i].state);
    EXPECT_EQ(got.text, events[i].text);
    EXPECT_EQ(got.data_json, events[i].data_json);
    if (i > 0) {
      EXPECT_GT(m->events[i].seq, m->events[i - 1].seq);
    }
  }

  ASSERT_EQ(m->captures.size(), 2u);
  const CaptureRecord* expected[] = {&capture1, &capture2};
  for (int i = 0; i < 2; ++i) {
    const CaptureRecord& got = m->captures[i];
    EXPECT_EQ(got.capture_index, expected[i]->capture_index);
    EXPECT_EQ(got.t_s, expected[i]->t_s);
    EXPECT_EQ(got.wall_time_utc, expected[i]->wall_time_utc);
    EXPECT_EQ(got.pose.east_m, expected[i]->pose.east_m);
    EXPECT_EQ(got.pose.north_m, expected[i]->pose.north_m);
    EXPECT_EQ(got.pose.altitude_m, expected[i]->pose.altitude_m);
    EXPECT_EQ(got.pose.yaw_deg, expected[i]->pose.yaw_deg);
    EXPECT_EQ(got.pose.roll_deg, expected[i]->pose.roll_deg);
    EXPECT_EQ(got.pose.pitch_deg, expected[i]->pose.pitch_deg);
    EXPECT_EQ(got.pose.tether_m, expected[i]->pose.tether_m);
    EXPECT_EQ(got.left_png, expected[i]->left_png);
    EXPECT_EQ(got.right_png, expected[i]->right_png);
    EXPECT_EQ(got.cloud_blob, expected[i]->cloud_blob);
  }
  EXPECT_EQ(m->capture_seqs, (std::vector<std::uint64_t>{seqs[1], seqs[6]}));

  ASSERT_EQ(m->analyses.size(), 1u);
  EXPECT_EQ(m->analyses[0].capture_index, 1);
  EXPECT_EQ(m->analyses[0].t_s, analysis.t_s);
  EXPECT_EQ(m->analyses[0].params_json, analysis.params_json);
  EXPECT_EQ(m->analyses[0].result_json, analysis.result_json);

  ASSERT_EQ(m->track_samples.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const TrackSampleRecord want = test::sample_track(5.0 + i);
    const TrackSampleRecord& got = m->track_samples[i];
    EXPECT_EQ(got.t_s, want.t_s);
    EXPECT_EQ(got.detected, want.detected);
    EXPECT_EQ(got.range_m, want.range_m);
    EXPECT_EQ(got.offset_x_m, want.offset_x_m);
    EXPECT_EQ(got.offset_y_m, want.offset_y_m);
    EXPECT_EQ(got.north_m, want.north_m);
    EXPECT_EQ(got.east_m, want.east_m);
    EXPECT_EQ(got.cell_row, want.cell_row);
    EXPECT_EQ(got.cell_col, want.cell_col);
    EXPECT_EQ(got.command_north_m, want.command_north_m);
    EXPECT_EQ(got.command_east_m, want.command_east_m);
    if (std::isnan(want.heading_deg))
      EXPECT_TRUE(std::isnan(got.heading_deg));
    else
      EXPECT_EQ(got.heading_deg, want.heading_deg);
  }

  auto light = reader->load_mission(id, /*with_blobs=*/false);
  ASSERT_TRUE(light.ok());
  ASSERT_EQ(light->captures.size(), 2u);
  EXPECT_TRUE(light->captures[0].left_png.empty());
  EXPECT_EQ(light->captures[0].pose.altitude_m, capture1.pose.altitude_m);

  auto missing = reader->load_mission(7);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "mission 7 not found in " + path);
}

TEST(ArchiveRoundTrip, ListsMissionsWithOutcomeDurationAndWarnings) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok()) << store.error().message;
    auto& s = **store;
    auto a = s.begin_mission(test::sample_info("first"));
    auto b = s.begin_mission(test::sample_info("second"));
    ASSERT_TRUE(a.ok() && b.ok());
    s.record_event(*a, test::sample_event(0, EventKind::Transition, "Capture1", "go"));
    s.record_event(*a, test::sample_event(3, EventKind::Alarm, "Capture2", "cable"));
    s.record_event(*a, test::sample_event(4, EventKind::Alarm, "Capture2", "cable again"));
    s.record_event(*a, test::sample_event(5, EventKind::Transition, "Done", "done"));
    s.record_track_sample(*a, test::sample_track(12.5));
    s.record_event(*b, test::sample_event(1, EventKind::Transition, "Rotate", "turning"));
    ASSERT_TRUE(s.flush().ok());
    ASSERT_TRUE(s.end_mission(*a, "completed", "2026-12-13T03:00:00.000Z").ok());

    auto again = s.end_mission(*a, "aborted", "x");
    ASSERT_FALSE(again.ok());
    EXPECT_EQ(again.error().message, path + ": mission 1 already ended (completed)");
    auto unknown = s.end_mission(42, "aborted", "x");
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error().message, "mission 42 not found in " + path);
    EXPECT_FALSE(s.end_mission(*b, "exploded", "x").ok());

    // A record for a mission that does not exist is refused, not queued.
    EXPECT_EQ(s.record_event(42, test::sample_event(0, EventKind::Note, "Idle", "?")), 0u);
    EXPECT_NE(s.last_error().find("mission 42 does not exist"), std::string::npos);
  }
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto list = reader->list_missions();
  ASSERT_TRUE(list.ok()) << list.error().message;
  ASSERT_EQ(list->size(), 2u);
  const MissionSummary& a = (*list)[0];
  EXPECT_EQ(a.name, "first");
  EXPECT_EQ(a.operator_name, "Ana Pérez");
  EXPECT_EQ(a.scene, "cables_valley");
  EXPECT_EQ(a.started_utc, "2026-12-13T02:21:47.123Z");
  EXPECT_EQ(a.ended_utc, "2026-12-13T03:00:00.000Z");
  EXPECT_EQ(a.outcome, "completed");
  EXPECT_EQ(a.last_state, "Done");
  EXPECT_EQ(a.warning_count, 2);
  EXPECT_DOUBLE_EQ(a.duration_s, 12.5);
  const MissionSummary& b = (*list)[1];
  EXPECT_EQ(b.outcome, "in progress");
  EXPECT_EQ(b.ended_utc, "");
  EXPECT_EQ(b.last_state, "Rotate");
  EXPECT_EQ(b.warning_count, 0);
}

TEST(ArchiveRoundTrip, SequenceNumbersContinueAcrossReopen) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  std::uint64_t last = 0;
  std::int64_t id = 0;
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok());
    id = *(*store)->begin_mission(test::sample_info());
    for (int i = 0; i < 10; ++i)
      last = (*store)->record_event(id, test::sample_event(i, EventKind::Note, "Idle", "n"));
  }  // the destructor flushes
  auto store = SqliteMissionStore::open(path);
  ASSERT_TRUE(store.ok());
  EXPECT_EQ((*store)->durable_sequence(), last);
  EXPECT_EQ((*store)->record_event(id, test::sample_event(11, EventKind::Note, "Idle", "n")),
            last + 1);
  ASSERT_TRUE((*store)->flush().ok());
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok());
  auto chain = reader->verify_chain(id);  // the chain continues across the reopen
  ASSERT_TRUE(chain.ok());
  EXPECT_TRUE(chain->ok());
  EXPECT_EQ(chain->events_checked, 11);
}

}  // namespace
}  // namespace nadir
