// Schema creation, the v1 -> v2 migration from a real v1 file, and the
// refusals: missing, non-SQLite, foreign and newer files, left untouched.
#include <gtest/gtest.h>

#include "db/archive_reader.h"
#include "db/archive_schema.h"
#include "db/sqlite_connection.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::RawDb;
using test::TempDir;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ArchiveSchema, NewArchiveHasCurrentVersionWalAndForeignKeys) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok()) << store.error().message;
    RawDb raw(path);
    EXPECT_EQ(raw.integer("PRAGMA user_version"), kArchiveSchemaVersion);
    EXPECT_EQ(raw.integer("PRAGMA application_id"), 0x4E414452);
    EXPECT_EQ(raw.text("PRAGMA journal_mode"), "wal");
    for (const char* table : {"missions", "events", "captures", "analyses", "track_samples"})
      EXPECT_EQ(raw.integer(std::string("SELECT COUNT(*) FROM sqlite_master WHERE name = '") +
                            table + "'"),
                1)
          << table;
  }
  // foreign_keys is per connection: prove the store's own connection has it
  // on. A mission row removed behind its back makes the insert fail (kept
  // queued and reported), instead of leaving an orphan event.
  SqliteStoreOptions options;
  options.shutdown_timeout_s = 0.2;
  options.retry_max_s = 0.05;
  auto store = SqliteMissionStore::open(path, options);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto id = (*store)->begin_mission(test::sample_info());
  ASSERT_TRUE(id.ok()) << id.error().message;
  RawDb raw(path);
  ASSERT_EQ(raw.exec("DELETE FROM missions WHERE id = " + std::to_string(*id)), "");
  const auto seq =
      (*store)->record_event(*id, test::sample_event(0, EventKind::Note, "Idle", "orphan"));
  EXPECT_GT(seq, 0u);
  auto flushed = (*store)->flush_for(0.3);
  EXPECT_FALSE(flushed.ok());
  EXPECT_TRUE(contains((*store)->last_error(), "FOREIGN KEY")) << (*store)->last_error();
  EXPECT_LT((*store)->durable_sequence(), seq);
  EXPECT_EQ(raw.integer("SELECT COUNT(*) FROM events"), 0);
}

TEST(ArchiveSchema, MemoryStoreWorks) {
  auto store = SqliteMissionStore::open(":memory:");
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto id = (*store)->begin_mission(test::sample_info());
  ASSERT_TRUE(id.ok()) << id.error().message;
  const auto seq = (*store)->record_event(*id, test::sample_event(0, EventKind::Note, "Idle", "x"));
  ASSERT_TRUE((*store)->flush().ok());
  EXPECT_EQ((*store)->durable_sequence(), seq);
}

// Version 1 exactly as the first release wrote it (no hash chain).
constexpr const char* kV1Schema = R"sql(
CREATE TABLE missions (id INTEGER PRIMARY KEY, name TEXT NOT NULL, operator TEXT NOT NULL,
  scene TEXT NOT NULL, seed INTEGER NOT NULL, config_json TEXT NOT NULL,
  started_utc TEXT NOT NULL, ended_utc TEXT, outcome TEXT, last_state TEXT NOT NULL DEFAULT '');
CREATE TABLE events (id INTEGER PRIMARY KEY, mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE, t_s REAL NOT NULL, wall_time_utc TEXT NOT NULL,
  kind TEXT NOT NULL, state TEXT NOT NULL, text TEXT NOT NULL, data_json TEXT NOT NULL);
CREATE INDEX events_by_mission ON events(mission_id, seq);
CREATE TABLE captures (id INTEGER PRIMARY KEY, mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE, capture_index INTEGER NOT NULL, t_s REAL NOT NULL,
  wall_time_utc TEXT NOT NULL, x_m REAL NOT NULL, y_m REAL NOT NULL, altitude_m REAL NOT NULL,
  yaw_deg REAL NOT NULL, roll_deg REAL NOT NULL, pitch_deg REAL NOT NULL, tether_m REAL NOT NULL,
  left_png BLOB NOT NULL, right_png BLOB NOT NULL, cloud BLOB NOT NULL);
CREATE INDEX captures_by_mission ON captures(mission_id, seq);
CREATE TABLE analyses (id INTEGER PRIMARY KEY, mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE, capture_index INTEGER NOT NULL, t_s REAL NOT NULL,
  params_json TEXT NOT NULL, result_json TEXT NOT NULL);
CREATE INDEX analyses_by_mission ON analyses(mission_id, seq);
CREATE TABLE track_samples (id INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id), seq INTEGER NOT NULL UNIQUE,
  t_s REAL NOT NULL, detected INTEGER NOT NULL, range_m REAL NOT NULL, offset_x_m REAL NOT NULL,
  offset_y_m REAL NOT NULL, north_m REAL NOT NULL, east_m REAL NOT NULL,
  cell_row INTEGER NOT NULL, cell_col INTEGER NOT NULL, command_north_m REAL NOT NULL,
  command_east_m REAL NOT NULL);
CREATE INDEX track_samples_by_mission ON track_samples(mission_id, seq);
PRAGMA application_id = 1312900178;
PRAGMA user_version = 1;
INSERT INTO missions VALUES (1, 'old survey', 'Bo', 'flat', 7, '{}', '2025-01-01T00:00:00.000Z',
  '2025-01-01T00:10:00.000Z', 'completed', 'Done');
INSERT INTO missions VALUES (2, 'old crash', 'Bo', 'flat', 8, '{}', '2025-01-02T00:00:00.000Z',
  NULL, NULL, 'Rotate');
INSERT INTO events VALUES (1, 1, 1, 0.0, '2025-01-01T00:00:00.000Z', 'transition', 'Capture1',
  'Capturing the terrain', '{}');
INSERT INTO events VALUES (2, 2, 2, 0.0, '2025-01-02T00:00:00.000Z', 'transition', 'Capture1',
  'Capturing', '{}');
INSERT INTO events VALUES (3, 1, 3, 5.5, '2025-01-01T00:00:05.500Z', 'alarm', 'Capture2',
  'Hidden cable', '{"severity":"warning"}');
INSERT INTO events VALUES (4, 1, 4, 9.0, '2025-01-01T00:00:09.000Z', 'transition', 'Done',
  'Mission complete', '{}');
INSERT INTO events VALUES (5, 2, 5, 3.0, '2025-01-02T00:00:03.000Z', 'transition', 'Rotate',
  'Rotating', '{}');
INSERT INTO track_samples VALUES (1, 1, 6, 8.0, 1, 10.5, 0.1, 0.2, 0.3, 0.4, 5, 6, 0.0, 0.0);
)sql";

TEST(ArchiveSchema, MigratesARealVersion1File) {
  TempDir dir;
  const std::string path = dir.file("v1.db");
  {
    RawDb raw(path);
    ASSERT_EQ(raw.exec(kV1Schema), "");
  }
  // A reader cannot migrate (read-only) and says so.
  auto early = ArchiveReader::open(path);
  ASSERT_FALSE(early.ok());
  EXPECT_TRUE(contains(early.error().message, "schema version 1 is older"))
      << early.error().message;

  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok()) << store.error().message;
    EXPECT_EQ((*store)->durable_sequence(), 6u);  // continues after the stored records
    const auto seq =
        (*store)->record_event(2, test::sample_event(4.0, EventKind::Note, "Rotate", "resumed"));
    EXPECT_EQ(seq, 7u);
    ASSERT_TRUE((*store)->flush().ok());
  }
  RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), kArchiveSchemaVersion);
  EXPECT_EQ(raw.integer("SELECT COUNT(*) FROM events WHERE length(hash) = 64"), 6);

  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto chain = reader->verify_chain();
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  EXPECT_TRUE(chain->ok()) << chain->first_break->problem;
  EXPECT_EQ(chain->missions_checked, 2);
  EXPECT_EQ(chain->events_checked, 6);

  auto old = reader->load_mission(1);
  ASSERT_TRUE(old.ok()) << old.error().message;
  EXPECT_EQ(old->info.name, "old survey");
  EXPECT_EQ(old->outcome, "completed");
  ASSERT_EQ(old->events.size(), 3u);
  EXPECT_EQ(old->events[1].event.kind, "alarm");
  EXPECT_EQ(old->events[1].event.data_json, "{\"severity\":\"warning\"}");
  ASSERT_EQ(old->track_samples.size(), 1u);
  EXPECT_DOUBLE_EQ(old->track_samples[0].range_m, 10.5);

  auto crashed = reader->load_mission(2);
  ASSERT_TRUE(crashed.ok()) << crashed.error().message;
  EXPECT_EQ(crashed->outcome, "in progress");
  EXPECT_EQ(crashed->last_state, "Rotate");
  ASSERT_EQ(crashed->events.size(), 3u);
  EXPECT_EQ(crashed->events.back().event.text, "resumed");
}

// A row an older build left half-ended (ended_utc without an outcome): the
// migration seals it by the same rule the verifier checks it by.
TEST(ArchiveSchema, MigratedHalfEndedMissionVerifies) {
  TempDir dir;
  const std::string path = dir.file("v1-half.db");
  {
    RawDb raw(path);
    ASSERT_EQ(raw.exec(kV1Schema), "");
    ASSERT_EQ(raw.exec("INSERT INTO missions VALUES (3, 'half', 'Bo', 'flat', 9, '{}', "
                       "'2025-01-03T00:00:00.000Z', '2025-01-03T00:01:00.000Z', NULL, 'Lower');"
                       "INSERT INTO missions VALUES (4, 'other half', 'Bo', 'flat', 9, '{}', "
                       "'2025-01-04T00:00:00.000Z', NULL, 'aborted', 'Lower');"),
              "");
  }
  ASSERT_TRUE(SqliteMissionStore::open(path).ok());
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto chain = reader->verify_chain();
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  EXPECT_TRUE(chain->ok()) << chain->first_break->problem;
  EXPECT_EQ(chain->missions_checked, 4);
  // ...and an edit of that end still shows.
  RawDb(path).exec("UPDATE missions SET ended_utc = NULL WHERE id = 3");
  auto edited = ArchiveReader::open(path)->verify_chain();
  ASSERT_TRUE(edited.ok()) << edited.error().message;
  ASSERT_FALSE(edited->ok());
  EXPECT_EQ(edited->first_break->mission_id, 3);
}

TEST(ArchiveSchema, RefusesMissingCorruptForeignAndNewerFiles) {
  TempDir dir;
  // Missing.
  auto missing = ArchiveReader::open(dir.file("nope.db"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, dir.file("nope.db") + ": no such archive");
  EXPECT_FALSE(std::filesystem::exists(dir.file("nope.db")));
  auto no_dir = SqliteMissionStore::open(dir.file("no/such/dir/m.db"));
  ASSERT_FALSE(no_dir.ok());
  EXPECT_TRUE(contains(no_dir.error().message, "cannot open")) << no_dir.error().message;

  // Not SQLite at all.
  const std::string junk = dir.file("junk.db");
  std::string junk_bytes(8192, 'x');
  junk_bytes.replace(0, 20, "this is not sqlite..");
  test::write_bytes(junk, junk_bytes);
  for (const auto& message : {ArchiveReader::open(junk).error().message,
                              SqliteMissionStore::open(junk).error().message}) {
    EXPECT_TRUE(contains(message, junk + ": not a SQLite database")) << message;
  }
  EXPECT_EQ(test::read_bytes(junk), junk_bytes);

  // An empty file is an empty database: the reader refuses, no tables.
  const std::string empty = dir.file("empty.db");
  test::write_bytes(empty, "");
  auto empty_reader = ArchiveReader::open(empty);
  ASSERT_FALSE(empty_reader.ok());
  EXPECT_EQ(empty_reader.error().message, empty + ": not a Nadir archive (no 'missions' table)");

  // A foreign SQLite database: refused by both, and not converted to WAL.
  const std::string foreign = dir.file("foreign.db");
  {
    RawDb raw(foreign);
    ASSERT_EQ(raw.exec("CREATE TABLE recipes (id INTEGER PRIMARY KEY, name TEXT);"
                       "INSERT INTO recipes (name) VALUES ('soup');"),
              "");
  }
  const std::string foreign_bytes = test::read_bytes(foreign);
  auto foreign_store = SqliteMissionStore::open(foreign);
  ASSERT_FALSE(foreign_store.ok());
  EXPECT_TRUE(contains(foreign_store.error().message, foreign + ": not a Nadir archive"))
      << foreign_store.error().message;
  auto foreign_reader = ArchiveReader::open(foreign);
  ASSERT_FALSE(foreign_reader.ok());
  EXPECT_TRUE(contains(foreign_reader.error().message, "not a Nadir archive"));
  EXPECT_EQ(test::read_bytes(foreign), foreign_bytes);

  // A newer schema than this build knows.
  const std::string newer = dir.file("newer.db");
  { ASSERT_TRUE(SqliteMissionStore::open(newer).ok()); }
  {
    RawDb raw(newer);
    ASSERT_EQ(raw.exec("PRAGMA user_version = 5"), "");
  }
  auto newer_store = SqliteMissionStore::open(newer);
  ASSERT_FALSE(newer_store.ok());
  EXPECT_TRUE(contains(newer_store.error().message, "schema version 5 is newer than this build"))
      << newer_store.error().message;
  auto newer_reader = ArchiveReader::open(newer);
  ASSERT_FALSE(newer_reader.ok());
  EXPECT_TRUE(contains(newer_reader.error().message, "version 5 is newer"));
  RawDb raw(newer);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), 5);
}

TEST(ArchiveSchema, ReaderNeverWrites) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok());
    auto id = (*store)->begin_mission(test::sample_info());
    ASSERT_TRUE(id.ok());
    (*store)->record_event(*id, test::sample_event(1, EventKind::Transition, "Capture1", "go"));
  }
  const std::string before = test::read_bytes(path);
  {
    auto reader = ArchiveReader::open(path);
    ASSERT_TRUE(reader.ok()) << reader.error().message;
    ASSERT_TRUE(reader->list_missions().ok());
    ASSERT_TRUE(reader->load_mission(1).ok());
    ASSERT_TRUE(reader->verify_chain().ok());
  }
  EXPECT_EQ(test::read_bytes(path), before);

  // The connection the reader uses refuses writes, even PRAGMAs.
  auto ro = SqliteConnection::open(path, {true, 1000});
  ASSERT_TRUE(ro.ok()) << ro.error().message;
  auto insert = ro->exec("UPDATE missions SET name = 'x'");
  ASSERT_FALSE(insert.ok());
  EXPECT_TRUE(contains(insert.error().message, path + ": ")) << insert.error().message;
  EXPECT_FALSE(ro->exec("PRAGMA user_version = 9").ok());
}

}  // namespace
}  // namespace nadir
