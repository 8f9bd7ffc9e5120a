// SqliteMissionStore: a queue in front of one writer thread that commits the
// records to the SQLite archive and chains the event hashes.
#include "db/sqlite_mission_store.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <variant>
#include <vector>

#include "db/archive_chain.h"
#include "db/archive_lock.h"
#include "db/archive_schema.h"
#include "db/event_chain.h"
#include "db/sqlite_connection.h"
#include "db/sqlite_store_impl.h"

namespace nadir {

using namespace store_detail;

SqliteStoreOptions recorder_store_options() {
  SqliteStoreOptions options;
  // The recorder has flushed (or given up on a failing disk) before it
  // closes the store: the destructor's own wait need not be long.
  options.shutdown_timeout_s = 2;
  if (const char* pages = std::getenv("NADIR_TEST_ARCHIVE_MAX_PAGES"))
    options.max_page_count = std::atoll(pages);
  return options;
}

Expected<std::unique_ptr<SqliteMissionStore>> SqliteMissionStore::open(
    const std::string& path, const SqliteStoreOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->tagger = ChainTagger(options.key);
  // One writer per archive: refused before the file is even opened.
  if (path != ":memory:") {
    auto lock = ArchiveLock::acquire(path);
    if (!lock) return lock.error();
    impl->writer_lock = std::move(*lock);
  }
  auto db = SqliteConnection::open(path, {false, options.busy_timeout_ms});
  if (!db) return db.error();
  impl->db = std::move(*db);
  SqliteConnection& c = impl->db;

  if (auto st = c.exec("PRAGMA foreign_keys = ON"); !st) return st.error();
  // Recognise the file before changing anything in it, so a foreign file is
  // left exactly as it was; then WAL and synchronous=NORMAL (see the header)
  // before the schema is created or migrated.
  const auto configure = [&]() -> Status {
    if (path != ":memory:") {
      auto mode = c.query_text("PRAGMA journal_mode = WAL");
      if (!mode) return mode.error();
      if (*mode != "wal")
        return Error{path + ": cannot switch to WAL mode (journal_mode stays '" + *mode + "')"};
    }
    return c.exec(options.synchronous_full ? "PRAGMA synchronous = FULL"
                                           : "PRAGMA synchronous = NORMAL");
  };
  if (auto st = prepare_archive_schema(c, configure, impl->tagger); !st) return st.error();
  if (auto st = impl->check_key(); !st) return st.error();
  if (options.max_page_count > 0) {
    auto pages = c.query_int("PRAGMA max_page_count = " + std::to_string(options.max_page_count));
    if (!pages) return pages.error();
  }
  if (auto st = impl->prepare_statements(); !st) return st.error();

  auto max_seq = c.query_int(
      "SELECT MAX(m) FROM (SELECT MAX(seq) AS m FROM events UNION ALL SELECT MAX(seq) FROM "
      "captures UNION ALL SELECT MAX(seq) FROM analyses UNION ALL SELECT MAX(seq) FROM "
      "track_samples UNION ALL SELECT MAX(seq) FROM telemetry UNION ALL SELECT MAX(seq) FROM "
      "frames)");
  if (!max_seq) return max_seq.error();
  impl->next_seq = static_cast<std::uint64_t>(*max_seq) + 1;
  impl->durable.store(static_cast<std::uint64_t>(*max_seq));

  auto ids = c.prepare("SELECT id FROM missions");
  if (!ids) return ids.error();
  for (;;) {
    auto row = ids->step();
    if (!row) return row.error();
    if (!*row) break;
    impl->known_missions.insert(ids->column_int64(0));
  }

  Impl* raw = impl.get();
  impl->writer = std::thread([raw] { raw->run_writer(); });
  return std::unique_ptr<SqliteMissionStore>(new SqliteMissionStore(std::move(impl)));
}

SqliteMissionStore::SqliteMissionStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SqliteMissionStore::~SqliteMissionStore() {
  // Past the timeout, still-queued records are lost: they were never durable.
  (void)flush_for(impl_->options.shutdown_timeout_s);
  {
    std::lock_guard<std::mutex> lock(impl_->queue_mutex);
    impl_->stopping = true;
  }
  impl_->work_cv.notify_all();
  if (impl_->writer.joinable()) impl_->writer.join();
}

// The mission's row and its genesis link (covering the previous mission's
// genesis), and the archive's seal over the missions, in one transaction.
Expected<std::int64_t> SqliteMissionStore::Impl::insert_mission_row(const MissionInfo& info) {
  SqliteTransaction tx(db);
  if (auto st = tx.begin(); !st) return st.error();
  SqliteStatement& s = insert_mission;
  const auto seed = static_cast<std::int64_t>(info.seed);  // the bits of the uint64
  s.bind(1, info.name);
  s.bind(2, info.operator_name);
  s.bind(3, info.scene);
  s.bind(4, seed);
  s.bind(5, info.config_json);
  s.bind(6, info.wall_time_utc);
  if (auto st = s.run(); !st) return st.error();
  const std::int64_t id = db.last_insert_rowid();

  last_genesis.bind(1, id);
  auto row = last_genesis.step();
  if (!row) {
    last_genesis.reset();
    return row.error();
  }
  const std::string prev = *row ? last_genesis.column_text(0) : std::string(kChainGenesisHash);
  const std::int64_t count = *row ? last_genesis.column_int64(1) : 1;
  last_genesis.reset();
  const std::string genesis =
      mission_genesis(tagger, prev, id, info.name, info.operator_name, info.scene, seed,
                      info.config_json, info.wall_time_utc);
  auto set = db.prepare("UPDATE missions SET genesis_hash = ?1 WHERE id = ?2");
  if (!set) return set.error();
  set->bind(1, genesis);
  set->bind(2, id);
  if (auto st = set->run(); !st) return st.error();
  ChainTip tip;
  tip.tag = genesis;
  if (auto st = store_tip(id, tip); !st) return st.error();
  const std::string seal = missions_seal(tagger, genesis, count);  // outlives the step
  seal_missions.bind(1, seal);
  seal_missions.bind(2, count);
  if (auto st = seal_missions.run(); !st) return st.error();
  if (auto st = tx.commit(); !st) return st.error();
  chain_tips[id] = tip;
  return id;
}

Expected<std::int64_t> SqliteMissionStore::begin_mission(const MissionInfo& info) {
  Impl& m = *impl_;
  Expected<std::int64_t> id = Error{""};
  {
    std::lock_guard<std::mutex> db_lock(m.db_mutex);
    id = m.insert_mission_row(info);
  }
  if (!id) return Error{id.error().message + " (beginning mission '" + info.name + "')"};
  std::lock_guard<std::mutex> lock(m.queue_mutex);
  m.known_missions.insert(*id);
  return id;
}

// The end as the chain's last link; the seal then covers the outcome.
Status SqliteMissionStore::Impl::end_mission_row(std::int64_t mission_id,
                                                 const std::string& outcome,
                                                 const std::string& wall_time_utc) {
  SqliteTransaction tx(db);
  if (auto st = tx.begin(); !st) return st;
  SqliteStatement& s = end_mission;
  s.bind(1, wall_time_utc);
  s.bind(2, outcome);
  s.bind(3, mission_id);
  if (auto st = s.run(); !st) return st;
  if (db.changes() != 1) {
    SqliteStatement& q = mission_exists;
    q.bind(1, mission_id);
    auto row = q.step();
    const std::string previous = (row && *row) ? q.column_text(0) : std::string();
    q.reset();
    if (!row) return row.error();
    if (!*row) return Error{"mission " + std::to_string(mission_id) + " not found in " + db.path()};
    return Error{db.path() + ": mission " + std::to_string(mission_id) + " already ended (" +
                 previous + ")"};
  }
  auto tip = chain_tip(mission_id, {});
  if (!tip) return tip.error();
  ChainTip end = *tip;
  end.ended = true;
  end.ended_utc = wall_time_utc;
  end.outcome = outcome;
  if (auto st = store_tip(mission_id, end); !st) return st;
  if (auto st = tx.commit(); !st) return st;
  chain_tips[mission_id] = end;
  return Ok{};
}

Status SqliteMissionStore::end_mission(std::int64_t mission_id, const std::string& outcome,
                                       const std::string& wall_time_utc) {
  if (outcome != "completed" && outcome != "aborted" && outcome != "interrupted")
    return Error{impl_->db.path() + ": mission " + std::to_string(mission_id) +
                 ": outcome must be completed, aborted or interrupted, not '" + outcome + "'"};
  Impl& m = *impl_;
  // The outcome goes in after every record queued before it, so an ended
  // mission is a complete one (even if the process dies right after).
  // While the writes keep failing (a full disk) the wait is short: the
  // mission then stays open, honestly "in progress", instead of hanging.
  double wait_s = m.options.flush_timeout_s;
  {
    std::lock_guard<std::mutex> lock(m.queue_mutex);
    if (m.failing_since) wait_s = std::min(wait_s, kFailingFlushS);
  }
  if (auto st = flush_for(wait_s); !st)
    return Error{st.error().message + " (ending mission " + std::to_string(mission_id) + ")"};
  Status ended = Ok{};
  {
    std::lock_guard<std::mutex> db_lock(m.db_mutex);
    ended = m.end_mission_row(mission_id, outcome, wall_time_utc);
  }
  if (!ended) {
    const std::string& why = ended.error().message;
    if (why.find("already ended") != std::string::npos ||
        why.find("not found") != std::string::npos)
      return ended;
    return Error{why + " (ending mission " + std::to_string(mission_id) + ")"};
  }
  return Ok{};
}

std::uint64_t SqliteMissionStore::record_event(std::int64_t mission_id, const EventRecord& event) {
  return impl_->enqueue(mission_id, event, "event");
}
std::uint64_t SqliteMissionStore::record_capture(std::int64_t mission_id,
                                                 const CaptureRecord& capture) {
  return impl_->enqueue(mission_id, capture, "capture");
}
std::uint64_t SqliteMissionStore::record_analysis(std::int64_t mission_id,
                                                  const AnalysisRecord& analysis) {
  return impl_->enqueue(mission_id, analysis, "analysis");
}
std::uint64_t SqliteMissionStore::record_track_sample(std::int64_t mission_id,
                                                      const TrackSampleRecord& sample) {
  return impl_->enqueue(mission_id, sample, "track sample");
}
std::uint64_t SqliteMissionStore::record_telemetry(std::int64_t mission_id,
                                                   const TelemetryRecord& telemetry) {
  return impl_->enqueue(mission_id, telemetry, "telemetry");
}
std::uint64_t SqliteMissionStore::record_frame(std::int64_t mission_id, const FrameRecord& frame) {
  return impl_->enqueue(mission_id, frame, "frame");
}

std::uint64_t SqliteMissionStore::durable_sequence() const { return impl_->durable.load(); }

Status SqliteMissionStore::flush() { return flush_for(impl_->options.flush_timeout_s); }

Status SqliteMissionStore::flush_for(double timeout_s) {
  Impl& m = *impl_;
  std::unique_lock<std::mutex> lock(m.queue_mutex);
  const std::uint64_t target = m.next_seq - 1;
  const bool done = m.durable_cv.wait_for(lock, seconds(std::max(0.0, timeout_s)),
                                          [&] { return m.durable.load() >= target; });
  if (done) return Ok{};
  std::string message = m.db.path() + ": flush timed out after " + format_seconds(timeout_s) +
                        " with " + std::to_string(target - m.durable.load()) +
                        " records not yet on disk";
  if (!m.last_error.empty()) message += " (last error: " + m.last_error + ")";
  return Error{message};
}

std::string SqliteMissionStore::last_error() const {
  std::lock_guard<std::mutex> lock(impl_->queue_mutex);
  return impl_->last_error;
}

std::size_t SqliteMissionStore::queued_records() const {
  std::lock_guard<std::mutex> lock(impl_->queue_mutex);
  return impl_->queue.size();
}

double SqliteMissionStore::write_failing_s() const {
  std::lock_guard<std::mutex> lock(impl_->queue_mutex);
  if (!impl_->failing_since) return 0;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - *impl_->failing_since)
      .count();
}

const std::string& SqliteMissionStore::path() const { return impl_->db.path(); }

}  // namespace nadir
