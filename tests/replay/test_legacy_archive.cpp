// An archive written by the previous schema (version 2, before typed events:
// tests/data/archive_schema_v2.db, a whole simulated mission recorded by that
// build) still opens in replay, read as it is and after the migration a
// recorder makes.
#include <gtest/gtest.h>

#include <filesystem>

#include "db/archive_reader.h"
#include "db/archive_schema.h"
#include "db/mission_loader.h"
#include "db/sqlite_mission_store.h"
#include "replay/replay_timeline.h"
#include "tests/db/db_test_support.h"
#include "tests/replay/model_diff.h"

namespace nadir {
namespace {

// A copy: opening a WAL archive creates files beside it.
std::string copy_of_legacy_archive(const test::TempDir& dir) {
  const std::string path = dir.file("v2.db");
  std::filesystem::copy_file(std::string(NADIR_SOURCE_DIR) + "/tests/data/archive_schema_v2.db",
                             path);
  return path;
}

RecordedMission load(const std::string& path) {
  auto reader = ArchiveReader::open(path);
  EXPECT_TRUE(reader.ok()) << reader.error().message;
  auto m = load_recorded_mission(*reader, 1);
  EXPECT_TRUE(m.ok()) << m.error().message;
  return std::move(m).value();
}

void expect_the_recorded_mission(const ReplayTimeline& timeline) {
  EXPECT_TRUE(timeline.problems().empty()) << timeline.problems().front();
  std::vector<MissionState> states;
  for (const StateBand& b : timeline.state_bands()) states.push_back(b.state);
  EXPECT_EQ(states, (std::vector<MissionState>{MissionState::Idle, MissionState::Capture1,
                                               MissionState::Rotate, MissionState::Capture2,
                                               MissionState::ChooseSite, MissionState::Lower,
                                               MissionState::Track, MissionState::Done}));
  // The busy text and the rotation target, implicit in the old rows.
  EXPECT_EQ(timeline.model_at(0.05).busy, "Capturing stereo pair 1 and analysing it");
  EXPECT_DOUBLE_EQ(timeline.model_at(1.0).rotation_target_yaw_deg, 45);

  const MissionModel end = timeline.model_at(timeline.duration_s());
  EXPECT_EQ(end.state, MissionState::Done);
  EXPECT_EQ(end.operator_name, "operator");
  ASSERT_TRUE(end.capture(1) && end.capture(2));
  EXPECT_NEAR(end.capture(1)->capture.reference_camera_right_m, -0.12, 1e-12);
  ASSERT_TRUE(end.cable_views);
  EXPECT_NEAR(end.measured_rotation_deg, -45, 0.5);
  EXPECT_EQ(end.site.row, 8);
  EXPECT_EQ(end.site.col, 23);
  EXPECT_TRUE(end.site.recommended);
  EXPECT_TRUE(end.site.inside_largest_region);
  EXPECT_TRUE(end.recommended_site.found);
  EXPECT_EQ(end.track.size(), 24u);
  ASSERT_EQ(end.alarms.all().size(), 10u);
  EXPECT_EQ(end.alarms.find(4)->count, 2) << "a repeat counts up";
  EXPECT_TRUE(end.alarms.unacknowledged().empty());
  EXPECT_EQ(end.alarms.find(1)->acknowledged_by, "operator");

  // At Track the vehicle is where the last capture saw it, robot down.
  const MissionModel track = timeline.model_at(15);
  EXPECT_EQ(track.state, MissionState::Track);
  EXPECT_TRUE(track.vehicle.robot_on_ground);
  EXPECT_DOUBLE_EQ(track.vehicle.pose.yaw_deg, end.capture(2)->capture.pose.yaw_deg);
}

TEST(LegacyArchive, SchemaTwoReplaysAsItIs) {
  test::TempDir dir;
  const std::string path = copy_of_legacy_archive(dir);
  expect_the_recorded_mission(ReplayTimeline(load(path)));
  test::RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), 2) << "a reader never migrates";
}

TEST(LegacyArchive, MigratedBySchemaThreeItReplaysTheSame) {
  test::TempDir dir;
  const std::string path = copy_of_legacy_archive(dir);
  const ReplayTimeline before(load(path));
  {
    auto store = SqliteMissionStore::open(path);  // a recorder migrates
    ASSERT_TRUE(store.ok()) << store.error().message;
  }
  test::RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), kArchiveSchemaVersion);
  EXPECT_EQ(raw.text("SELECT reference_camera_right_m FROM captures LIMIT 1"), "-0.12");
  const ReplayTimeline after(load(path));
  expect_the_recorded_mission(after);
  ASSERT_EQ(before.mission().events.size(), after.mission().events.size());
  for (double t = 0; t <= before.duration_s(); t += 0.5)
    ASSERT_EQ(test::model_difference(before.model_at(t), after.model_at(t)), "") << "t = " << t;
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok());
  auto chain = reader->verify_chain();
  ASSERT_TRUE(chain.ok());
  EXPECT_TRUE(chain->ok()) << chain->first_break->problem;
}

// Migrating chains every table as it stands, so an edit made under schema 2
// would be sealed in: the recorder checks the old chain first and refuses,
// naming the row, and the file stays at schema 2 for `verify` to show.
TEST(LegacyArchive, AnEditedSchemaTwoArchiveIsNotMigrated) {
  test::TempDir dir;
  const std::string path = copy_of_legacy_archive(dir);
  {
    test::RawDb raw(path);
    ASSERT_EQ(raw.exec("UPDATE events SET text = 'edited' WHERE id = 5"), "");
  }
  auto store = SqliteMissionStore::open(path);
  ASSERT_FALSE(store.ok());
  EXPECT_NE(
      store.error().message.find("its schema 2 chain is broken in mission 1 at events row id 5"),
      std::string::npos)
      << store.error().message;
  EXPECT_NE(store.error().message.find("not migrated"), std::string::npos);
  test::RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), 2);
  EXPECT_EQ(raw.text("SELECT text FROM events WHERE id = 5"), "edited");
  auto chain = ArchiveReader::open(path)->verify_chain();
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  ASSERT_FALSE(chain->ok());
  EXPECT_EQ(chain->first_break->event_id, 5);
}

}  // namespace
}  // namespace nadir
