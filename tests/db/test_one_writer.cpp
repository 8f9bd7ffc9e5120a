// One writer per archive: while one process records, a second recorder (in
// another process or in the same one) is refused at once with a message
// naming the archive; readers still read; the lock goes with its holder,
// even when the holder is killed with SIGKILL.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include "db/archive_lock.h"
#include "db/archive_reader.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::TempDir;

// A child that records a mission, says so on `ready`, then keeps recording
// until it is killed.
pid_t start_recorder(const std::string& path, int& ready_fd) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t child = fork();
  if (child != 0) {
    close(fds[1]);
    ready_fd = fds[0];
    return child;
  }
  close(fds[0]);
  auto store = SqliteMissionStore::open(path);
  if (!store.ok()) _exit(2);
  auto id = (*store)->begin_mission(test::sample_info("first"));
  if (!id.ok()) _exit(3);
  (*store)->record_event(*id, test::sample_event(0, EventKind::Note, "Idle", "first"));
  if (!(*store)->flush().ok()) _exit(4);
  const char ok = 'r';
  if (write(fds[1], &ok, 1) != 1) _exit(5);
  for (int i = 1;; ++i) {
    (*store)->record_event(*id, test::sample_event(i * 0.01, EventKind::Note, "Idle", "tick"));
    usleep(2000);
  }
}

bool wait_ready(int fd) {
  pollfd p{fd, POLLIN, 0};
  char c = 0;
  return poll(&p, 1, 10000) == 1 && read(fd, &c, 1) == 1 && c == 'r';
}

TEST(OneWriter, ASecondRecorderIsRefusedAtOnceAndReadersStillRead) {
  TempDir dir;
  const std::string path = dir.file("w.db");
  int ready = -1;
  const pid_t child = start_recorder(path, ready);
  ASSERT_GT(child, 0);
  ASSERT_TRUE(wait_ready(ready)) << "the first recorder did not start";

  const auto t0 = std::chrono::steady_clock::now();
  SqliteStoreOptions options;
  options.busy_timeout_ms = 5000;  // a lock wait would show as seconds here
  auto second = SqliteMissionStore::open(path, options);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().message.find(path + ": another recorder is writing this archive"),
            std::string::npos)
      << second.error().message;
  EXPECT_NE(second.error().message.find("pid " + std::to_string(child)), std::string::npos)
      << second.error().message;
  EXPECT_EQ(second.error().message.find('\n'), std::string::npos);
  EXPECT_LT(waited_s, 2.0) << "refused only after waiting for the lock";

  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto missions = reader->list_missions();
  ASSERT_TRUE(missions.ok()) << missions.error().message;
  ASSERT_EQ(missions->size(), 1u);
  EXPECT_EQ(missions->front().name, "first");

  // kill -9 releases the lock: a new recorder continues the archive.
  ASSERT_EQ(kill(child, SIGKILL), 0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);
  close(ready);
  auto after = SqliteMissionStore::open(path);
  ASSERT_TRUE(after.ok()) << after.error().message;
  auto id = (*after)->begin_mission(test::sample_info("second"));
  ASSERT_TRUE(id.ok()) << id.error().message;
  EXPECT_EQ(*id, 2);
  auto chain = reader->verify_chain();
  ASSERT_TRUE(chain.ok()) << chain.error().message;
  EXPECT_TRUE(chain->ok());
}

TEST(OneWriter, TheSameProcessCannotOpenTwoRecordersEither) {
  TempDir dir;
  const std::string path = dir.file("w.db");
  auto first = SqliteMissionStore::open(path);
  ASSERT_TRUE(first.ok()) << first.error().message;
  auto second = SqliteMissionStore::open(path);
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().message.find("another recorder"), std::string::npos);
  first->reset();
  auto third = SqliteMissionStore::open(path);
  EXPECT_TRUE(third.ok()) << "the lock is released with the recorder";
}

TEST(OneWriter, AnUnwritableLockFileIsAClearError) {
  TempDir dir;
  const std::string path = dir.file("w.db");
  std::filesystem::create_directory(ArchiveLock::lock_path(path));  // not a file
  auto store = SqliteMissionStore::open(path);
  ASSERT_FALSE(store.ok());
  EXPECT_NE(store.error().message.find(ArchiveLock::lock_path(path)), std::string::npos)
      << store.error().message;
}

}  // namespace
}  // namespace nadir
