// A read-only ArchiveReader lists and loads missions while a recorder keeps
// writing: in another thread, and in another (forked) process. Neither side
// may see "database is locked".
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "db/archive_reader.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::TempDir;

// Lists, loads and verifies; returns the events seen in mission 1 (or -1).
long read_once(ArchiveReader& reader) {
  auto list = reader.list_missions();
  EXPECT_TRUE(list.ok()) << list.error().message;
  if (!list.ok() || list->empty()) return -1;
  auto mission = reader.load_mission(list->front().id, /*with_blobs=*/false);
  EXPECT_TRUE(mission.ok()) << mission.error().message;
  auto chain = reader.verify_chain(list->front().id);
  EXPECT_TRUE(chain.ok()) << chain.error().message;
  if (chain.ok()) {
    EXPECT_TRUE(chain->ok()) << chain->first_break->problem;
  }
  return mission.ok() ? static_cast<long>(mission->events.size()) : -1;
}

TEST(ConcurrentReader, ReadsWhileAnotherThreadRecords) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  auto store = SqliteMissionStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  const auto id = *(*store)->begin_mission(test::sample_info());
  ASSERT_TRUE((*store)->flush().ok());

  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 0; i < 3000; ++i) {
      (*store)->record_event(id, test::sample_event(i * 0.01, EventKind::Note, "Track", "tick"));
      (*store)->record_track_sample(id, test::sample_track(i * 0.01));
      if (i % 500 == 0) (*store)->record_capture(id, test::sample_capture(1, i, 50000));
      if (i % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    done = true;
  });

  auto reader = ArchiveReader::open(path, 2000);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  long previous = 0;
  int reads = 0;
  while (!done || reads < 3) {
    const long seen = read_once(*reader);
    EXPECT_GE(seen, previous);  // snapshots only move forward
    previous = seen;
    ++reads;
  }
  writer.join();
  ASSERT_TRUE((*store)->flush().ok());
  EXPECT_EQ((*store)->last_error(), "");
  EXPECT_EQ(read_once(*reader), 3000);
}

TEST(ConcurrentReader, ReadsWhileAnotherProcessRecords) {
  TempDir dir;
  const std::string path = dir.file("missions.db");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The recorder: ~300 ms of events, then a clean exit.
    int status = 1;
    {
      auto store = SqliteMissionStore::open(path);
      if (store.ok()) {
        const auto id = (*store)->begin_mission(test::sample_info());
        for (int i = 0; id.ok() && i < 300; ++i) {
          (*store)->record_event(*id, test::sample_event(i, EventKind::Note, "Track", "tick"));
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        status = id.ok() && (*store)->flush().ok() && (*store)->last_error().empty() ? 0 : 3;
      }
    }
    _exit(status);
  }

  // Wait for the recorder to create the archive and its first mission.
  int reads = 0;
  bool child_done = false;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!child_done && std::chrono::steady_clock::now() < deadline) {
    child_done = waitpid(child, &status, WNOHANG) == child;
    auto reader = ArchiveReader::open(path, 2000);
    if (!reader.ok()) {
      // Only "not there yet" is acceptable while the recorder starts.
      const std::string& m = reader.error().message;
      EXPECT_EQ(m.find("locked"), std::string::npos) << m;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    for (int i = 0; i < 5; ++i) {
      if (read_once(*reader) >= 0) ++reads;
    }
  }
  if (!child_done) {
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    FAIL() << "the recorder process did not finish";
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_GT(reads, 0);
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  EXPECT_EQ(read_once(*reader), 300);
}

}  // namespace
}  // namespace nadir
