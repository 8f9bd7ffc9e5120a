// Tamper evidence over the whole archive (schema 3): an edit to any row of
// any table, a blob byte, a deleted mission or tail, a recomputed chain
// without the key, and page damage are each caught, naming the mission and
// the row.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "db/archive_chain.h"
#include "db/archive_reader.h"
#include "db/sqlite_connection.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::RawDb;
using test::TempDir;

const std::string kKey = "a secret of 24 bytes....";

TelemetryRecord sample_telemetry(double t_s) {
  TelemetryRecord t;
  t.t_s = t_s;
  t.pose = {1.0 + t_s, 2.0, 3.0, 45.0, 0.5, -0.5, 1.25};
  t.mode = "GUIDED";
  t.link_ok = t.guided = t.armed = true;
  t.message_rate_hz = 10;
  return t;
}

// Three missions with a row in every table; 1 and 2 ended, 3 in progress.
std::string make_archive(const TempDir& dir, const std::string& key = {}) {
  const std::string path = dir.file("t.db");
  SqliteStoreOptions options;
  options.key = key;
  auto store = SqliteMissionStore::open(path, options);
  EXPECT_TRUE(store.ok()) << store.error().message;
  for (int m = 1; m <= 3; ++m) {
    auto id = (*store)->begin_mission(test::sample_info("mission " + std::to_string(m)));
    EXPECT_TRUE(id.ok());
    for (int i = 0; i < 4; ++i) {
      (*store)->record_event(*id,
                             test::sample_event(i, EventKind::Note, "Track",
                                                "m" + std::to_string(m) + "e" + std::to_string(i)));
      (*store)->record_telemetry(*id, sample_telemetry(i));
      (*store)->record_track_sample(*id, test::sample_track(i + 0.5));
    }
    (*store)->record_capture(*id, test::sample_capture(1, 10 * m, 3000));
    AnalysisRecord a;
    a.capture_index = 1;
    a.t_s = 1.5;
    a.params_json = "{}";
    a.result_json = "{\"cables\":2}";
    (*store)->record_analysis(*id, a);
    FrameRecord f;
    f.t_s = 2.5;
    f.jpeg = test::random_bytes(500, 7 * m);
    (*store)->record_frame(*id, f);
    if (m < 3) {
      EXPECT_TRUE((*store)->end_mission(*id, "completed", "2026-12-13T03:00:00Z").ok());
    }
  }
  EXPECT_TRUE((*store)->flush().ok());
  return path;
}

ChainReport verify(const std::string& path, const std::string& key = {}) {
  auto reader = ArchiveReader::open(path);
  EXPECT_TRUE(reader.ok()) << reader.error().message;
  auto report = reader->verify_chain(std::nullopt, key);
  EXPECT_TRUE(report.ok()) << report.error().message;
  return report.ok() ? *report : ChainReport{};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(TamperEvidence, AnUntouchedArchiveVerifiesEveryRow) {
  TempDir dir;
  const ChainReport r = verify(make_archive(dir));
  EXPECT_TRUE(r.ok()) << r.first_break->problem;
  EXPECT_EQ(r.missions_checked, 3);
  EXPECT_EQ(r.events_checked, 12);
  EXPECT_EQ(r.rows_checked, 3 * (4 * 3 + 3));
}

struct RowEdit {
  const char* what;
  const char* table;
  const char* sql;  // edits the row of mission 2 that `select_id` picks
  const char* select_id;
};

TEST(TamperEvidence, AnEditToAnyRecordRowNamesTheMissionAndRow) {
  const RowEdit edits[] = {
      {"event text", "events", "UPDATE events SET text = 'edited' WHERE id = ",
       "SELECT id FROM events WHERE mission_id = 2 LIMIT 1 OFFSET 2"},
      {"analysis", "analyses", "UPDATE analyses SET result_json = '{\"cables\":0}' WHERE id = ",
       "SELECT id FROM analyses WHERE mission_id = 2"},
      {"track sample", "track_samples", "UPDATE track_samples SET range_m = 1.0 WHERE id = ",
       "SELECT id FROM track_samples WHERE mission_id = 2 LIMIT 1 OFFSET 1"},
      {"track heading", "track_samples", "UPDATE track_samples SET heading_deg = 99 WHERE id = ",
       "SELECT id FROM track_samples WHERE mission_id = 2 AND heading_deg IS NOT NULL LIMIT 1"},
      {"track heading added", "track_samples",
       "UPDATE track_samples SET heading_deg = 5 WHERE id = ",
       "SELECT id FROM track_samples WHERE mission_id = 2 AND heading_deg IS NULL LIMIT 1"},
      {"track heading removed", "track_samples",
       "UPDATE track_samples SET heading_deg = NULL WHERE id = ",
       "SELECT id FROM track_samples WHERE mission_id = 2 AND heading_deg IS NOT NULL LIMIT 1"},
      {"telemetry", "telemetry", "UPDATE telemetry SET altitude_m = 30 WHERE id = ",
       "SELECT id FROM telemetry WHERE mission_id = 2 LIMIT 1"},
      {"capture pose", "captures", "UPDATE captures SET yaw_deg = 0 WHERE id = ",
       "SELECT id FROM captures WHERE mission_id = 2"},
      {"frame", "frames", "UPDATE frames SET jpeg = X'FFD8FFD9' WHERE id = ",
       "SELECT id FROM frames WHERE mission_id = 2"},
  };
  for (const RowEdit& e : edits) {
    SCOPED_TRACE(e.what);
    TempDir dir;
    const std::string path = make_archive(dir);
    std::int64_t id = 0;
    {
      RawDb raw(path);
      id = raw.integer(e.select_id);
      ASSERT_GT(id, 0);
      ASSERT_EQ(raw.exec(e.sql + std::to_string(id)), "");
    }
    const ChainReport r = verify(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.first_break->mission_id, 2);
    EXPECT_EQ(r.first_break->table, e.table);
    EXPECT_EQ(r.first_break->event_id, id);
    EXPECT_TRUE(contains(r.first_break->problem, "altered")) << r.first_break->problem;
  }
}

TEST(TamperEvidence, OneFlippedByteInACaptureBlobIsCaught) {
  TempDir dir;
  const std::string path = make_archive(dir);
  std::int64_t id = 0;
  {
    auto db = SqliteConnection::open(path, {false, 5000});
    ASSERT_TRUE(db.ok());
    id = *db->query_int("SELECT id FROM captures WHERE mission_id = 2");
    auto read = db->prepare("SELECT cloud FROM captures WHERE id = ?1");
    ASSERT_TRUE(read.ok());
    read->bind(1, id);
    ASSERT_TRUE(*read->step());
    std::vector<std::uint8_t> cloud = read->column_blob(0);
    read->reset();
    cloud[cloud.size() / 2] ^= 0x01;
    auto write = db->prepare("UPDATE captures SET cloud = ?1 WHERE id = ?2");
    ASSERT_TRUE(write.ok());
    write->bind_blob(1, cloud);
    write->bind(2, id);
    ASSERT_TRUE(write->run().ok());
  }
  const ChainReport r = verify(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.first_break->mission_id, 2);
  EXPECT_EQ(r.first_break->table, "captures");
  EXPECT_EQ(r.first_break->event_id, id);
}

TEST(TamperEvidence, AnEditToTheMissionRowIsCaught) {
  const char* edits[] = {
      "UPDATE missions SET outcome = 'aborted' WHERE id = 1",
      "UPDATE missions SET ended_utc = '2026-12-14T00:00:00Z' WHERE id = 1",
      "UPDATE missions SET operator = 'someone else' WHERE id = 1",
      "UPDATE missions SET config_json = '{}' WHERE id = 1",
      "UPDATE missions SET name = 'renamed' WHERE id = 1",
  };
  for (const char* sql : edits) {
    SCOPED_TRACE(sql);
    TempDir dir;
    const std::string path = make_archive(dir);
    {
      RawDb raw(path);
      ASSERT_EQ(raw.exec(sql), "");
    }
    const ChainReport r = verify(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.first_break->mission_id, 1);
    EXPECT_EQ(r.first_break->table, "missions");
  }
}

TEST(TamperEvidence, DeletingAWholeMissionIsCaught) {
  const std::string delete_mission =
      "DELETE FROM events WHERE mission_id = %; DELETE FROM captures WHERE mission_id = %;"
      "DELETE FROM analyses WHERE mission_id = %; DELETE FROM track_samples WHERE mission_id = %;"
      "DELETE FROM telemetry WHERE mission_id = %; DELETE FROM frames WHERE mission_id = %;"
      "DELETE FROM missions WHERE id = %;";
  const auto for_mission = [&](int id) {
    std::string sql = delete_mission;
    for (std::size_t at; (at = sql.find('%')) != std::string::npos;)
      sql.replace(at, 1, std::to_string(id));
    return sql;
  };
  {
    TempDir dir;  // a mission in the middle: the next one's genesis breaks
    const std::string path = make_archive(dir);
    {
      RawDb raw(path);
      ASSERT_EQ(raw.exec(for_mission(2)), "");
    }
    const ChainReport r = verify(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.first_break->mission_id, 3);
    EXPECT_TRUE(contains(r.first_break->problem, "missions 2..2 are missing"))
        << r.first_break->problem;
  }
  {
    TempDir dir;  // the last one: the archive's seal breaks
    const std::string path = make_archive(dir);
    {
      RawDb raw(path);
      ASSERT_EQ(raw.exec(for_mission(3)), "");
    }
    const ChainReport r = verify(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.first_break->table, "archive_chain");
    EXPECT_TRUE(contains(r.first_break->problem, "counts 3 missions, the file holds 2"))
        << r.first_break->problem;
  }
}

TEST(TamperEvidence, CuttingATailAndCopyingTheLastHashIsCaught) {
  TempDir dir;
  const std::string path = make_archive(dir);
  {
    RawDb raw(path);
    // Cut mission 3's last two rows (its frame and analysis), then point
    // its head at the last remaining row, as a careful forger would.
    const std::int64_t keep_seq = raw.integer("SELECT seq FROM captures WHERE mission_id = 3");
    const std::string keep_hash = raw.text("SELECT hash FROM captures WHERE mission_id = 3");
    ASSERT_EQ(
        raw.exec("DELETE FROM analyses WHERE mission_id = 3 AND seq > " + std::to_string(keep_seq) +
                 "; DELETE FROM frames WHERE mission_id = 3 AND seq > " + std::to_string(keep_seq) +
                 "; UPDATE missions SET chain_tip = '" + keep_hash + "', last_hash = '" +
                 keep_hash + "', chain_length = chain_length - 2 WHERE id = 3"),
        "");
  }
  const ChainReport r = verify(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.first_break->mission_id, 3);
  EXPECT_TRUE(contains(r.first_break->problem, "chain head")) << r.first_break->problem;
}

// A forger who edits a row and recomputes the whole chain: without a key
// nothing can tell (the chain is then a checksum); with one, the forger
// needs the key.
TEST(TamperEvidence, ARecomputedChainPassesOnlyWithoutAKey) {
  const auto forge = [](const std::string& path, const ChainTagger& forger) {
    auto db = SqliteConnection::open(path, {false, 5000});
    ASSERT_TRUE(db.ok());
    const std::string key_id = *db->query_text("SELECT key_id FROM archive_chain");
    ASSERT_TRUE(db->exec("UPDATE missions SET operator = 'forger' WHERE id = 2").ok());
    ASSERT_TRUE(rechain_archive(*db, forger).ok());
    // Keep the archive's key id, so the key check does not give it away.
    ASSERT_TRUE(db->exec("UPDATE archive_chain SET key_id = '" + key_id + "'").ok());
  };
  {
    TempDir dir;
    const std::string path = make_archive(dir);
    forge(path, ChainTagger());
    EXPECT_TRUE(verify(path).ok()) << "an unkeyed chain is only a checksum";
  }
  {
    TempDir dir;
    const std::string path = make_archive(dir, kKey);
    EXPECT_TRUE(verify(path, kKey).ok());
    forge(path, ChainTagger("the forger's own key!!"));
    const ChainReport r = verify(path, kKey);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.first_break->mission_id, 1);  // every link differs from the first
    forge(path, ChainTagger());
    EXPECT_FALSE(verify(path, kKey).ok());
  }
}

TEST(TamperEvidence, AKeyedArchiveNeedsItsKey) {
  TempDir dir;
  const std::string path = make_archive(dir, kKey);
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok());
  auto without = reader->verify_chain();
  ASSERT_FALSE(without.ok());
  EXPECT_TRUE(contains(without.error().message, "keyed; pass its key file"));
  auto wrong = reader->verify_chain(std::nullopt, "another key of 16+ bytes");
  ASSERT_FALSE(wrong.ok());
  EXPECT_TRUE(contains(wrong.error().message, "does not match"));
  // The recorder too.
  auto recorder = SqliteMissionStore::open(path);
  ASSERT_FALSE(recorder.ok());
  EXPECT_TRUE(contains(recorder.error().message, "keyed")) << recorder.error().message;
  SqliteStoreOptions options;
  options.key = kKey;
  auto keyed = SqliteMissionStore::open(path, options);
  ASSERT_TRUE(keyed.ok()) << keyed.error().message;
  auto id = (*keyed)->begin_mission(test::sample_info("four"));
  ASSERT_TRUE(id.ok());
  (*keyed)->record_event(*id, test::sample_event(0, EventKind::Note, "Idle", "more"));
  ASSERT_TRUE((*keyed)->flush().ok());
  keyed->reset();
  EXPECT_TRUE(verify(path, kKey).ok());
}

TEST(TamperEvidence, PageDamageIsReportedByIntegrityCheck) {
  TempDir dir;
  const std::string path = make_archive(dir);
  std::int64_t page = 0, page_size = 0;
  {
    RawDb raw(path);
    page = raw.integer("SELECT pageno FROM dbstat WHERE name = 'telemetry_by_mission' LIMIT 1");
    page_size = raw.integer("PRAGMA page_size");
  }
  ASSERT_GT(page, 1);
  std::string bytes = test::read_bytes(path);
  const std::size_t at = static_cast<std::size_t>((page - 1) * page_size);
  ASSERT_LT(at + 200, bytes.size());
  for (std::size_t i = at + 8; i < at + 200; ++i) bytes[i] = '\x5a';  // past the page header
  test::write_bytes(path, bytes);
  const ChainReport r = verify(path);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.first_break->problem, "integrity_check")) << r.first_break->problem;
}

// Schema 4 added track_samples.heading_deg. A schema 3 file (no such
// column, rows hashed without it) verifies as it is, and again once a
// recorder has migrated it; rows recorded after carry their heading.
TEST(TamperEvidence, ASchemaThreeFileVerifiesBeforeAndAfterTheHeadingColumn) {
  TempDir dir;
  const std::string path = dir.file("v3.db");
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok());
    auto id = (*store)->begin_mission(test::sample_info("before schema 4"));
    ASSERT_TRUE(id.ok());
    for (int i = 0; i < 3; ++i) {
      TrackSampleRecord s = test::sample_track(i + 0.5);
      s.heading_deg = std::numeric_limits<double>::quiet_NaN();  // schema 3 had none
      (*store)->record_track_sample(*id, s);
    }
    ASSERT_TRUE((*store)->end_mission(*id, "completed", "2026-12-13T03:00:00Z").ok());
  }
  {
    RawDb raw(path);
    ASSERT_EQ(raw.exec("ALTER TABLE track_samples DROP COLUMN heading_deg"), "");
    ASSERT_EQ(raw.exec("PRAGMA user_version = 3"), "");
  }
  EXPECT_TRUE(verify(path).ok()) << "read as schema 3";
  {
    auto store = SqliteMissionStore::open(path);  // migrates to schema 4
    ASSERT_TRUE(store.ok()) << store.error().message;
    auto id = (*store)->begin_mission(test::sample_info("after"));
    ASSERT_TRUE(id.ok());
    TrackSampleRecord s = test::sample_track(0.1);
    s.heading_deg = 123.5;
    (*store)->record_track_sample(*id, s);
    ASSERT_TRUE((*store)->flush().ok());
  }
  const ChainReport r = verify(path);
  EXPECT_TRUE(r.ok()) << r.first_break->problem;
  EXPECT_EQ(r.missions_checked, 2);
  RawDb raw(path);
  EXPECT_EQ(raw.integer("PRAGMA user_version"), 4);
  EXPECT_EQ(raw.integer("SELECT COUNT(*) FROM track_samples WHERE heading_deg IS NULL"), 3);
  EXPECT_EQ(raw.text("SELECT heading_deg FROM track_samples WHERE mission_id = 2"), "123.5");
}

}  // namespace
}  // namespace nadir
