// Write failures are honest: a full disk (SQLite's max_page_count caps the
// file, as a full file system would) keeps every queued record, reports the
// error, never reports as durable what is not, and leaves the archive
// readable with the mission still "in progress". An archive in a directory
// nobody may write is still read.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <thread>

#include "db/archive_reader.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::RawDb;
using test::TempDir;

TEST(WriteFailures, AFullDiskLosesNothingAcknowledgedAndSaysSo) {
  TempDir dir;
  const std::string path = dir.file("full.db");
  SqliteStoreOptions options;
  options.max_page_count = 60;  // 240 KiB with 4 KiB pages
  options.retry_max_s = 0.05;
  options.flush_timeout_s = 1;
  options.shutdown_timeout_s = 0.5;
  std::uint64_t durable = 0, last_seq = 0;
  std::int64_t id = 0;
  {
    auto store = SqliteMissionStore::open(path, options);
    ASSERT_TRUE(store.ok()) << store.error().message;
    id = *(*store)->begin_mission(test::sample_info("full"));
    for (int i = 0; i < 20; ++i) {
      last_seq = (*store)->record_event(id, test::sample_event(i, EventKind::Note, "Idle", "e"));
      last_seq = (*store)->record_capture(id, test::sample_capture(1, i, 20000));
      (void)(*store)->flush_for(0.2);
    }
    const Status flushed = (*store)->flush_for(0.5);
    ASSERT_FALSE(flushed.ok()) << "the cap did not fill the file";
    EXPECT_NE(flushed.error().message.find("full"), std::string::npos) << flushed.error().message;
    EXPECT_NE((*store)->last_error().find("full"), std::string::npos) << (*store)->last_error();
    EXPECT_GT((*store)->write_failing_s(), 0.0);
    durable = (*store)->durable_sequence();
    EXPECT_LT(durable, last_seq);
    EXPECT_GT((*store)->queued_records(), 0u) << "nothing queued may be dropped";
    // Ending cannot be stored either: it fails, quickly, and says why.
    const Status ended = (*store)->end_mission(id, "completed", "2026-12-13T03:00:00Z");
    EXPECT_FALSE(ended.ok());
  }
  // Everything acknowledged is there; the mission is honestly in progress;
  // the file is intact and its chain verifies up to what was stored.
  RawDb raw(path);
  EXPECT_EQ(raw.text("PRAGMA integrity_check"), "ok");
  const std::int64_t stored = raw.integer(
      "SELECT COUNT(*) FROM (SELECT seq FROM events UNION ALL SELECT seq FROM captures)");
  EXPECT_EQ(stored, static_cast<std::int64_t>(durable));
  EXPECT_EQ(raw.integer("SELECT MAX(seq) FROM (SELECT seq FROM events UNION ALL SELECT seq FROM "
                        "captures)"),
            static_cast<std::int64_t>(durable));
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto missions = reader->list_missions();
  ASSERT_TRUE(missions.ok());
  EXPECT_EQ(missions->front().outcome, "in progress");
  auto chain = reader->verify_chain();
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  EXPECT_TRUE(chain->ok()) << chain->first_break->problem;
}

TEST(WriteFailures, WritesResumeWhenTheLockIsReleased) {
  TempDir dir;
  const std::string path = dir.file("busy.db");
  SqliteStoreOptions options;
  options.busy_timeout_ms = 50;
  options.retry_max_s = 0.02;
  auto store = SqliteMissionStore::open(path, options);
  ASSERT_TRUE(store.ok());
  const auto id = *(*store)->begin_mission(test::sample_info());
  ASSERT_TRUE((*store)->flush().ok());
  // Another process (not a recorder: sqlite3 from a shell) holds the write lock.
  RawDb other(path);
  ASSERT_EQ(other.exec("BEGIN IMMEDIATE"), "");
  const std::uint64_t seq =
      (*store)->record_event(id, test::sample_event(1, EventKind::Note, "Idle", "waits"));
  EXPECT_FALSE((*store)->flush_for(0.3).ok());
  EXPECT_NE((*store)->last_error().find("locked"), std::string::npos) << (*store)->last_error();
  EXPECT_LT((*store)->durable_sequence(), seq);
  ASSERT_EQ(other.exec("COMMIT"), "");
  ASSERT_TRUE((*store)->flush_for(5).ok());
  EXPECT_EQ((*store)->durable_sequence(), seq);
  EXPECT_EQ((*store)->last_error(), "");
  EXPECT_EQ((*store)->write_failing_s(), 0.0);
}

// The reader is another user, for whom the directory is read-only (as root
// the permission bits would not apply).
TEST(ReadOnlyDirectory, AnArchiveThereIsStillRead) {
  TempDir dir;
  const std::string sub = dir.file("ro");
  std::filesystem::create_directory(sub);
  const std::string path = sub + "/a.db";
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok());
    const auto id = *(*store)->begin_mission(test::sample_info("read me"));
    (*store)->record_event(id, test::sample_event(0, EventKind::Note, "Idle", "hello"));
    ASSERT_TRUE((*store)->end_mission(id, "completed", "2026-12-13T03:00:00Z").ok());
  }
  ASSERT_FALSE(std::filesystem::exists(path + "-wal"));
  std::filesystem::remove(path + ".lock");
  ASSERT_EQ(::chmod(sub.c_str(), 0555), 0);
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  ASSERT_EQ(::chmod(dir.file("").c_str(), 0755), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) _exit(10);
    if (access(sub.c_str(), W_OK) == 0) _exit(11);  // the test would prove nothing
    auto reader = ArchiveReader::open(path);
    if (!reader.ok()) _exit(12);
    auto missions = reader->list_missions();
    if (!missions.ok() || missions->size() != 1 || missions->front().name != "read me") _exit(13);
    auto mission = reader->load_mission(1);
    if (!mission.ok() || mission->events.size() != 1) _exit(14);
    auto chain = reader->verify_chain();
    if (!chain.ok() || !chain->ok()) _exit(15);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ::chmod(sub.c_str(), 0755);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10 setuid, 11 still writable, 12 open, 13 list, "
                                       "14 load, 15 verify";
}

}  // namespace
}  // namespace nadir
