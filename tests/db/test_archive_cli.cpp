// The archive's guarantees as a user meets them through nadir-cli: a second
// recorder is refused at once (exit 2, one line) while readers still read;
// a full disk stops the mission with exit 1 and one last line; verify names
// an edit and needs the key of a keyed archive; replay warns about an event
// it cannot read.
#include <gtest/gtest.h>

#include <algorithm>

#include "db/sqlite_mission_store.h"
#include "tests/db/db_test_support.h"
#include "tests/support/cli_test.h"

namespace nadir {
namespace {

using nadir::testing::CliRun;
using nadir::testing::CliTest;

int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const std::size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start + 1));
}

class ArchiveCli : public CliTest {
 protected:
  CliRun run_env(const std::string& env, const std::string& args) {
    const auto out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = env + " " + std::string(NADIR_BIN_DIR) + "/nadir-cli " + args +
                                " >" + out.string() + " 2>" + err.string() + " </dev/null";
    const int raw = std::system(command.c_str());
    CliRun r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = testing::slurp(out);
    r.err = testing::slurp(err);
    return r;
  }
  std::string db(const std::string& name) { return (dir_ / name).string(); }
  // A small archive recorded in process: one ended mission.
  std::string small_archive(const std::string& name, const std::string& key = {},
                            const std::string& data_json = {}) {
    const std::string path = db(name);
    SqliteStoreOptions options;
    options.key = key;
    auto store = SqliteMissionStore::open(path, options);
    EXPECT_TRUE(store.ok()) << store.error().message;
    const auto id = *(*store)->begin_mission(test::sample_info("small"));
    EventRecord e = test::sample_event(0.5, EventKind::Note, "Idle", "a note");
    if (!data_json.empty()) e.data_json = data_json;
    (*store)->record_event(id, e);
    (*store)->record_track_sample(id, test::sample_track(1));
    EXPECT_TRUE((*store)->end_mission(id, "completed", "2026-12-13T03:00:00Z").ok());
    return path;
  }
};

TEST_F(ArchiveCli, ASecondRecorderIsRefusedWithExit2AndOneLine) {
  const std::string path = db("w.db");
  auto first = SqliteMissionStore::open(path);  // this process records
  ASSERT_TRUE(first.ok());
  const auto id = *(*first)->begin_mission(test::sample_info("first"));
  ASSERT_TRUE((*first)->flush().ok());
  const CliRun second = run("mission --sim --auto --seed 2 --db " + path);
  EXPECT_EQ(second.status, 2);
  EXPECT_EQ(lines(second.err), 1) << second.err;
  EXPECT_NE(second.err.find("another recorder is writing this archive"), std::string::npos)
      << second.err;
  const CliRun close = run("mission --db " + path + " --close-interrupted " + std::to_string(id));
  EXPECT_EQ(close.status, 2) << close.err;
  // Readers are not blocked.
  const CliRun list = run("missions --db " + path);
  EXPECT_EQ(list.status, 0) << list.err;
  EXPECT_NE(list.out.find("first"), std::string::npos) << list.out;
  EXPECT_EQ(run("verify --db " + path).status, 0);
}

TEST_F(ArchiveCli, AFullDiskStopsTheMissionWithExit1AndOneLastLine) {
  // The fault-injection hook caps the file's pages: the first capture fills it.
  const CliRun full = run_env("NADIR_TEST_ARCHIVE_MAX_PAGES=40",
                              "mission --sim --auto --seed 1 --db " + db("capped.db"));
  EXPECT_EQ(full.status, 1) << full.err;
  EXPECT_NE(full.err.find("Archive writes failing: "), std::string::npos) << full.err;
  EXPECT_EQ(last_line(full.err).rfind("nadir-cli: mission 1 stopped: the archive could not be "
                                      "written",
                                      0),
            0u)
      << full.err;
  EXPECT_NE(full.err.find("Mission interrupted"), std::string::npos) << full.err;
  // What was stored is intact and says "in progress".
  const CliRun list = run("missions --db " + db("capped.db"));
  EXPECT_EQ(list.status, 0) << list.err;
  EXPECT_NE(list.out.find("in progress"), std::string::npos) << list.out;
  EXPECT_EQ(run("verify --db " + db("capped.db")).status, 0);
}

TEST_F(ArchiveCli, VerifyNamesAnEditAndNeedsTheKey) {
  const std::string key = (dir_ / "key").string();
  write("key", "a secret of twenty-four bytes");
  std::string secret = testing::slurp(key);
  const std::string path = small_archive("k.db", secret);
  EXPECT_EQ(run("verify --db " + path + " --key-file " + key).status, 0);
  const CliRun without = run("verify --db " + path);
  EXPECT_EQ(without.status, 2);
  EXPECT_EQ(lines(without.err), 1);
  EXPECT_NE(without.err.find("keyed"), std::string::npos) << without.err;
  {
    test::RawDb raw(path);
    ASSERT_EQ(raw.exec("UPDATE track_samples SET range_m = 0"), "");
  }
  const CliRun edited = run("verify --db " + path + " --key-file " + key);
  EXPECT_EQ(edited.status, 2);
  EXPECT_EQ(lines(edited.err), 1);
  EXPECT_NE(edited.err.find("in mission 1 at track_samples row id 1"), std::string::npos)
      << edited.err;
}

TEST_F(ArchiveCli, ReplayWarnsAboutAnEventThatIsNotJson) {
  const std::string path = small_archive("j.db", {}, "this is not JSON");
  const CliRun r = run("replay --db " + path + " --mission 1");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("data is not JSON"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace nadir
