// durable_sequence and flush, and the write-failure path: a locked archive
// makes writes fail, the records stay queued, and all land once it unlocks.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "db/archive_reader.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::RawDb;
using test::TempDir;

TEST(StoreDurability, RecordReturnsAtOnceAndDurableSequenceAdvances) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  auto store = SqliteMissionStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto& s = **store;
  const auto id = *s.begin_mission(test::sample_info());
  EXPECT_EQ(s.durable_sequence(), 0u);

  std::uint64_t last = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 500; ++i)
    last = s.record_event(id, test::sample_event(i * 0.01, EventKind::Note, "Track", "sample"));
  const auto queued_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(queued_s, 0.5);  // queueing, not writing
  EXPECT_EQ(last, 500u);

  // The writer commits promptly without being asked.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (s.durable_sequence() < last && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(s.durable_sequence(), last);
  EXPECT_EQ(s.queued_records(), 0u);

  const auto more = s.record_event(id, test::sample_event(9, EventKind::Note, "Track", "more"));
  ASSERT_TRUE(s.flush().ok());
  EXPECT_EQ(s.durable_sequence(), more);
  RawDb raw(path);
  EXPECT_EQ(raw.integer("SELECT COUNT(*) FROM events"), 501);
}

TEST(StoreDurability, LockedArchiveKeepsRecordsQueuedAndWritesThemLater) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  SqliteStoreOptions options;
  options.busy_timeout_ms = 20;  // fail fast, so the test is quick
  options.retry_initial_s = 0.005;
  options.retry_max_s = 0.05;
  auto store = SqliteMissionStore::open(path, options);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto& s = **store;
  const auto id = *s.begin_mission(test::sample_info());
  const auto first = s.record_event(id, test::sample_event(0, EventKind::Note, "Idle", "before"));
  ASSERT_TRUE(s.flush().ok());

  RawDb locker(path);
  ASSERT_EQ(locker.exec("BEGIN EXCLUSIVE"), "");
  std::uint64_t last = 0;
  for (int i = 0; i < 20; ++i)
    last = s.record_event(id, test::sample_event(1 + i, EventKind::Note, "Idle", "during"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (s.last_error().empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::string error = s.last_error();
  EXPECT_NE(error.find(path + ": database is locked"), std::string::npos) << error;
  EXPECT_NE(error.find("retrying"), std::string::npos) << error;
  EXPECT_EQ(s.durable_sequence(), first);
  EXPECT_EQ(s.queued_records(), 20u);

  auto timed_out = s.flush_for(0.05);
  ASSERT_FALSE(timed_out.ok());
  EXPECT_NE(timed_out.error().message.find("20 records not yet on disk"), std::string::npos)
      << timed_out.error().message;
  // begin_mission says so too, instead of hanging.
  auto blocked = s.begin_mission(test::sample_info("blocked"));
  ASSERT_FALSE(blocked.ok());
  EXPECT_NE(blocked.error().message.find("database is locked"), std::string::npos);

  ASSERT_EQ(locker.exec("COMMIT"), "");
  ASSERT_TRUE(s.flush().ok());
  EXPECT_EQ(s.durable_sequence(), last);
  EXPECT_EQ(s.last_error(), "");
  EXPECT_EQ(locker.integer("SELECT COUNT(*) FROM events"), 21);
  EXPECT_EQ(locker.integer("SELECT COUNT(DISTINCT seq) FROM events"), 21);  // each once
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok());
  auto chain = reader->verify_chain();
  ASSERT_TRUE(chain.ok());
  EXPECT_TRUE(chain->ok());
}

}  // namespace
}  // namespace nadir
