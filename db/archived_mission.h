// What the archive holds about a mission, as ArchiveReader returns it: a
// summary for lists, and the whole mission for replay and export.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mission/mission_records.h"

namespace nadir {

// One line of `nadir-cli missions`.
struct MissionSummary {
  std::int64_t id = 0;
  std::string name;
  std::string operator_name;
  std::string scene;
  std::string started_utc;
  std::string ended_utc;  // empty while not ended
  // Mission time covered by its records: the largest t_s of any event,
  // capture, analysis or track sample (0 when it has none).
  double duration_s = 0;
  // "completed", "aborted", "interrupted", or "in progress" while not ended
  // (also a mission whose recorder was killed: it stays "in progress" until
  // resumed or closed as interrupted).
  std::string outcome;
  std::string last_state;  // state of its last state change ("" if none)
  int warning_count = 0;   // its Alarm events
};

struct ArchivedEvent {
  std::int64_t id = 0;    // events.id
  std::uint64_t seq = 0;  // the store's sequence number
  EventRecord event;
  std::string prev_hash, hash;
};

// Everything needed to rebuild a mission. Each vector is in recording order
// (sequence number); `seqs` of captures etc. let a timeline interleave them.
struct ArchivedMission {
  std::int64_t id = 0;
  MissionInfo info;
  std::string ended_utc;
  std::string outcome;  // as in MissionSummary
  std::string last_state;
  std::vector<ArchivedEvent> events;
  std::vector<CaptureRecord> captures;
  std::vector<std::uint64_t> capture_seqs;
  std::vector<AnalysisRecord> analyses;
  std::vector<std::uint64_t> analysis_seqs;
  std::vector<TrackSampleRecord> track_samples;
  std::vector<std::uint64_t> track_sample_seqs;
  std::vector<TelemetryRecord> telemetry;
  std::vector<std::uint64_t> telemetry_seqs;
  std::vector<FrameRecord> frames;  // empty JPEGs when loaded without blobs
  std::vector<std::uint64_t> frame_seqs;
  int schema_version = 0;  // of the file it came from
};

}  // namespace nadir
