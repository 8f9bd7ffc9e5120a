// The crash test: a recorder process is killed with SIGKILL at random
// moments, many times over one archive. After each kill the archive passes
// PRAGMA integrity_check, its hash chains verify, and every sequence number
// the recorder had seen durable is in it.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <random>
#include <thread>

#include "db/archive_reader.h"
#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::RawDb;
using test::TempDir;

// The child: records into a new mission (or keeps recording into
// `resume_id`), and writes each newly durable sequence number to `out`.
[[noreturn]] void run_recorder(const std::string& path, int out, std::int64_t resume_id) {
  auto store = SqliteMissionStore::open(path);
  if (!store.ok()) _exit(2);
  std::int64_t id = resume_id;
  if (id == 0) {
    auto begun = (*store)->begin_mission(test::sample_info("crash"));
    if (!begun.ok()) _exit(3);
    id = *begun;
  }
  std::uint64_t reported = 0;
  for (int i = 0;; ++i) {
    (*store)->record_event(
        id, test::sample_event(i * 0.01, i % 7 ? EventKind::Note : EventKind::Transition, "Track",
                               "tick " + std::to_string(i)));
    if (i % 3 == 0) (*store)->record_track_sample(id, test::sample_track(i * 0.01));
    if (i % 40 == 0) (*store)->record_capture(id, test::sample_capture(1, i, 20000));
    const std::uint64_t durable = (*store)->durable_sequence();
    if (durable > reported) {
      if (write(out, &durable, sizeof durable) != sizeof durable) _exit(4);
      reported = durable;
    }
    if (i % 8 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
}

std::uint64_t max_sequence(const std::string& path) {
  if (!std::filesystem::exists(path)) return 0;
  RawDb raw(path);
  return static_cast<std::uint64_t>(raw.integer(
      "SELECT MAX(m) FROM (SELECT MAX(seq) AS m FROM events UNION ALL SELECT MAX(seq) FROM "
      "captures UNION ALL SELECT MAX(seq) FROM track_samples)"));
}

TEST(CrashTest, KillNineNeverLosesWhatWasDurableNorCorruptsTheArchive) {
  TempDir dir;
  const std::string path = dir.file("crash.db");
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> delay_ms(0, 40);
  std::uint64_t total_durable = 0;
  int rounds_with_data = 0;

  for (int round = 0; round < 20; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    const std::uint64_t base = max_sequence(path);
    // Odd rounds resume mission 1 (as after a crash), even ones begin anew.
    const std::int64_t resume_id = (round % 2 == 1 && base > 0) ? 1 : 0;
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(fds[0]);
      run_recorder(path, fds[1], resume_id);
    }
    close(fds[1]);

    std::uint64_t reported = 0;
    bool recording = false;
    auto read_reports = [&](int timeout_ms) {
      pollfd p{fds[0], POLLIN, 0};
      if (poll(&p, 1, timeout_ms) <= 0) return false;
      std::uint64_t value = 0;
      const ssize_t n = read(fds[0], &value, sizeof value);
      if (n != static_cast<ssize_t>(sizeof value)) return false;  // EOF or a torn read
      reported = std::max(reported, value);
      if (reported > base) recording = true;  // something is durable
      return true;
    };
    // Every 4th round dies at a random moment from the start (opening,
    // creating or migrating the schema, beginning the mission); the others
    // a random time after their first durable commit, mid-stream.
    if (round % 4 != 0) {
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (!recording && std::chrono::steady_clock::now() < give_up) read_reports(1);
      if (!recording) {
        kill(child, SIGKILL);
        waitpid(child, nullptr, 0);
        FAIL() << "the recorder did not start";
      }
    }
    const auto kill_at =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(delay_ms(rng));
    while (std::chrono::steady_clock::now() < kill_at) read_reports(1);
    ASSERT_EQ(kill(child, SIGKILL), 0);
    // What the child wrote before it died counts as reported durable.
    while (read_reports(1000)) {
    }
    close(fds[0]);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the recorder exited early: " << WEXITSTATUS(status);

    if (!std::filesystem::exists(path)) {
      EXPECT_EQ(reported, 0u);
      continue;
    }
    RawDb raw(path);
    EXPECT_EQ(raw.text("PRAGMA integrity_check"), "ok");
    if (reported > base) {
      ++rounds_with_data;
      total_durable += reported - base;
      const std::string range =
          " WHERE seq > " + std::to_string(base) + " AND seq <= " + std::to_string(reported);
      EXPECT_EQ(raw.integer("SELECT COUNT(*) FROM (SELECT seq FROM events" + range +
                            " UNION ALL SELECT seq FROM track_samples" + range +
                            " UNION ALL SELECT seq FROM captures" + range + ")"),
                static_cast<std::int64_t>(reported - base))
          << "sequence numbers " << base + 1 << ".." << reported << " were reported durable";
    }
    auto reader = ArchiveReader::open(path);
    if (!reader.ok()) {
      // Killed before the schema was committed: nothing can have been durable.
      EXPECT_EQ(reported, 0u) << reader.error().message;
      continue;
    }
    auto chain = reader->verify_chain();
    ASSERT_TRUE(chain.ok()) << chain.error().message;
    EXPECT_TRUE(chain->ok()) << chain->first_break->problem;
  }
  EXPECT_GE(rounds_with_data, 15);  // all but the every-4th rounds
  EXPECT_GT(total_durable, 0u);
  RecordProperty("durable_records_checked", static_cast<int>(total_durable));
}

}  // namespace
}  // namespace nadir
