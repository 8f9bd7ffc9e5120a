// MissionStore: where a mission puts its records the moment they happen.
// The archive (db/) implements it with SQLite; tests use an in-memory one.
#pragma once

#include <cstdint>

#include "engine/common/expected.h"
#include "mission/mission_records.h"

namespace nadir {

class MissionStore {
 public:
  virtual ~MissionStore() = default;

  // Opens a new mission; its id is used by every later record.
  virtual Expected<std::int64_t> begin_mission(const MissionInfo& info) = 0;
  // Marks the mission ended: outcome "completed", "aborted" or "interrupted".
  virtual Status end_mission(std::int64_t mission_id, const std::string& outcome,
                             const std::string& wall_time_utc) = 0;

  // These queue the record and return at once (never block a frame loop).
  // Each returns a sequence number; durable_sequence() tells how far the
  // records are safely on disk.
  virtual std::uint64_t record_event(std::int64_t mission_id, const EventRecord& event) = 0;
  virtual std::uint64_t record_capture(std::int64_t mission_id, const CaptureRecord& capture) = 0;
  virtual std::uint64_t record_analysis(std::int64_t mission_id,
                                        const AnalysisRecord& analysis) = 0;
  virtual std::uint64_t record_track_sample(std::int64_t mission_id,
                                            const TrackSampleRecord& sample) = 0;
  virtual std::uint64_t record_telemetry(std::int64_t mission_id,
                                         const TelemetryRecord& telemetry) = 0;
  virtual std::uint64_t record_frame(std::int64_t mission_id, const FrameRecord& frame) = 0;

  // Highest sequence number committed to disk (all lower ones are too).
  virtual std::uint64_t durable_sequence() const = 0;
  // Blocks until everything queued so far is committed (shutdown, tests).
  virtual Status flush() = 0;
  // The last write error, if any (a full disk, a locked file); empty if none.
  // The store keeps retrying: nothing queued is dropped.
  virtual std::string last_error() const = 0;
  // How long writes have been failing without a success in between (s, by
  // the wall clock); 0 while they succeed. The mission stops past a limit.
  virtual double write_failing_s() const = 0;
};

}  // namespace nadir
