// The archive's schema: its version, how a new file gets it, how an older
// file is migrated forward, and how a reader recognises a Nadir archive.
// Internal to db/ (takes a SqliteConnection).
#pragma once

#include <cstdint>
#include <functional>

#include "db/digest.h"
#include "db/sqlite_connection.h"
#include "engine/common/expected.h"

namespace nadir {

// PRAGMA user_version. History:
//   1  missions, events, captures, analyses, track_samples (every record row
//      carries the store's sequence number `seq`, unique across the archive)
//   2  the hash chain: events.prev_hash, events.hash, missions.last_hash
//      (the migration computes the chain for the events a v1 file holds)
//   3  typed events (the kind column names the event type; data_json has
//      "v": 2), the telemetry and frames tables,
//      captures.reference_camera_right_m (migrated from the scene's baseline),
//      and the chain over every row of every table (archive_chain.h: a hash
//      column on every record table, missions.genesis_hash / chain_tip /
//      chain_length, the archive_chain table; optionally keyed).
//      Version 2 files are read as they are (their events are read by
//      mission/legacy_events.h); they are migrated when opened for recording.
//   4  track_samples.heading_deg (the robot's heading from the tag; NULL in
//      rows recorded before, which keep their hashes: RecordTable::
//      first_late_column)
inline constexpr int kArchiveSchemaVersion = 4;
// The oldest version a reader still reads.
inline constexpr int kOldestReadableSchemaVersion = 2;

// PRAGMA application_id: "NADR", so a foreign SQLite file is recognised.
inline constexpr std::int32_t kArchiveApplicationId = 0x4E414452;

// For the writer: an empty file gets the current schema (created as v1, then
// migrated, so the migration path runs on every new archive); an older
// archive is migrated step by step, each step one transaction. Refuses a
// foreign database or a newer schema without touching the file.
// `configure` runs once the file is known to be empty or a Nadir archive,
// before anything is written (the journal mode is set there).
// `tagger` chains the rows already in an older file (with the recorder's key).
Status prepare_archive_schema(SqliteConnection& db, const std::function<Status()>& configure,
                              const ChainTagger& tagger);

// For a read-only reader: the file is a Nadir archive of a version it reads.
// Returns that version.
Expected<int> check_archive_schema(SqliteConnection& db);

}  // namespace nadir
