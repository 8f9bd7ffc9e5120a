// SqliteMissionStore: the MissionStore that records a mission into a SQLite
// archive file, off the caller's thread, and survives `kill -9`.
//
// Durability. record_*() only queue the record and return its sequence
// number; one writer thread commits whatever is queued (one transaction per
// small batch, within milliseconds) and then advances durable_sequence().
// The file is in WAL mode with synchronous=NORMAL: a commit has reached the
// operating system when it returns, so it survives the process being killed
// at any moment (kill -9, a crash, an abort). After such a kill:
//   - nothing with a sequence number <= the last durable_sequence() the
//     process saw is lost, and the file passes PRAGMA integrity_check;
//   - records still queued (sequence > durable_sequence()) are lost: they
//     were never reported as stored. The console should show an operator
//     only what durable_sequence() covers, or accept losing the last few ms.
// A power cut or OS crash (not a process kill) can additionally lose the
// last commits unless `synchronous_full` is set (each commit then waits for
// fsync); it never corrupts the file.
//
// Failures. If a write fails (disk full, an I/O error, the file locked beyond
// the busy timeout, a read-only file), the records stay queued in order,
// last_error() says why, and the writer retries with backoff; nothing is
// dropped, and nothing is reported durable that is not. The queue is in
// memory and unbounded while the disk keeps failing: the mission's driver
// decides when to stop (write_failing_s()).
//
// One recorder per archive file: open() takes the archive's lock
// (archive_lock.h) and a second recorder, in this or another process, is
// refused at once. Any number of ArchiveReaders (read-only, other processes
// too) may read it while it records; they never take the lock.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/common/expected.h"
#include "mission/mission_store.h"

namespace nadir {

struct SqliteStoreOptions {
  int busy_timeout_ms = 5000;      // how long one attempt waits for a lock
  bool synchronous_full = false;   // fsync every commit: survive power loss too
  int max_batch_records = 256;     // per transaction
  double retry_initial_s = 0.01;   // backoff after a failed write, doubling...
  double retry_max_s = 1.0;        // ...up to this
  double flush_timeout_s = 30;     // flush()
  double shutdown_timeout_s = 10;  // the destructor's flush before it gives up
  // The archive's HMAC key (the bytes of a key file; empty: unkeyed). An
  // archive is keyed or not from its creation; a recorder must bring the
  // same key (see archive_chain.h).
  std::string key;
  // Fault injection: caps the file at this many pages (PRAGMA
  // max_page_count), so a test sees the writes fail as on a full disk. 0: none.
  std::int64_t max_page_count = 0;
};

// The recorders' options (nadir-cli mission, the console): the defaults, a
// 2 s shutdown wait (each flushes itself first), and max_page_count from
// NADIR_TEST_ARCHIVE_MAX_PAGES=N when it is set (the full-disk tests of both).
SqliteStoreOptions recorder_store_options();

class SqliteMissionStore final : public MissionStore {
 public:
  // Opens or creates the archive at `path` (":memory:" for tests), creating
  // the schema or migrating an older one. Refuses (without writing to it) a
  // file that is not SQLite, a foreign SQLite database, or a newer schema.
  static Expected<std::unique_ptr<SqliteMissionStore>> open(const std::string& path,
                                                            const SqliteStoreOptions& options = {});

  // Flushes (up to shutdown_timeout_s) and stops the writer thread.
  ~SqliteMissionStore() override;
  SqliteMissionStore(const SqliteMissionStore&) = delete;
  SqliteMissionStore& operator=(const SqliteMissionStore&) = delete;

  // Synchronous (a single short transaction) but never waits for the queue.
  Expected<std::int64_t> begin_mission(const MissionInfo& info) override;
  // outcome: "completed", "aborted" or "interrupted". First flushes the
  // queue (so the mission's records all precede its end), then one short
  // transaction. Errors for an unknown or already-ended mission, or when the
  // flush times out (the mission then stays open; call again). To resume a mission after a crash,
  // simply keep recording with its id (ArchiveReader tells its last_state).
  Status end_mission(std::int64_t mission_id, const std::string& outcome,
                     const std::string& wall_time_utc) override;

  // Sequence numbers are unique across the archive and increase across
  // restarts (a reopened store continues after the highest one stored), in
  // the order of the calls. A record for a mission id this archive does not
  // hold is refused: it returns 0 and sets last_error().
  std::uint64_t record_event(std::int64_t mission_id, const EventRecord& event) override;
  std::uint64_t record_capture(std::int64_t mission_id, const CaptureRecord& capture) override;
  std::uint64_t record_analysis(std::int64_t mission_id, const AnalysisRecord& analysis) override;
  std::uint64_t record_track_sample(std::int64_t mission_id,
                                    const TrackSampleRecord& sample) override;
  std::uint64_t record_telemetry(std::int64_t mission_id,
                                 const TelemetryRecord& telemetry) override;
  std::uint64_t record_frame(std::int64_t mission_id, const FrameRecord& frame) override;

  std::uint64_t durable_sequence() const override;
  // Waits up to flush_timeout_s; an Error names the file, the records still
  // queued and the last write error.
  Status flush() override;
  Status flush_for(double timeout_s);
  // Empty again once a retry succeeds.
  std::string last_error() const override;

  std::size_t queued_records() const;
  // How long writes have been failing without a success in between, in
  // seconds of wall time (0: the last write succeeded).
  double write_failing_s() const override;
  const std::string& path() const;

 private:
  struct Impl;
  explicit SqliteMissionStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace nadir
