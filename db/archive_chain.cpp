// Canonical link encoding, the per-mission walk over every record table and
// the migration that chains an older archive (see archive_chain.h).
#include "db/archive_chain.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>

#include "db/event_chain.h"

namespace nadir {

const std::vector<RecordTable>& record_tables() {
  static const std::vector<RecordTable> tables = {
      {"events", {"t_s", "wall_time_utc", "kind", "state", "text", "data_json"}},
      {"captures",
       {"capture_index", "t_s", "wall_time_utc", "x_m", "y_m", "altitude_m", "yaw_deg", "roll_deg",
        "pitch_deg", "tether_m", "left_png", "right_png", "cloud", "reference_camera_right_m"}},
      {"analyses", {"capture_index", "t_s", "params_json", "result_json"}},
      {"track_samples",
       {"t_s", "detected", "range_m", "offset_x_m", "offset_y_m", "north_m", "east_m", "cell_row",
        "cell_col", "command_north_m", "command_east_m", "heading_deg"},
       11},
      {"telemetry",
       {"t_s", "east_m", "north_m", "altitude_m", "yaw_deg", "roll_deg", "pitch_deg", "tether_m",
        "commanded_yaw_deg", "link_ok", "robot_on_ground", "mode", "guided", "armed",
        "heartbeat_age_s", "message_rate_hz", "loss_percent"}},
      {"frames", {"t_s", "jpeg"}},
  };
  return tables;
}

Expected<bool> has_column(SqliteConnection& db, std::string_view table, std::string_view column) {
  // Our own table and column names: no quoting needed.
  auto n = db.query_int("SELECT COUNT(*) FROM pragma_table_info('" + std::string(table) +
                        "') WHERE name = '" + std::string(column) + "'");
  if (!n) return n.error();
  return *n > 0;
}

const RecordTable& record_table(std::string_view name) {
  for (const RecordTable& t : record_tables())
    if (name == t.name) return t;
  return record_tables().front();  // never reached: the names are ours
}

std::string insert_sql(const RecordTable& table) {
  std::string cols = "mission_id, seq", params = "?1, ?2";
  int n = 2;
  for (const char* c : table.columns) {
    cols += std::string(", ") + c;
    params += ", ?" + std::to_string(++n);
  }
  // Events keep their prev_hash column (schema 2's chain) next to the hash.
  if (std::string_view(table.name) == "events") {
    cols += ", prev_hash";
    params += ", ?" + std::to_string(++n);
  }
  cols += ", hash";
  params += ", ?" + std::to_string(++n);
  return std::string("INSERT INTO ") + table.name + " (" + cols + ") VALUES (" + params + ")";
}

LinkEncoder::LinkEncoder(std::string_view domain, std::string_view prev_tag) {
  bytes_.reserve(256);
  add_text(domain);
  add_text(prev_tag);
}

void LinkEncoder::add_u64(std::uint64_t value) {
  for (int shift = 56; shift >= 0; shift -= 8)
    bytes_.push_back(static_cast<char>((value >> shift) & 0xffu));
}

void LinkEncoder::add(std::int64_t value) {
  bytes_.push_back('i');
  add_u64(static_cast<std::uint64_t>(value));
}

void LinkEncoder::add(double value) {
  if (std::isnan(value)) return add_null();  // SQLite stores NaN as NULL
  if (value == 0) value = 0.0;               // -0 reads back as 0
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  bytes_.push_back('f');
  add_u64(bits);
}

void LinkEncoder::add_text(std::string_view text) {
  bytes_.push_back('t');
  add_u64(text.size());
  bytes_.append(text);
}

void LinkEncoder::add_blob(const std::uint8_t* bytes, std::size_t size) {
  bytes_.push_back('b');
  add_u64(size);
  const Digest d = sha256(bytes, size);
  bytes_.append(reinterpret_cast<const char*>(d.data()), d.size());
}

void LinkEncoder::add_null() { bytes_.push_back('n'); }

void LinkEncoder::add_column(sqlite3_stmt* stmt, int column) {
  switch (sqlite3_column_type(stmt, column)) {
    case SQLITE_INTEGER:
      return add(static_cast<std::int64_t>(sqlite3_column_int64(stmt, column)));
    case SQLITE_FLOAT:
      return add(sqlite3_column_double(stmt, column));
    case SQLITE_TEXT: {
      const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, column));
      return add_text(std::string_view(
          text ? text : "", static_cast<std::size_t>(sqlite3_column_bytes(stmt, column))));
    }
    case SQLITE_BLOB: {
      const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt, column));
      return add_blob(blob, static_cast<std::size_t>(sqlite3_column_bytes(stmt, column)));
    }
    default:
      return add_null();
  }
}

LinkEncoder record_link(std::string_view table, std::string_view prev_tag, std::int64_t mission_id,
                        std::int64_t seq) {
  LinkEncoder e("nadir-row-v1", prev_tag);
  e.add_text(table);
  e.add(mission_id);
  e.add(seq);
  return e;
}

std::string mission_genesis(const ChainTagger& tagger, std::string_view prev_genesis,
                            std::int64_t mission_id, std::string_view name,
                            std::string_view operator_name, std::string_view scene,
                            std::int64_t seed, std::string_view config_json,
                            std::string_view started_utc) {
  LinkEncoder e("nadir-mission-v1", prev_genesis);
  e.add(mission_id);
  e.add_text(name);
  e.add_text(operator_name);
  e.add_text(scene);
  e.add(seed);
  e.add_text(config_json);
  e.add_text(started_utc);
  return tagger.tag(e.bytes());
}

std::string chain_seal(const ChainTagger& tagger, const ChainTip& tip) {
  LinkEncoder e("nadir-head-v1", tip.tag);
  e.add(tip.length);
  if (tip.ended) {
    e.add_text(tip.ended_utc);
    e.add_text(tip.outcome);
  } else {
    e.add_null();  // in progress
  }
  return tagger.tag(e.bytes());
}

std::string missions_seal(const ChainTagger& tagger, std::string_view last_genesis,
                          std::int64_t mission_count) {
  LinkEncoder e("nadir-missions-v1", last_genesis);
  e.add(mission_count);
  return tagger.tag(e.bytes());
}

namespace {

// One table's rows of a mission, in seq order, one at a time.
struct TableCursor {
  const RecordTable* table = nullptr;
  SqliteStatement stmt;
  bool has_row = false;
  std::int64_t seq = 0;

  Status advance() {
    auto row = stmt.step();
    if (!row) return row.error();
    has_row = *row;
    if (has_row) seq = stmt.column_int64(1);
    return Ok{};
  }
};

Expected<std::string> select_sql(SqliteConnection& db, const RecordTable& table) {
  std::string sql = "SELECT id, seq";
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    std::string column = table.columns[i];
    if (i >= table.first_late_column) {
      auto present = has_column(db, table.name, table.columns[i]);
      if (!present) return present.error();
      if (!*present) column = "NULL";
    }
    sql += ", " + column;
  }
  return sql + ", hash FROM " + table.name + " WHERE mission_id = ?1 ORDER BY seq";
}

}  // namespace

Expected<ChainTip> walk_mission_chain(SqliteConnection& db, const ChainTagger& tagger,
                                      std::int64_t mission_id, const std::string& genesis,
                                      const std::function<bool(const ChainRow&)>& each) {
  std::vector<TableCursor> cursors;
  for (const RecordTable& t : record_tables()) {
    auto sql = select_sql(db, t);
    if (!sql) return sql.error();
    auto stmt = db.prepare(*sql);
    if (!stmt) return stmt.error();
    TableCursor c;
    c.table = &t;
    c.stmt = std::move(*stmt);
    c.stmt.bind(1, mission_id);
    if (auto st = c.advance(); !st) return st.error();
    cursors.push_back(std::move(c));
  }
  ChainTip tip;
  tip.tag = genesis;
  for (;;) {
    TableCursor* next = nullptr;
    for (TableCursor& c : cursors)
      if (c.has_row && (!next || c.seq < next->seq)) next = &c;
    if (!next) return tip;
    sqlite3_stmt* raw = next->stmt.raw();
    const int ncols = static_cast<int>(next->table->columns.size());
    LinkEncoder e = record_link(next->table->name, tip.tag, mission_id, next->seq);
    for (int i = 0; i < ncols; ++i)
      if (std::size_t(i) < next->table->first_late_column ||
          sqlite3_column_type(raw, 2 + i) != SQLITE_NULL)
        e.add_column(raw, 2 + i);
    ChainRow row;
    row.table = next->table->name;
    row.id = next->stmt.column_int64(0);
    row.seq = next->seq;
    row.stored_tag = next->stmt.column_text(2 + ncols);
    row.computed_tag = tagger.tag(e.bytes());
    tip.tag = row.computed_tag;
    ++tip.length;
    if (!each(row)) return tip;
    if (auto st = next->advance(); !st) return st.error();
  }
}

namespace {

constexpr const char* kChainDdl = R"sql(
ALTER TABLE captures ADD COLUMN hash TEXT NOT NULL DEFAULT '';
ALTER TABLE analyses ADD COLUMN hash TEXT NOT NULL DEFAULT '';
ALTER TABLE track_samples ADD COLUMN hash TEXT NOT NULL DEFAULT '';
ALTER TABLE telemetry ADD COLUMN hash TEXT NOT NULL DEFAULT '';
ALTER TABLE frames ADD COLUMN hash TEXT NOT NULL DEFAULT '';
ALTER TABLE missions ADD COLUMN genesis_hash TEXT NOT NULL DEFAULT '';
ALTER TABLE missions ADD COLUMN chain_tip TEXT NOT NULL DEFAULT '';
ALTER TABLE missions ADD COLUMN chain_length INTEGER NOT NULL DEFAULT 0;
CREATE TABLE archive_chain (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  missions_head TEXT NOT NULL,
  mission_count INTEGER NOT NULL,
  key_id TEXT NOT NULL
);
)sql";

// Chains one mission's rows (already in the file) and seals it.
Status chain_mission(SqliteConnection& db, const ChainTagger& tagger, const ChainedMission& m,
                     const std::string& genesis) {
  std::vector<std::tuple<std::string, std::int64_t, std::string, std::string>> updates;
  std::string prev = genesis;
  auto tip = walk_mission_chain(db, tagger, m.id, genesis, [&](const ChainRow& r) {
    updates.emplace_back(std::string(r.table), r.id, r.computed_tag, prev);
    prev = r.computed_tag;
    return true;
  });
  if (!tip) return tip.error();
  for (const auto& [table, id, tag, prev_tag] : updates) {
    const bool events = table == "events";
    auto u = db.prepare("UPDATE " + table + " SET hash = ?1" + (events ? ", prev_hash = ?3" : "") +
                        " WHERE id = ?2");
    if (!u) return u.error();
    u->bind(1, tag);
    u->bind(2, id);
    if (events) u->bind(3, prev_tag);
    if (auto st = u->run(); !st) return st;
  }
  tip->ended = m.ended_set;
  tip->ended_utc = m.ended;
  tip->outcome = m.outcome;
  auto u = db.prepare(
      "UPDATE missions SET genesis_hash = ?1, chain_tip = ?2, chain_length = ?3, last_hash = ?4 "
      "WHERE id = ?5");
  if (!u) return u.error();
  u->bind(1, genesis);
  u->bind(2, tip->tag);
  u->bind(3, tip->length);
  const std::string seal = chain_seal(tagger, *tip);  // bound text is not copied
  u->bind(4, seal);
  u->bind(5, m.id);
  return u->run();
}

}  // namespace

bool mission_row_ended(const SqliteStatement& row, int ended_column, int outcome_column) {
  return !row.column_is_null(ended_column) || !row.column_is_null(outcome_column);
}

Expected<std::vector<ChainedMission>> read_chained_missions(SqliteConnection& db) {
  auto s = db.prepare(
      "SELECT id, name, operator, scene, seed, config_json, started_utc, ended_utc, outcome, "
      "genesis_hash, chain_tip, chain_length, last_hash FROM missions ORDER BY id");
  if (!s) return s.error();
  std::vector<ChainedMission> rows;
  for (;;) {
    auto row = s->step();
    if (!row) return row.error();
    if (!*row) return rows;
    ChainedMission m;
    m.id = s->column_int64(0);
    m.name = s->column_text(1);
    m.operator_name = s->column_text(2);
    m.scene = s->column_text(3);
    m.seed = s->column_int64(4);
    m.config = s->column_text(5);
    m.started = s->column_text(6);
    m.ended_set = mission_row_ended(*s, 7, 8);
    m.ended = s->column_text(7);
    m.outcome = s->column_text(8);
    m.genesis = s->column_text(9);
    m.chain_tip = s->column_text(10);
    m.chain_length = s->column_int64(11);
    m.last_hash = s->column_text(12);
    rows.push_back(std::move(m));
  }
}

Status add_archive_chain(SqliteConnection& db, const ChainTagger& tagger) {
  if (auto st = db.exec(kChainDdl); !st) return st;
  return rechain_archive(db, tagger);
}

Status rechain_archive(SqliteConnection& db, const ChainTagger& tagger) {
  auto missions = read_chained_missions(db);
  if (!missions) return missions.error();
  std::string genesis(kChainGenesisHash);
  for (const ChainedMission& m : *missions) {
    genesis = mission_genesis(tagger, genesis, m.id, m.name, m.operator_name, m.scene, m.seed,
                              m.config, m.started);
    if (auto st = chain_mission(db, tagger, m, genesis); !st) return st;
  }
  auto insert = db.prepare(
      "INSERT OR REPLACE INTO archive_chain (id, missions_head, mission_count, key_id) "
      "VALUES (1, ?1, ?2, ?3)");
  if (!insert) return insert.error();
  // Bound text is not copied: it must outlive the step.
  const std::string seal =
      missions_seal(tagger, genesis, static_cast<std::int64_t>(missions->size()));
  const std::string key_id = tagger.key_id();
  insert->bind(1, seal);
  insert->bind(2, static_cast<std::int64_t>(missions->size()));
  insert->bind(3, key_id);
  return insert->run();
}

}  // namespace nadir
