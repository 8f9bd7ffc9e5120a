// Schema creation and forward migrations of the archive (see archive_schema.h).
#include "db/archive_schema.h"

#include <string>
#include <vector>

#include "db/archive_chain.h"
#include "db/event_chain.h"
#include "db/events_chain_v2.h"

namespace nadir {

namespace {

// Version 1. Never edit: a change is a new migration step below.
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE missions (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  operator TEXT NOT NULL,
  scene TEXT NOT NULL,
  seed INTEGER NOT NULL,
  config_json TEXT NOT NULL,
  started_utc TEXT NOT NULL,
  ended_utc TEXT,
  outcome TEXT,
  last_state TEXT NOT NULL DEFAULT ''
);
CREATE TABLE events (
  id INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE,
  t_s REAL NOT NULL,
  wall_time_utc TEXT NOT NULL,
  kind TEXT NOT NULL,
  state TEXT NOT NULL,
  text TEXT NOT NULL,
  data_json TEXT NOT NULL
);
CREATE INDEX events_by_mission ON events(mission_id, seq);
CREATE TABLE captures (
  id INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE,
  capture_index INTEGER NOT NULL,
  t_s REAL NOT NULL,
  wall_time_utc TEXT NOT NULL,
  x_m REAL NOT NULL, y_m REAL NOT NULL, altitude_m REAL NOT NULL,
  yaw_deg REAL NOT NULL, roll_deg REAL NOT NULL, pitch_deg REAL NOT NULL,
  tether_m REAL NOT NULL,
  left_png BLOB NOT NULL,
  right_png BLOB NOT NULL,
  cloud BLOB NOT NULL
);
CREATE INDEX captures_by_mission ON captures(mission_id, seq);
CREATE TABLE analyses (
  id INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE,
  capture_index INTEGER NOT NULL,
  t_s REAL NOT NULL,
  params_json TEXT NOT NULL,
  result_json TEXT NOT NULL
);
CREATE INDEX analyses_by_mission ON analyses(mission_id, seq);
CREATE TABLE track_samples (
  id INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE,
  t_s REAL NOT NULL,
  detected INTEGER NOT NULL,
  range_m REAL NOT NULL,
  offset_x_m REAL NOT NULL, offset_y_m REAL NOT NULL,
  north_m REAL NOT NULL, east_m REAL NOT NULL,
  cell_row INTEGER NOT NULL, cell_col INTEGER NOT NULL,
  command_north_m REAL NOT NULL, command_east_m REAL NOT NULL
);
CREATE INDEX track_samples_by_mission ON track_samples(mission_id, seq);
)sql";

const std::vector<std::string>& nadir_tables() {
  static const std::vector<std::string> tables = {"missions", "events", "captures", "analyses",
                                                  "track_samples"};
  return tables;
}

Status create_v1(SqliteConnection& db) {
  if (auto st = db.exec(kSchemaV1); !st) return st;
  if (auto st = db.exec("PRAGMA application_id = " + std::to_string(kArchiveApplicationId)); !st)
    return st;
  return db.exec("PRAGMA user_version = 1");
}

// v1 -> v2: the hash chain. Existing events are chained in seq order per
// mission, so a migrated archive verifies like a new one.
Status migrate_v1_to_v2(SqliteConnection& db) {
  if (auto st = db.exec("ALTER TABLE events ADD COLUMN prev_hash TEXT NOT NULL DEFAULT '';"
                        "ALTER TABLE events ADD COLUMN hash TEXT NOT NULL DEFAULT '';"
                        "ALTER TABLE missions ADD COLUMN last_hash TEXT NOT NULL DEFAULT '';");
      !st)
    return st;
  if (auto st = db.exec("UPDATE missions SET last_hash = '" + std::string(kChainGenesisHash) + "'");
      !st)
    return st;

  struct Row {
    std::int64_t id, mission_id;
    std::uint64_t seq;
    double t_s;
    std::string wall, kind, state, text, data;
  };
  std::vector<Row> rows;
  {
    auto select = db.prepare(
        "SELECT id, mission_id, seq, t_s, wall_time_utc, kind, state, text, data_json "
        "FROM events ORDER BY mission_id, seq");
    if (!select) return select.error();
    for (;;) {
      auto row = select->step();
      if (!row) return row.error();
      if (!*row) break;
      rows.push_back({select->column_int64(0), select->column_int64(1),
                      static_cast<std::uint64_t>(select->column_int64(2)), select->column_double(3),
                      select->column_text(4), select->column_text(5), select->column_text(6),
                      select->column_text(7), select->column_text(8)});
    }
  }
  auto update_event = db.prepare("UPDATE events SET prev_hash = ?1, hash = ?2 WHERE id = ?3");
  if (!update_event) return update_event.error();
  auto update_mission = db.prepare("UPDATE missions SET last_hash = ?1 WHERE id = ?2");
  if (!update_mission) return update_mission.error();

  std::string prev(kChainGenesisHash);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    if (i == 0 || rows[i - 1].mission_id != r.mission_id) prev = std::string(kChainGenesisHash);
    const std::string hash =
        event_hash({prev, r.mission_id, r.seq, r.t_s, r.wall, r.kind, r.state, r.text, r.data});
    update_event->bind(1, prev);
    update_event->bind(2, hash);
    update_event->bind(3, r.id);
    if (auto st = update_event->run(); !st) return st;
    prev = hash;
    if (i + 1 == rows.size() || rows[i + 1].mission_id != r.mission_id) {
      update_mission->bind(1, prev);
      update_mission->bind(2, r.mission_id);
      if (auto st = update_mission->run(); !st) return st;
    }
  }
  return db.exec("PRAGMA user_version = 2");
}

// v2 -> v3: the replay's telemetry and frames, and where each capture's
// reference camera sat (from the simulated scene's baseline; real rigs
// recorded before v3 had none).
constexpr const char* kMigrateV2ToV3 = R"sql(
CREATE TABLE telemetry (
  id INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE,
  t_s REAL NOT NULL,
  east_m REAL NOT NULL, north_m REAL NOT NULL, altitude_m REAL NOT NULL,
  yaw_deg REAL NOT NULL, roll_deg REAL NOT NULL, pitch_deg REAL NOT NULL,
  tether_m REAL NOT NULL,
  commanded_yaw_deg REAL NOT NULL,
  link_ok INTEGER NOT NULL,
  robot_on_ground INTEGER NOT NULL,
  mode TEXT NOT NULL,
  guided INTEGER NOT NULL,
  armed INTEGER NOT NULL,
  heartbeat_age_s REAL NOT NULL,
  message_rate_hz REAL NOT NULL,
  loss_percent REAL NOT NULL
);
CREATE INDEX telemetry_by_mission ON telemetry(mission_id, seq);
CREATE TABLE frames (
  id INTEGER PRIMARY KEY,
  mission_id INTEGER NOT NULL REFERENCES missions(id),
  seq INTEGER NOT NULL UNIQUE,
  t_s REAL NOT NULL,
  jpeg BLOB NOT NULL
);
CREATE INDEX frames_by_mission ON frames(mission_id, seq);
ALTER TABLE captures ADD COLUMN reference_camera_right_m REAL NOT NULL DEFAULT 0;
UPDATE captures SET reference_camera_right_m = -0.5 * COALESCE((
  SELECT CASE WHEN json_valid(m.config_json)
              THEN json_extract(m.config_json, '$.scene.stereo.baseline_m') END
  FROM missions m WHERE m.id = captures.mission_id), 0);
)sql";

struct Identity {
  std::int64_t application_id = 0;
  std::int64_t user_version = 0;
  std::int64_t table_count = 0;   // all tables
  std::int64_t nadir_tables = 0;  // of those, the ones an archive has
};

Expected<Identity> identify(SqliteConnection& db) {
  Identity id;
  // The first read of the file: a non-SQLite file fails here.
  auto app = db.query_int("PRAGMA application_id");
  if (!app) {
    const int code = db.last_error_code() & 0xff;
    if (code == SQLITE_NOTADB || code == SQLITE_CORRUPT)
      return Error{db.path() + ": not a SQLite database (" + sqlite3_errstr(code) + ")"};
    return app.error();
  }
  id.application_id = *app;
  auto version = db.query_int("PRAGMA user_version");
  if (!version) return version.error();
  id.user_version = *version;
  auto tables = db.query_int("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'");
  if (!tables) return tables.error();
  id.table_count = *tables;
  auto ours = db.query_int(
      "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name IN "
      "('missions', 'events', 'captures', 'analyses', 'track_samples')");
  if (!ours) return ours.error();
  id.nadir_tables = *ours;
  return id;
}

// The refusals the writer and the reader share.
Status check_identity(const SqliteConnection& db, const Identity& id) {
  if (id.application_id != kArchiveApplicationId || id.user_version == 0 ||
      id.nadir_tables != static_cast<std::int64_t>(nadir_tables().size())) {
    if (id.nadir_tables == 0)
      return Error{db.path() + ": not a Nadir archive (no 'missions' table)"};
    return Error{db.path() + ": not a Nadir archive (foreign SQLite database, application_id " +
                 std::to_string(id.application_id) + ", user_version " +
                 std::to_string(id.user_version) + ")"};
  }
  if (id.user_version > kArchiveSchemaVersion)
    return Error{db.path() + ": archive schema version " + std::to_string(id.user_version) +
                 " is newer than this build knows (" + std::to_string(kArchiveSchemaVersion) +
                 "); use a newer Nadir"};
  return Ok{};
}

// v2 -> v3 chains every table as it stands, so schema 2's events chain is
// checked first: an edit made under schema 2 must not be sealed in.
Status migrate_v2_to_v3(SqliteConnection& db, const ChainTagger& tagger) {
  auto old_chain = verify_events_chain_v2(db, std::nullopt);
  if (!old_chain) return old_chain.error();
  if (const auto& b = old_chain->first_break)
    return Error{db.path() + ": its schema 2 chain is broken" + chain_break_location(*b) + ": " +
                 b->problem +
                 "; it is not migrated (that would seal the edit in); nadir-cli "
                 "verify reads it as it is"};
  if (auto st = db.exec(kMigrateV2ToV3); !st) return st;
  if (auto st = add_archive_chain(db, tagger); !st) return st;
  return db.exec("PRAGMA user_version = 3");
}

// v3 -> v4: the robot's heading in every tracking sample (unknown before).
Status migrate_v3_to_v4(SqliteConnection& db) {
  if (auto st = db.exec("ALTER TABLE track_samples ADD COLUMN heading_deg REAL"); !st) return st;
  return db.exec("PRAGMA user_version = 4");
}

}  // namespace

Status prepare_archive_schema(SqliteConnection& db, const std::function<Status()>& configure,
                              const ChainTagger& tagger) {
  auto id = identify(db);
  if (!id) return id.error();
  const bool empty = id->user_version == 0 && id->table_count == 0 && id->application_id == 0;
  if (!empty) {
    if (auto st = check_identity(db, *id); !st) return st;
  }
  if (auto st = configure(); !st) return st;
  if (empty) {
    SqliteTransaction tx(db);
    if (auto st = tx.begin(); !st) return st;
    // Someone else may have created it between our look and the lock.
    auto again = db.query_int("PRAGMA user_version");
    if (!again) return again.error();
    if (*again == 0) {
      // Created and migrated in one transaction: a reader never sees a new
      // archive at an older schema than the one it is recorded in.
      if (auto st = create_v1(db); !st) return Error{st.error().message + " (creating the schema)"};
      if (auto st = migrate_v1_to_v2(db); !st)
        return Error{st.error().message + " (creating the schema)"};
      if (auto st = migrate_v2_to_v3(db, tagger); !st)
        return Error{st.error().message + " (creating the schema)"};
      if (auto st = migrate_v3_to_v4(db); !st)
        return Error{st.error().message + " (creating the schema)"};
    }
    if (auto st = tx.commit(); !st) return st;
    id = identify(db);
    if (!id) return id.error();
  }
  if (auto st = check_identity(db, *id); !st) return st;

  for (auto version = id->user_version; version < kArchiveSchemaVersion;) {
    SqliteTransaction tx(db);
    if (auto st = tx.begin(); !st) return st;
    auto current = db.query_int("PRAGMA user_version");
    if (!current) return current.error();
    version = *current;
    if (version >= kArchiveSchemaVersion) break;  // another writer migrated it
    Status step =
        Error{db.path() + ": no migration from schema version " + std::to_string(version)};
    if (version == 1) step = migrate_v1_to_v2(db);
    if (version == 2) step = migrate_v2_to_v3(db, tagger);
    if (version == 3) step = migrate_v3_to_v4(db);
    if (!step)
      return Error{step.error().message + " (migrating schema version " + std::to_string(version) +
                   " to " + std::to_string(version + 1) + ")"};
    if (auto st = tx.commit(); !st) return st;
    ++version;
  }
  return Ok{};
}

Expected<int> check_archive_schema(SqliteConnection& db) {
  auto id = identify(db);
  if (!id) return id.error();
  if (auto st = check_identity(db, *id); !st) return st.error();
  if (id->user_version < kOldestReadableSchemaVersion)
    return Error{db.path() + ": archive schema version " + std::to_string(id->user_version) +
                 " is older than this build reads (" +
                 std::to_string(kOldestReadableSchemaVersion) +
                 "); open it for recording once (nadir-cli mission --resume or the console) to "
                 "migrate it"};
  return static_cast<int>(id->user_version);
}

}  // namespace nadir
