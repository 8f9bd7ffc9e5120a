// ArchiveReader: read-only queries over the archive, and the hash-chain check.
#include "db/archive_reader.h"

#include <unistd.h>

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string_view>

#include "db/archive_schema.h"
#include "db/archive_verifier.h"
#include "db/events_chain_v2.h"
#include "db/sqlite_connection.h"

namespace nadir {

namespace {

std::string outcome_or_in_progress(const SqliteStatement& s, int column) {
  return s.column_is_null(column) ? std::string("in progress") : s.column_text(column);
}

// -baseline/2 of the scene in the mission's configuration (0 if none).
double legacy_reference_camera_right_m(const MissionInfo& info) {
  const auto config = nlohmann::json::parse(info.config_json, nullptr, false);
  const nlohmann::json* baseline = nullptr;
  if (config.is_object() && config.contains("scene") && config["scene"].is_object() &&
      config["scene"].contains("stereo") && config["scene"]["stereo"].is_object() &&
      config["scene"]["stereo"].contains("baseline_m"))
    baseline = &config["scene"]["stereo"]["baseline_m"];
  return baseline && baseline->is_number() ? -0.5 * baseline->get<double>() : 0.0;
}

}  // namespace

struct ArchiveReader::Impl {
  SqliteConnection db;
  int schema_version = 0;

  // Runs `each` for every row of a prepared query; `bind` sets parameters.
  template <typename Bind, typename Each>
  Status for_each_row(const char* sql, Bind bind, Each each) {
    auto stmt = db.prepare(sql);
    if (!stmt) return stmt.error();
    bind(*stmt);
    for (;;) {
      auto row = stmt->step();
      if (!row) return row.error();
      if (!*row) return Ok{};
      each(*stmt);
    }
  }

  Status load_captures(std::int64_t mission_id, bool with_blobs, ArchivedMission& m);
  Status load_analyses(std::int64_t mission_id, ArchivedMission& m);
  Status load_track_samples(std::int64_t mission_id, ArchivedMission& m);
  Status load_telemetry(std::int64_t mission_id, ArchivedMission& m);
  Status load_frames(std::int64_t mission_id, bool with_blobs, ArchivedMission& m);
};

ArchiveReader::ArchiveReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ArchiveReader::ArchiveReader(ArchiveReader&&) noexcept = default;
ArchiveReader& ArchiveReader::operator=(ArchiveReader&&) noexcept = default;
ArchiveReader::~ArchiveReader() = default;

const std::string& ArchiveReader::path() const { return impl_->db.path(); }

Expected<ArchiveReader> ArchiveReader::open(const std::string& path, int busy_timeout_ms) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": no such archive"};
  if (std::filesystem::is_directory(path, ec))
    return Error{path + ": is a directory, not an archive"};
  // A WAL archive is read through its -shm file, which a reader must be
  // able to create. In a directory nobody may write, no recorder can be
  // writing (it could not create its -wal), so the file is read as immutable.
  SqliteConnection::Settings settings{true, busy_timeout_ms, false};
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::string dir_name = dir.empty() ? std::string(".") : dir.string();
  if (::access(dir_name.c_str(), W_OK) != 0 && !std::filesystem::exists(path + "-wal", ec))
    settings.immutable = true;
  auto db = SqliteConnection::open(path, settings);
  if (!db) return db.error();
  auto impl = std::make_unique<Impl>();
  impl->db = std::move(*db);
  auto version = check_archive_schema(impl->db);
  if (!version) return version.error();
  impl->schema_version = *version;
  return ArchiveReader(std::move(impl));
}

Expected<std::vector<MissionSummary>> ArchiveReader::list_missions() {
  SqliteTransaction tx(impl_->db);  // one snapshot for the whole list
  if (auto st = tx.begin(SqliteTransaction::Kind::Read); !st) return st.error();
  std::vector<MissionSummary> missions;
  auto st = impl_->for_each_row(
      "SELECT m.id, m.name, m.operator, m.scene, m.started_utc, m.ended_utc, m.outcome, "
      "m.last_state, "
      "(SELECT COUNT(*) FROM events e WHERE e.mission_id = m.id AND e.kind IN ('alarm', "
      "'alarm_raised')), "
      "MAX(COALESCE((SELECT MAX(t_s) FROM events WHERE mission_id = m.id), 0), "
      "    COALESCE((SELECT MAX(t_s) FROM captures WHERE mission_id = m.id), 0), "
      "    COALESCE((SELECT MAX(t_s) FROM analyses WHERE mission_id = m.id), 0), "
      "    COALESCE((SELECT MAX(t_s) FROM track_samples WHERE mission_id = m.id), 0)) "
      "FROM missions m ORDER BY m.id",
      [](SqliteStatement&) {},
      [&](const SqliteStatement& s) {
        MissionSummary m;
        m.id = s.column_int64(0);
        m.name = s.column_text(1);
        m.operator_name = s.column_text(2);
        m.scene = s.column_text(3);
        m.started_utc = s.column_text(4);
        m.ended_utc = s.column_text(5);
        m.outcome = outcome_or_in_progress(s, 6);
        m.last_state = s.column_text(7);
        m.warning_count = static_cast<int>(s.column_int64(8));
        m.duration_s = s.column_double(9);
        missions.push_back(std::move(m));
      });
  if (!st) return st.error();
  return missions;
}

Expected<ArchivedMission> ArchiveReader::load_mission(std::int64_t mission_id, bool with_blobs) {
  Impl& r = *impl_;
  SqliteTransaction tx(r.db);  // events, captures... from one snapshot
  if (auto st = tx.begin(SqliteTransaction::Kind::Read); !st) return st.error();
  const auto bind_id = [mission_id](SqliteStatement& s) { s.bind(1, mission_id); };

  ArchivedMission m;
  m.schema_version = r.schema_version;
  bool found = false;
  auto st = r.for_each_row(
      "SELECT id, name, operator, scene, seed, config_json, started_utc, ended_utc, outcome, "
      "last_state FROM missions WHERE id = ?1",
      bind_id, [&](const SqliteStatement& s) {
        found = true;
        m.id = s.column_int64(0);
        m.info.name = s.column_text(1);
        m.info.operator_name = s.column_text(2);
        m.info.scene = s.column_text(3);
        m.info.seed = static_cast<std::uint64_t>(s.column_int64(4));
        m.info.config_json = s.column_text(5);
        m.info.wall_time_utc = s.column_text(6);
        m.ended_utc = s.column_text(7);
        m.outcome = outcome_or_in_progress(s, 8);
        m.last_state = s.column_text(9);
      });
  if (!st) return st.error();
  if (!found) return Error{"mission " + std::to_string(mission_id) + " not found in " + path()};

  st = r.for_each_row(
      "SELECT id, seq, t_s, wall_time_utc, kind, state, text, data_json, prev_hash, hash "
      "FROM events WHERE mission_id = ?1 ORDER BY seq",
      bind_id, [&](const SqliteStatement& s) {
        ArchivedEvent e;
        e.id = s.column_int64(0);
        e.seq = static_cast<std::uint64_t>(s.column_int64(1));
        e.event.t_s = s.column_double(2);
        e.event.wall_time_utc = s.column_text(3);
        e.event.kind = s.column_text(4);
        e.event.state = s.column_text(5);
        e.event.text = s.column_text(6);
        e.event.data_json = s.column_text(7);
        e.prev_hash = s.column_text(8);
        e.hash = s.column_text(9);
        m.events.push_back(std::move(e));
      });
  if (!st) return st.error();

  if (auto cs = r.load_captures(mission_id, with_blobs, m); !cs) return cs.error();
  if (auto as = r.load_analyses(mission_id, m); !as) return as.error();
  if (auto ts = r.load_track_samples(mission_id, m); !ts) return ts.error();
  if (r.schema_version >= 3) {
    if (auto vs = r.load_telemetry(mission_id, m); !vs) return vs.error();
    if (auto fs = r.load_frames(mission_id, with_blobs, m); !fs) return fs.error();
  }
  return m;
}

Status ArchiveReader::Impl::load_captures(std::int64_t mission_id, bool with_blobs,
                                          ArchivedMission& m) {
  // Before version 3 the reference camera's offset was not stored: it was
  // half the scene's baseline (the simulated rig is centred on the vehicle).
  std::string sql =
      "SELECT seq, capture_index, t_s, wall_time_utc, x_m, y_m, altitude_m, yaw_deg, roll_deg, "
      "pitch_deg, tether_m, ";
  sql += schema_version >= 3 ? "reference_camera_right_m" : "0";
  sql += with_blobs ? ", left_png, right_png, cloud" : "";
  sql += " FROM captures WHERE mission_id = ?1 ORDER BY seq";
  const double legacy_offset_m = schema_version >= 3 ? 0 : legacy_reference_camera_right_m(m.info);
  return for_each_row(
      sql.c_str(), [mission_id](SqliteStatement& s) { s.bind(1, mission_id); },
      [&](const SqliteStatement& s) {
        CaptureRecord c;
        m.capture_seqs.push_back(static_cast<std::uint64_t>(s.column_int64(0)));
        c.capture_index = static_cast<int>(s.column_int64(1));
        c.t_s = s.column_double(2);
        c.wall_time_utc = s.column_text(3);
        c.pose.east_m = s.column_double(4);
        c.pose.north_m = s.column_double(5);
        c.pose.altitude_m = s.column_double(6);
        c.pose.yaw_deg = s.column_double(7);
        c.pose.roll_deg = s.column_double(8);
        c.pose.pitch_deg = s.column_double(9);
        c.pose.tether_m = s.column_double(10);
        c.reference_camera_right_m = schema_version >= 3 ? s.column_double(11) : legacy_offset_m;
        if (with_blobs) {
          c.left_png = s.column_blob(12);
          c.right_png = s.column_blob(13);
          c.cloud_blob = s.column_blob(14);
        }
        m.captures.push_back(std::move(c));
      });
}

Status ArchiveReader::Impl::load_analyses(std::int64_t mission_id, ArchivedMission& m) {
  return for_each_row(
      "SELECT seq, capture_index, t_s, params_json, result_json FROM analyses "
      "WHERE mission_id = ?1 ORDER BY seq",
      [mission_id](SqliteStatement& s) { s.bind(1, mission_id); },
      [&](const SqliteStatement& s) {
        AnalysisRecord a;
        m.analysis_seqs.push_back(static_cast<std::uint64_t>(s.column_int64(0)));
        a.capture_index = static_cast<int>(s.column_int64(1));
        a.t_s = s.column_double(2);
        a.params_json = s.column_text(3);
        a.result_json = s.column_text(4);
        m.analyses.push_back(std::move(a));
      });
}

Status ArchiveReader::Impl::load_track_samples(std::int64_t mission_id, ArchivedMission& m) {
  // Schema 4 added the heading; older files read it as unknown.
  const std::string sql =
      std::string(
          "SELECT seq, t_s, detected, range_m, offset_x_m, offset_y_m, north_m, east_m, "
          "cell_row, cell_col, command_north_m, command_east_m, ") +
      (schema_version >= 4 ? "heading_deg" : "NULL") +
      " FROM track_samples WHERE mission_id = ?1 ORDER BY seq";
  return for_each_row(
      sql.c_str(), [mission_id](SqliteStatement& s) { s.bind(1, mission_id); },
      [&](const SqliteStatement& s) {
        TrackSampleRecord t;
        m.track_sample_seqs.push_back(static_cast<std::uint64_t>(s.column_int64(0)));
        t.t_s = s.column_double(1);
        t.detected = s.column_int64(2) != 0;
        t.range_m = s.column_double(3);
        t.offset_x_m = s.column_double(4);
        t.offset_y_m = s.column_double(5);
        t.north_m = s.column_double(6);
        t.east_m = s.column_double(7);
        t.cell_row = static_cast<int>(s.column_int64(8));
        t.cell_col = static_cast<int>(s.column_int64(9));
        t.command_north_m = s.column_double(10);
        t.command_east_m = s.column_double(11);
        t.heading_deg =
            s.column_is_null(12) ? std::numeric_limits<double>::quiet_NaN() : s.column_double(12);
        m.track_samples.push_back(std::move(t));
      });
}

Status ArchiveReader::Impl::load_telemetry(std::int64_t mission_id, ArchivedMission& m) {
  return for_each_row(
      "SELECT seq, t_s, east_m, north_m, altitude_m, yaw_deg, roll_deg, pitch_deg, tether_m, "
      "commanded_yaw_deg, link_ok, robot_on_ground, mode, guided, armed, heartbeat_age_s, "
      "message_rate_hz, loss_percent FROM telemetry WHERE mission_id = ?1 "
      "ORDER BY seq",
      [mission_id](SqliteStatement& s) { s.bind(1, mission_id); },
      [&](const SqliteStatement& s) {
        TelemetryRecord t;
        m.telemetry_seqs.push_back(static_cast<std::uint64_t>(s.column_int64(0)));
        t.t_s = s.column_double(1);
        t.pose.east_m = s.column_double(2);
        t.pose.north_m = s.column_double(3);
        t.pose.altitude_m = s.column_double(4);
        t.pose.yaw_deg = s.column_double(5);
        t.pose.roll_deg = s.column_double(6);
        t.pose.pitch_deg = s.column_double(7);
        t.pose.tether_m = s.column_double(8);
        t.commanded_yaw_deg = s.column_double(9);
        t.link_ok = s.column_int64(10) != 0;
        t.robot_on_ground = s.column_int64(11) != 0;
        t.mode = s.column_text(12);
        t.guided = s.column_int64(13) != 0;
        t.armed = s.column_int64(14) != 0;
        t.heartbeat_age_s = s.column_double(15);
        t.message_rate_hz = s.column_double(16);
        t.loss_percent = s.column_double(17);
        m.telemetry.push_back(t);
      });
}

Status ArchiveReader::Impl::load_frames(std::int64_t mission_id, bool with_blobs,
                                        ArchivedMission& m) {
  return for_each_row(
      with_blobs ? "SELECT seq, t_s, jpeg FROM frames WHERE mission_id = ?1 ORDER BY seq"
                 : "SELECT seq, t_s FROM frames WHERE mission_id = ?1 ORDER BY seq",
      [mission_id](SqliteStatement& s) { s.bind(1, mission_id); },
      [&](const SqliteStatement& s) {
        FrameRecord f;
        m.frame_seqs.push_back(static_cast<std::uint64_t>(s.column_int64(0)));
        f.t_s = s.column_double(1);
        if (with_blobs) f.jpeg = s.column_blob(2);
        m.frames.push_back(std::move(f));
      });
}

Expected<ChainReport> ArchiveReader::verify_chain(std::optional<std::int64_t> mission_id,
                                                  const std::string& key) {
  Impl& r = *impl_;
  SqliteTransaction tx(r.db);
  if (auto st = tx.begin(SqliteTransaction::Kind::Read); !st) return st.error();
  auto damaged = integrity_problem(r.db);
  if (!damaged) return damaged.error();
  if (*damaged) {
    ChainReport report;
    ChainBreak b;
    b.table = "";
    b.problem = "PRAGMA integrity_check: " + **damaged;
    report.first_break = b;
    return report;
  }
  if (r.schema_version >= 3) return verify_archive_chain(r.db, ChainTagger(key), mission_id);
  if (!key.empty())
    return Error{path() + ": a schema " + std::to_string(r.schema_version) +
                 " archive has no key; verify it without --key-file"};
  return verify_events_chain_v2(r.db, mission_id);
}

}  // namespace nadir
