// The event hash chain: it verifies, and it reports the first broken link
// when a row is altered, removed, re-hashed or cut off the end.
#include <gtest/gtest.h>

#include "db/archive_chain.h"
#include "db/archive_reader.h"
#include "db/event_chain.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::RawDb;
using test::TempDir;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Two missions with interleaved events; returns the archive path.
std::string make_archive(const TempDir& dir) {
  const std::string path = dir.file("chain.db");
  auto store = SqliteMissionStore::open(path);
  EXPECT_TRUE(store.ok());
  auto a = (*store)->begin_mission(test::sample_info("a"));
  auto b = (*store)->begin_mission(test::sample_info("b"));
  for (int i = 0; i < 10; ++i) {
    (*store)->record_event(
        *a, test::sample_event(i, EventKind::Note, "Track", "a" + std::to_string(i)));
    (*store)->record_event(
        *b, test::sample_event(i, EventKind::Note, "Lower", "b" + std::to_string(i)));
  }
  EXPECT_TRUE((*store)->flush().ok());
  return path;
}

ChainReport verify(const std::string& path) {
  auto reader = ArchiveReader::open(path);
  EXPECT_TRUE(reader.ok());
  auto report = reader->verify_chain();
  EXPECT_TRUE(report.ok()) << report.error().message;
  return *report;
}

TEST(HashChain, CanonicalEncodingIsUnambiguousAndStable) {
  EventHashInput x{kChainGenesisHash, 1, 2, 0.5, "w", "note", "Idle", "ab", "c"};
  EventHashInput y = x;
  y.text = "a";
  y.data_json = "bc";
  EXPECT_NE(event_hash(x), event_hash(y));
  EXPECT_EQ(event_hash(x), event_hash(x));
  EXPECT_EQ(event_hash(x).size(), 64u);
  // The encoding is a documented format: its first bytes are fixed.
  EXPECT_EQ(event_canonical_bytes(x).substr(0, 14), "nadir-event-v1");
  EXPECT_EQ(event_canonical_bytes(x).size(), 14u + 64 + 8 * 3 + 5 * 8 + 1 + 4 + 4 + 2 + 1);
}

TEST(HashChain, VerifiesAnUntouchedArchive) {
  TempDir dir;
  const ChainReport report = verify(make_archive(dir));
  EXPECT_TRUE(report.ok());
  EXPECT_EQ(report.missions_checked, 2);
  EXPECT_EQ(report.events_checked, 20);
}

TEST(HashChain, DetectsAnAlteredRow) {
  TempDir dir;
  const std::string path = make_archive(dir);
  std::int64_t id = 0;
  {
    RawDb raw(path);
    id = raw.integer("SELECT id FROM events WHERE text = 'a4'");
    ASSERT_EQ(raw.exec("UPDATE events SET text = 'a4 (edited)' WHERE id = " + std::to_string(id)),
              "");
  }
  const ChainReport report = verify(path);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.first_break->mission_id, 1);
  EXPECT_EQ(report.first_break->event_id, id);
  EXPECT_TRUE(contains(report.first_break->problem, "altered")) << report.first_break->problem;
}

TEST(HashChain, DetectsARehashedRowAtTheNextLink) {
  TempDir dir;
  const std::string path = make_archive(dir);
  RawDb raw(path);
  // The forger recomputes the edited row's own hash; the next row's
  // prev_hash still points at the original.
  const std::int64_t id = raw.integer("SELECT id FROM events WHERE text = 'b2'");
  const std::string prev =
      raw.text("SELECT prev_hash FROM events WHERE id = " + std::to_string(id));
  const std::int64_t seq = raw.integer("SELECT seq FROM events WHERE id = " + std::to_string(id));
  const std::string wall =
      raw.text("SELECT wall_time_utc FROM events WHERE id = " + std::to_string(id));
  const std::string data =
      raw.text("SELECT data_json FROM events WHERE id = " + std::to_string(id));
  // Schema 3's link of the row (archive_chain.h), unkeyed.
  LinkEncoder link = record_link("events", prev, 2, seq);
  link.add(2.0);
  link.add_text(wall);
  link.add_text("note");
  link.add_text("Lower");
  link.add_text("b2 forged");
  link.add_text(data);
  const std::string forged = ChainTagger().tag(link.bytes());
  ASSERT_EQ(raw.exec("UPDATE events SET text = 'b2 forged', hash = '" + forged +
                     "' WHERE id = " + std::to_string(id)),
            "");
  const ChainReport report = verify(path);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.first_break->mission_id, 2);
  EXPECT_EQ(report.first_break->event_id, raw.integer("SELECT id FROM events WHERE text = 'b3'"));
  EXPECT_TRUE(contains(report.first_break->problem, "removed or inserted"))
      << report.first_break->problem;
}

TEST(HashChain, DetectsRemovedRows) {
  TempDir dir;
  const std::string path = make_archive(dir);
  {
    RawDb raw(path);
    ASSERT_EQ(raw.exec("DELETE FROM events WHERE text = 'a6'"), "");
  }
  ChainReport report = verify(path);
  ASSERT_FALSE(report.ok());
  EXPECT_TRUE(contains(report.first_break->problem, "removed")) << report.first_break->problem;

  TempDir dir2;
  const std::string path2 = make_archive(dir2);
  {
    RawDb raw(path2);
    ASSERT_EQ(raw.exec("DELETE FROM events WHERE text = 'b9'"), "");  // the last one
  }
  report = verify(path2);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.first_break->mission_id, 2);
  EXPECT_TRUE(contains(report.first_break->problem, "chain head")) << report.first_break->problem;
}

TEST(HashChain, VerifiesOneMissionOrRefusesAnUnknownOne) {
  TempDir dir;
  const std::string path = make_archive(dir);
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok());
  auto one = reader->verify_chain(2);
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->missions_checked, 1);
  EXPECT_EQ(one->events_checked, 10);
  auto unknown = reader->verify_chain(9);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().message, "mission 9 not found in " + path);
}

}  // namespace
}  // namespace nadir
