// SqliteMissionStore: a queue in front of one writer thread that commits the
// records to the SQLite archive and chains the event hashes.
#include "db/sqlite_mission_store.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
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

namespace nadir {

namespace {

struct QueuedRecord {
  std::uint64_t seq = 0;
  std::int64_t mission_id = 0;
  std::variant<EventRecord, CaptureRecord, AnalysisRecord, TrackSampleRecord, TelemetryRecord,
               FrameRecord>
      record;
};

std::size_t payload_bytes(const QueuedRecord& item) {
  if (const auto* capture = std::get_if<CaptureRecord>(&item.record))
    return capture->left_png.size() + capture->right_png.size() + capture->cloud_blob.size();
  if (const auto* frame = std::get_if<FrameRecord>(&item.record)) return frame->jpeg.size();
  return 256;
}

// A batch stops growing past this many blob bytes (one capture may exceed it).
constexpr std::size_t kMaxBatchBytes = 32u << 20;

// How long end_mission waits for the queue while writes are failing.
constexpr double kFailingFlushS = 2.0;

std::chrono::duration<double> seconds(double s) { return std::chrono::duration<double>(s); }

std::string format_seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", s);
  return text;
}

// Binds a record's columns in INSERT order and encodes each into the row's
// chain link at the same time, so what is hashed is what is stored.
class RowBinder {
 public:
  RowBinder(SqliteStatement& stmt, LinkEncoder link) : stmt_(stmt), link_(std::move(link)) {}
  RowBinder& operator<<(std::int64_t v) {
    stmt_.bind(next_++, v);
    link_.add(v);
    return *this;
  }
  RowBinder& operator<<(int v) { return *this << static_cast<std::int64_t>(v); }
  RowBinder& operator<<(bool v) { return *this << static_cast<std::int64_t>(v ? 1 : 0); }
  RowBinder& operator<<(double v) {
    stmt_.bind(next_++, v);
    link_.add(v);
    return *this;
  }
  RowBinder& operator<<(const std::string& v) {
    stmt_.bind(next_++, std::string_view(v));
    link_.add_text(v);
    return *this;
  }
  RowBinder& operator<<(const std::vector<std::uint8_t>& v) {
    stmt_.bind_blob(next_++, v);
    link_.add_blob(v.data(), v.size());
    return *this;
  }
  // Binds the unhashed prev_hash (events only) and the row's tag; runs it.
  Status finish(const ChainTagger& tagger, std::string& tag, const std::string* prev = nullptr) {
    tag = tagger.tag(link_.bytes());
    if (prev) stmt_.bind(next_++, std::string_view(*prev));
    stmt_.bind(next_++, std::string_view(tag));
    return stmt_.run();
  }

 private:
  SqliteStatement& stmt_;
  LinkEncoder link_;
  int next_ = 3;  // ?1 mission_id, ?2 seq: bound by the caller
};

}  // namespace

struct SqliteMissionStore::Impl {
  SqliteStoreOptions options;
  ArchiveLock writer_lock;  // first: released only after the writer and the file are closed
  ChainTagger tagger;
  SqliteConnection db;  // declared before the statements: it outlives them

  // Guards the connection: the writer holds it for one batch, begin/end_mission
  // for their one statement, so neither waits for the other's queue.
  std::mutex db_mutex;
  SqliteStatement insert_mission, end_mission, mission_exists, mission_chain, seal_mission,
      last_genesis, seal_missions;
  SqliteStatement insert_event, update_last_state;
  SqliteStatement insert_capture, insert_analysis, insert_track_sample, insert_telemetry,
      insert_frame;
  // Each mission's chain tip as committed (the writer's cache of
  // missions.chain_tip/chain_length); guarded by db_mutex.
  std::unordered_map<std::int64_t, ChainTip> chain_tips;

  mutable std::mutex queue_mutex;
  std::condition_variable work_cv;     // the writer waits for records or stop
  std::condition_variable durable_cv;  // flush() waits for durable_sequence
  std::deque<QueuedRecord> queue;
  std::uint64_t next_seq = 1;
  std::atomic<std::uint64_t> durable{0};
  std::string last_error;
  // When the first of the current run of failed writes happened.
  std::optional<std::chrono::steady_clock::time_point> failing_since;
  std::unordered_set<std::int64_t> known_missions;
  bool stopping = false;
  std::thread writer;

  using Tips = std::unordered_map<std::int64_t, ChainTip>;
  Status prepare_statements();
  Status check_key();
  void run_writer();
  Status write_batch(const std::vector<QueuedRecord>& batch);
  Status write_record(const QueuedRecord& item, Tips& tips);
  Status write_event(std::int64_t mission_id, std::uint64_t seq, const EventRecord& event,
                     ChainTip& tip);
  Status write(RowBinder& b, const CaptureRecord& r);
  Status write(RowBinder& b, const AnalysisRecord& r);
  Status write(RowBinder& b, const TrackSampleRecord& r);
  Status write(RowBinder& b, const TelemetryRecord& r);
  Status write(RowBinder& b, const FrameRecord& r);
  SqliteStatement& insert_for(const QueuedRecord& item);
  Expected<ChainTip> chain_tip(std::int64_t mission_id, const Tips& tips);
  Status store_tip(std::int64_t mission_id, const ChainTip& tip);
  Expected<std::int64_t> insert_mission_row(const MissionInfo& info);
  Status end_mission_row(std::int64_t mission_id, const std::string& outcome,
                         const std::string& wall_time_utc);

  template <typename Record>
  std::uint64_t enqueue(std::int64_t mission_id, const Record& record, const char* what) {
    std::lock_guard<std::mutex> lock(queue_mutex);
    if (!known_missions.count(mission_id)) {
      last_error = db.path() + ": " + what + " refused: mission " + std::to_string(mission_id) +
                   " does not exist in this archive";
      return 0;
    }
    const std::uint64_t seq = next_seq++;
    queue.push_back({seq, mission_id, record});
    work_cv.notify_one();
    return seq;
  }
};

Status SqliteMissionStore::Impl::prepare_statements() {
  struct Entry {
    SqliteStatement* stmt;
    std::string sql;
  };
  const Entry entries[] = {
      {&insert_mission,
       "INSERT INTO missions (name, operator, scene, seed, config_json, started_utc, last_state, "
       "last_hash) VALUES (?1, ?2, ?3, ?4, ?5, ?6, '', '')"},
      {&end_mission,
       "UPDATE missions SET ended_utc = ?1, outcome = ?2 WHERE id = ?3 AND ended_utc IS NULL"},
      {&mission_exists, "SELECT outcome FROM missions WHERE id = ?1"},
      {&mission_chain,
       "SELECT chain_tip, chain_length, ended_utc, outcome FROM missions WHERE id = ?1"},
      {&seal_mission,
       "UPDATE missions SET chain_tip = ?1, chain_length = ?2, last_hash = ?3 WHERE id = ?4"},
      {&last_genesis,
       "SELECT genesis_hash, (SELECT COUNT(*) FROM missions) FROM missions WHERE id < ?1 "
       "ORDER BY id DESC LIMIT 1"},
      {&seal_missions,
       "UPDATE archive_chain SET missions_head = ?1, mission_count = ?2 WHERE id = 1"},
      {&update_last_state, "UPDATE missions SET last_state = ?1 WHERE id = ?2"},
      {&insert_event, insert_sql(record_table("events"))},
      {&insert_capture, insert_sql(record_table("captures"))},
      {&insert_analysis, insert_sql(record_table("analyses"))},
      {&insert_track_sample, insert_sql(record_table("track_samples"))},
      {&insert_telemetry, insert_sql(record_table("telemetry"))},
      {&insert_frame, insert_sql(record_table("frames"))},
  };
  for (const Entry& entry : entries) {
    auto stmt = db.prepare(entry.sql);
    if (!stmt) return stmt.error();
    *entry.stmt = std::move(*stmt);
  }
  return Ok{};
}

// The archive is keyed (or not) once, when it gets its chain: every later
// recorder must bring the same key, or none for an unkeyed archive.
Status SqliteMissionStore::Impl::check_key() {
  auto stored = db.query_text("SELECT key_id FROM archive_chain WHERE id = 1");
  if (!stored) return Error{db.path() + ": the archive's chain record is missing (archive_chain)"};
  if (*stored == tagger.key_id()) return Ok{};
  if (stored->empty())
    return Error{db.path() +
                 ": the archive was created without a key; record into it without "
                 "--key-file (or start a new archive with the key)"};
  if (!tagger.keyed())
    return Error{db.path() + ": the archive is keyed; pass its key file (--key-file)"};
  return Error{db.path() + ": the key file does not match the archive's key"};
}

Expected<ChainTip> SqliteMissionStore::Impl::chain_tip(std::int64_t mission_id, const Tips& tips) {
  if (auto it = tips.find(mission_id); it != tips.end()) return it->second;
  if (auto it = chain_tips.find(mission_id); it != chain_tips.end()) return it->second;
  // A mission begun by an earlier process (resumed after a crash).
  mission_chain.bind(1, mission_id);
  auto row = mission_chain.step();
  if (!row) {
    mission_chain.reset();
    return row.error();
  }
  ChainTip tip;
  if (*row) {
    tip.tag = mission_chain.column_text(0);
    tip.length = mission_chain.column_int64(1);
    tip.ended = !mission_chain.column_is_null(2) || !mission_chain.column_is_null(3);
    tip.ended_utc = mission_chain.column_text(2);
    tip.outcome = mission_chain.column_text(3);
  }
  mission_chain.reset();
  if (!*row) return Error{"mission " + std::to_string(mission_id) + " not found in " + db.path()};
  return tip;
}

Status SqliteMissionStore::Impl::store_tip(std::int64_t mission_id, const ChainTip& tip) {
  seal_mission.bind(1, tip.tag);
  seal_mission.bind(2, tip.length);
  const std::string seal = chain_seal(tagger, tip);  // bound text is not copied
  seal_mission.bind(3, seal);
  seal_mission.bind(4, mission_id);
  return seal_mission.run();
}

Status SqliteMissionStore::Impl::write_event(std::int64_t mission_id, std::uint64_t seq,
                                             const EventRecord& event, ChainTip& tip) {
  SqliteStatement& s = insert_event;
  s.bind(1, mission_id);
  s.bind(2, static_cast<std::int64_t>(seq));
  RowBinder b(s, record_link("events", tip.tag, mission_id, static_cast<std::int64_t>(seq)));
  b << event.t_s << event.wall_time_utc << event.kind << event.state << event.text
    << event.data_json;
  std::string tag;
  if (auto st = b.finish(tagger, tag, &tip.tag); !st) return st;
  tip.tag = std::move(tag);
  ++tip.length;
  if (event.kind != "state_changed" && event.kind != "transition") return Ok{};
  update_last_state.bind(1, event.state);
  update_last_state.bind(2, mission_id);
  return update_last_state.run();
}

Status SqliteMissionStore::Impl::write(RowBinder& b, const CaptureRecord& r) {
  b << r.capture_index << r.t_s << r.wall_time_utc << r.pose.east_m << r.pose.north_m
    << r.pose.altitude_m << r.pose.yaw_deg << r.pose.roll_deg << r.pose.pitch_deg << r.pose.tether_m
    << r.left_png << r.right_png << r.cloud_blob << r.reference_camera_right_m;
  return Ok{};
}

Status SqliteMissionStore::Impl::write(RowBinder& b, const AnalysisRecord& r) {
  b << r.capture_index << r.t_s << r.params_json << r.result_json;
  return Ok{};
}

Status SqliteMissionStore::Impl::write(RowBinder& b, const TrackSampleRecord& r) {
  b << r.t_s << r.detected << r.range_m << r.offset_x_m << r.offset_y_m << r.north_m << r.east_m
    << r.cell_row << r.cell_col << r.command_north_m << r.command_east_m;
  return Ok{};
}

Status SqliteMissionStore::Impl::write(RowBinder& b, const TelemetryRecord& r) {
  b << r.t_s << r.pose.east_m << r.pose.north_m << r.pose.altitude_m << r.pose.yaw_deg
    << r.pose.roll_deg << r.pose.pitch_deg << r.pose.tether_m << r.commanded_yaw_deg << r.link_ok
    << r.robot_on_ground << r.mode << r.guided << r.armed << r.heartbeat_age_s << r.message_rate_hz
    << r.loss_percent;
  return Ok{};
}

Status SqliteMissionStore::Impl::write(RowBinder& b, const FrameRecord& r) {
  b << r.t_s << r.jpeg;
  return Ok{};
}

SqliteStatement& SqliteMissionStore::Impl::insert_for(const QueuedRecord& item) {
  switch (item.record.index()) {
    case 1:
      return insert_capture;
    case 2:
      return insert_analysis;
    case 3:
      return insert_track_sample;
    case 4:
      return insert_telemetry;
    default:
      return insert_frame;
  }
}

namespace {
const char* table_of(const QueuedRecord& item) {
  static const char* names[] = {"events",        "captures",  "analyses",
                                "track_samples", "telemetry", "frames"};
  return names[item.record.index()];
}
}  // namespace

Status SqliteMissionStore::Impl::write_record(const QueuedRecord& item, Tips& tips) {
  auto tip = chain_tip(item.mission_id, tips);
  if (!tip) return tip.error();
  const auto seq = static_cast<std::int64_t>(item.seq);
  if (const auto* event = std::get_if<EventRecord>(&item.record)) {
    if (Status st = write_event(item.mission_id, item.seq, *event, *tip); !st) return st;
    tips[item.mission_id] = std::move(*tip);
    return Ok{};
  }
  SqliteStatement& s = insert_for(item);
  s.bind(1, item.mission_id);
  s.bind(2, seq);
  RowBinder b(s, record_link(table_of(item), tip->tag, item.mission_id, seq));
  std::visit(
      [&](const auto& r) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(r)>, EventRecord>) (void)write(b, r);
      },
      item.record);
  std::string tag;
  if (Status st = b.finish(tagger, tag); !st) return st;
  tip->tag = std::move(tag);
  ++tip->length;
  tips[item.mission_id] = std::move(*tip);
  return Ok{};
}

Status SqliteMissionStore::Impl::write_batch(const std::vector<QueuedRecord>& batch) {
  SqliteTransaction tx(db);
  if (auto st = tx.begin(); !st) return st;
  // Chain tips advanced inside this transaction; kept only if it commits.
  Tips tips;
  for (const QueuedRecord& item : batch)
    if (Status st = write_record(item, tips); !st) return st;
  for (const auto& [mission_id, tip] : tips)
    if (Status st = store_tip(mission_id, tip); !st) return st;
  if (auto st = tx.commit(); !st) return st;
  for (auto& [mission_id, tip] : tips) chain_tips[mission_id] = std::move(tip);
  return Ok{};
}

void SqliteMissionStore::Impl::run_writer() {
  double backoff_s = options.retry_initial_s;
  const std::size_t max_records = static_cast<std::size_t>(std::max(1, options.max_batch_records));
  std::unique_lock<std::mutex> lock(queue_mutex);
  for (;;) {
    work_cv.wait(lock, [&] { return stopping || !queue.empty(); });
    if (stopping) return;

    std::vector<QueuedRecord> batch;
    std::size_t bytes = 0;
    while (!queue.empty() && batch.size() < max_records && bytes < kMaxBatchBytes) {
      bytes += payload_bytes(queue.front());
      batch.push_back(std::move(queue.front()));
      queue.pop_front();
    }
    lock.unlock();
    Status written = Ok{};
    {
      std::lock_guard<std::mutex> db_lock(db_mutex);
      written = write_batch(batch);
    }
    lock.lock();

    if (written) {
      durable.store(batch.back().seq);
      last_error.clear();
      failing_since.reset();
      backoff_s = options.retry_initial_s;
      durable_cv.notify_all();
      continue;
    }
    // Keep every record, in order, at the front of the queue and retry.
    for (auto it = batch.rbegin(); it != batch.rend(); ++it) queue.push_front(std::move(*it));
    if (!failing_since) failing_since = std::chrono::steady_clock::now();
    last_error = written.error().message + " (" + std::to_string(queue.size()) +
                 " records queued; retrying)";
    work_cv.wait_for(lock, seconds(backoff_s), [&] { return stopping; });
    backoff_s = std::min(backoff_s * 2, options.retry_max_s);
  }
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
