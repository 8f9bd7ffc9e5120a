// SqliteMissionStore's writer thread: prepared statements, one batch of
// queued rows per transaction, each row bound and chained as it is written.
#include "db/sqlite_store_impl.h"

namespace nadir {

using namespace store_detail;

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
    tip.ended = mission_row_ended(mission_chain, 2, 3);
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
  b.late(r.heading_deg);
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

}  // namespace nadir
