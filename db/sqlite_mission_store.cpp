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
#include <thread>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <variant>
#include <vector>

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

std::chrono::duration<double> seconds(double s) { return std::chrono::duration<double>(s); }

std::string format_seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", s);
  return text;
}

}  // namespace

struct SqliteMissionStore::Impl {
  SqliteStoreOptions options;
  SqliteConnection db;  // declared before the statements: it outlives them

  // Guards the connection: the writer holds it for one batch, begin/end_mission
  // for their one statement, so neither waits for the other's queue.
  std::mutex db_mutex;
  SqliteStatement insert_mission, end_mission, mission_exists, mission_head;
  SqliteStatement insert_event, update_mission_after_event;
  SqliteStatement insert_capture, insert_analysis, insert_track_sample, insert_telemetry,
      insert_frame;
  // Each mission's last event hash as committed (writer's cache of
  // missions.last_hash); guarded by db_mutex.
  std::unordered_map<std::int64_t, std::string> chain_heads;

  mutable std::mutex queue_mutex;
  std::condition_variable work_cv;     // the writer waits for records or stop
  std::condition_variable durable_cv;  // flush() waits for durable_sequence
  std::deque<QueuedRecord> queue;
  std::uint64_t next_seq = 1;
  std::atomic<std::uint64_t> durable{0};
  std::string last_error;
  std::unordered_set<std::int64_t> known_missions;
  bool stopping = false;
  std::thread writer;

  Status prepare_statements();
  void run_writer();
  Status write_batch(const std::vector<QueuedRecord>& batch);
  Status write_record(const QueuedRecord& item,
                      std::unordered_map<std::int64_t, std::string>& heads);
  Status write_event(std::int64_t mission_id, std::uint64_t seq, const EventRecord& event,
                     std::unordered_map<std::int64_t, std::string>& heads);
  Status write(std::int64_t mission_id, std::int64_t seq, const CaptureRecord& r);
  Status write(std::int64_t mission_id, std::int64_t seq, const AnalysisRecord& r);
  Status write(std::int64_t mission_id, std::int64_t seq, const TrackSampleRecord& r);
  Status write(std::int64_t mission_id, std::int64_t seq, const TelemetryRecord& r);
  Status write(std::int64_t mission_id, std::int64_t seq, const FrameRecord& r);
  Expected<std::string> chain_head(std::int64_t mission_id,
                                   const std::unordered_map<std::int64_t, std::string>& heads);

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
    const char* sql;
  };
  const Entry entries[] = {
      {&insert_mission,
       "INSERT INTO missions (name, operator, scene, seed, config_json, started_utc, last_state, "
       "last_hash) VALUES (?1, ?2, ?3, ?4, ?5, ?6, '', ?7)"},
      {&end_mission,
       "UPDATE missions SET ended_utc = ?1, outcome = ?2 WHERE id = ?3 AND ended_utc IS NULL"},
      {&mission_exists, "SELECT outcome FROM missions WHERE id = ?1"},
      {&mission_head, "SELECT last_hash FROM missions WHERE id = ?1"},
      {&insert_event,
       "INSERT INTO events (mission_id, seq, t_s, wall_time_utc, kind, state, text, data_json, "
       "prev_hash, hash) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)"},
      {&update_mission_after_event,
       "UPDATE missions SET last_hash = ?1, last_state = CASE WHEN ?2 IN ('state_changed', "
       "'transition') THEN ?3 "
       "ELSE last_state END WHERE id = ?4"},
      {&insert_capture,
       "INSERT INTO captures (mission_id, seq, capture_index, t_s, wall_time_utc, x_m, y_m, "
       "altitude_m, yaw_deg, roll_deg, pitch_deg, tether_m, left_png, right_png, cloud, "
       "reference_camera_right_m) VALUES "
       "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16)"},
      {&insert_analysis,
       "INSERT INTO analyses (mission_id, seq, capture_index, t_s, params_json, result_json) "
       "VALUES (?1, ?2, ?3, ?4, ?5, ?6)"},
      {&insert_track_sample,
       "INSERT INTO track_samples (mission_id, seq, t_s, detected, range_m, offset_x_m, "
       "offset_y_m, north_m, east_m, cell_row, cell_col, command_north_m, command_east_m) "
       "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)"},
      {&insert_telemetry,
       "INSERT INTO telemetry (mission_id, seq, t_s, east_m, north_m, altitude_m, yaw_deg, "
       "roll_deg, pitch_deg, tether_m, commanded_yaw_deg, link_ok, robot_on_ground, mode, guided, "
       "armed, heartbeat_age_s, message_rate_hz, loss_percent) VALUES "
       "(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19)"},
      {&insert_frame, "INSERT INTO frames (mission_id, seq, t_s, jpeg) VALUES (?1, ?2, ?3, ?4)"},
  };
  for (const Entry& entry : entries) {
    auto stmt = db.prepare(entry.sql);
    if (!stmt) return stmt.error();
    *entry.stmt = std::move(*stmt);
  }
  return Ok{};
}

Expected<std::string> SqliteMissionStore::Impl::chain_head(
    std::int64_t mission_id, const std::unordered_map<std::int64_t, std::string>& heads) {
  if (auto it = heads.find(mission_id); it != heads.end()) return it->second;
  if (auto it = chain_heads.find(mission_id); it != chain_heads.end()) return it->second;
  // A mission begun by an earlier process (resumed after a crash).
  mission_head.bind(1, mission_id);
  auto row = mission_head.step();
  if (!row) {
    mission_head.reset();
    return row.error();
  }
  std::string head = *row ? mission_head.column_text(0) : std::string();
  mission_head.reset();
  if (!*row) return Error{"mission " + std::to_string(mission_id) + " not found in " + db.path()};
  if (head.empty()) head = std::string(kChainGenesisHash);
  return head;
}

Status SqliteMissionStore::Impl::write_event(std::int64_t mission_id, std::uint64_t seq,
                                             const EventRecord& event,
                                             std::unordered_map<std::int64_t, std::string>& heads) {
  auto prev = chain_head(mission_id, heads);
  if (!prev) return prev.error();
  const std::string& kind = event.kind;
  std::string hash = event_hash({*prev, mission_id, seq, event.t_s, event.wall_time_utc, kind,
                                 event.state, event.text, event.data_json});
  SqliteStatement& s = insert_event;
  s.bind(1, mission_id);
  s.bind(2, static_cast<std::int64_t>(seq));
  s.bind(3, event.t_s);
  s.bind(4, event.wall_time_utc);
  s.bind(5, kind);
  s.bind(6, event.state);
  s.bind(7, event.text);
  s.bind(8, event.data_json);
  s.bind(9, *prev);
  s.bind(10, hash);
  if (auto st = s.run(); !st) return st;
  SqliteStatement& u = update_mission_after_event;
  u.bind(1, hash);
  u.bind(2, kind);
  u.bind(3, event.state);
  u.bind(4, mission_id);
  if (auto st = u.run(); !st) return st;
  heads[mission_id] = std::move(hash);
  return Ok{};
}

Status SqliteMissionStore::Impl::write(std::int64_t mission_id, std::int64_t seq,
                                       const CaptureRecord& r) {
  SqliteStatement& s = insert_capture;
  s.bind(1, mission_id);
  s.bind(2, seq);
  s.bind(3, static_cast<std::int64_t>(r.capture_index));
  s.bind(4, r.t_s);
  s.bind(5, r.wall_time_utc);
  s.bind(6, r.pose.east_m);
  s.bind(7, r.pose.north_m);
  s.bind(8, r.pose.altitude_m);
  s.bind(9, r.pose.yaw_deg);
  s.bind(10, r.pose.roll_deg);
  s.bind(11, r.pose.pitch_deg);
  s.bind(12, r.pose.tether_m);
  s.bind_blob(13, r.left_png);
  s.bind_blob(14, r.right_png);
  s.bind_blob(15, r.cloud_blob);
  s.bind(16, r.reference_camera_right_m);
  return s.run();
}

Status SqliteMissionStore::Impl::write(std::int64_t mission_id, std::int64_t seq,
                                       const AnalysisRecord& r) {
  SqliteStatement& s = insert_analysis;
  s.bind(1, mission_id);
  s.bind(2, seq);
  s.bind(3, static_cast<std::int64_t>(r.capture_index));
  s.bind(4, r.t_s);
  s.bind(5, r.params_json);
  s.bind(6, r.result_json);
  return s.run();
}

Status SqliteMissionStore::Impl::write(std::int64_t mission_id, std::int64_t seq,
                                       const TrackSampleRecord& r) {
  SqliteStatement& s = insert_track_sample;
  s.bind(1, mission_id);
  s.bind(2, seq);
  s.bind(3, r.t_s);
  s.bind(4, static_cast<std::int64_t>(r.detected ? 1 : 0));
  s.bind(5, r.range_m);
  s.bind(6, r.offset_x_m);
  s.bind(7, r.offset_y_m);
  s.bind(8, r.north_m);
  s.bind(9, r.east_m);
  s.bind(10, static_cast<std::int64_t>(r.cell_row));
  s.bind(11, static_cast<std::int64_t>(r.cell_col));
  s.bind(12, r.command_north_m);
  s.bind(13, r.command_east_m);
  return s.run();
}

Status SqliteMissionStore::Impl::write(std::int64_t mission_id, std::int64_t seq,
                                       const TelemetryRecord& r) {
  SqliteStatement& s = insert_telemetry;
  s.bind(1, mission_id);
  s.bind(2, seq);
  s.bind(3, r.t_s);
  s.bind(4, r.pose.east_m);
  s.bind(5, r.pose.north_m);
  s.bind(6, r.pose.altitude_m);
  s.bind(7, r.pose.yaw_deg);
  s.bind(8, r.pose.roll_deg);
  s.bind(9, r.pose.pitch_deg);
  s.bind(10, r.pose.tether_m);
  s.bind(11, r.commanded_yaw_deg);
  s.bind(12, static_cast<std::int64_t>(r.link_ok ? 1 : 0));
  s.bind(13, static_cast<std::int64_t>(r.robot_on_ground ? 1 : 0));
  s.bind(14, r.mode);
  s.bind(15, static_cast<std::int64_t>(r.guided ? 1 : 0));
  s.bind(16, static_cast<std::int64_t>(r.armed ? 1 : 0));
  s.bind(17, r.heartbeat_age_s);
  s.bind(18, r.message_rate_hz);
  s.bind(19, r.loss_percent);
  return s.run();
}

Status SqliteMissionStore::Impl::write(std::int64_t mission_id, std::int64_t seq,
                                       const FrameRecord& r) {
  SqliteStatement& s = insert_frame;
  s.bind(1, mission_id);
  s.bind(2, seq);
  s.bind(3, r.t_s);
  s.bind_blob(4, r.jpeg);
  return s.run();
}

Status SqliteMissionStore::Impl::write_record(
    const QueuedRecord& item, std::unordered_map<std::int64_t, std::string>& heads) {
  if (const auto* event = std::get_if<EventRecord>(&item.record))
    return write_event(item.mission_id, item.seq, *event, heads);
  return std::visit(
      [&](const auto& r) -> Status {
        if constexpr (std::is_same_v<std::decay_t<decltype(r)>, EventRecord>)
          return Ok{};  // written above
        else
          return write(item.mission_id, static_cast<std::int64_t>(item.seq), r);
      },
      item.record);
}

Status SqliteMissionStore::Impl::write_batch(const std::vector<QueuedRecord>& batch) {
  SqliteTransaction tx(db);
  if (auto st = tx.begin(); !st) return st;
  // Chain heads advanced inside this transaction; kept only if it commits.
  std::unordered_map<std::int64_t, std::string> heads;
  for (const QueuedRecord& item : batch)
    if (Status st = write_record(item, heads); !st) return st;
  if (auto st = tx.commit(); !st) return st;
  for (auto& [mission_id, head] : heads) chain_heads[mission_id] = std::move(head);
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
      backoff_s = options.retry_initial_s;
      durable_cv.notify_all();
      continue;
    }
    // Keep every record, in order, at the front of the queue and retry.
    for (auto it = batch.rbegin(); it != batch.rend(); ++it) queue.push_front(std::move(*it));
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
  if (auto st = prepare_archive_schema(c, configure); !st) return st.error();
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

Expected<std::int64_t> SqliteMissionStore::begin_mission(const MissionInfo& info) {
  Impl& m = *impl_;
  std::int64_t id = 0;
  {
    std::lock_guard<std::mutex> db_lock(m.db_mutex);
    SqliteStatement& s = m.insert_mission;
    s.bind(1, info.name);
    s.bind(2, info.operator_name);
    s.bind(3, info.scene);
    s.bind(4, static_cast<std::int64_t>(info.seed));  // the bits of the uint64
    s.bind(5, info.config_json);
    s.bind(6, info.wall_time_utc);
    s.bind(7, kChainGenesisHash);
    if (auto st = s.run(); !st)
      return Error{st.error().message + " (beginning mission '" + info.name + "')"};
    id = m.db.last_insert_rowid();
    m.chain_heads[id] = std::string(kChainGenesisHash);
  }
  std::lock_guard<std::mutex> lock(m.queue_mutex);
  m.known_missions.insert(id);
  return id;
}

Status SqliteMissionStore::end_mission(std::int64_t mission_id, const std::string& outcome,
                                       const std::string& wall_time_utc) {
  if (outcome != "completed" && outcome != "aborted" && outcome != "interrupted")
    return Error{impl_->db.path() + ": mission " + std::to_string(mission_id) +
                 ": outcome must be completed, aborted or interrupted, not '" + outcome + "'"};
  Impl& m = *impl_;
  // The outcome goes in after every record queued before it, so an ended
  // mission is a complete one (even if the process dies right after).
  if (auto st = flush(); !st)
    return Error{st.error().message + " (ending mission " + std::to_string(mission_id) + ")"};
  std::lock_guard<std::mutex> db_lock(m.db_mutex);
  SqliteStatement& s = m.end_mission;
  s.bind(1, wall_time_utc);
  s.bind(2, outcome);
  s.bind(3, mission_id);
  if (auto st = s.run(); !st)
    return Error{st.error().message + " (ending mission " + std::to_string(mission_id) + ")"};
  if (m.db.changes() == 1) return Ok{};

  SqliteStatement& q = m.mission_exists;
  q.bind(1, mission_id);
  auto row = q.step();
  const std::string previous = (row && *row) ? q.column_text(0) : std::string();
  q.reset();
  if (!row) return row.error();
  if (!*row) return Error{"mission " + std::to_string(mission_id) + " not found in " + m.db.path()};
  return Error{m.db.path() + ": mission " + std::to_string(mission_id) + " already ended (" +
               previous + ")"};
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

const std::string& SqliteMissionStore::path() const { return impl_->db.path(); }

}  // namespace nadir
