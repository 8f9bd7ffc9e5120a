// The inside of SqliteMissionStore, shared by its two source files: the
// store's public calls (sqlite_mission_store.cpp) and the writer thread that
// commits the queued rows (sqlite_store_writer.cpp). Not a public header.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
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
#include "db/sqlite_mission_store.h"

namespace nadir {

namespace store_detail {

struct QueuedRecord {
  std::uint64_t seq = 0;
  std::int64_t mission_id = 0;
  std::variant<EventRecord, CaptureRecord, AnalysisRecord, TrackSampleRecord, TelemetryRecord,
               FrameRecord>
      record;
};

inline std::size_t payload_bytes(const QueuedRecord& item) {
  if (const auto* capture = std::get_if<CaptureRecord>(&item.record))
    return capture->left_png.size() + capture->right_png.size() + capture->cloud_blob.size();
  if (const auto* frame = std::get_if<FrameRecord>(&item.record)) return frame->jpeg.size();
  return 256;
}

// A batch stops growing past this many blob bytes (one capture may exceed it).
constexpr std::size_t kMaxBatchBytes = 32u << 20;

// How long end_mission waits for the queue while writes are failing.
constexpr double kFailingFlushS = 2.0;

inline std::chrono::duration<double> seconds(double s) { return std::chrono::duration<double>(s); }

inline std::string format_seconds(double s) {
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
  // A column added by a later schema (RecordTable::first_late_column): NaN
  // is stored as NULL and left out of the link.
  RowBinder& late(double v) {
    stmt_.bind(next_++, v);
    if (!std::isnan(v)) link_.add(v);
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

}  // namespace store_detail

struct SqliteMissionStore::Impl {
  using QueuedRecord = store_detail::QueuedRecord;
  using RowBinder = store_detail::RowBinder;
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

}  // namespace nadir
